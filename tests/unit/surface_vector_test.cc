// The AVX2 batch kernel (core/heights_avx2.h) against the scalar kernel: the
// same double, bit for bit, over random worlds of every sample type the vector
// kernel takes, every triangulation, tile steps that are and are not powers
// of two, holes and no-data; and, called directly, it answers interior points
// itself (so the comparison is not between the scalar kernel and itself) and
// hands edge, hole and invalid points back. Lazy surfaces (--cache-mb) take it
// too, reading the cache's slots: the same doubles as the eager scalar kernel,
// with a budget that holds every tile and with one that holds a single tile.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

#include "core/heights_avx2.h"
#include "core/surface.h"
#include "core/tile_cache.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

struct WorldCase {
  SampleType type;
  bool normalize;
  Triangulation triangulation;
  bool rows_run_north;
  TileLayout layout;
  bool nodata;  // sprinkle no-data samples (NaN for f32)
  bool hole;    // one missing tile
};

std::string Describe(const WorldCase& w) {
  return std::string(SampleTypeName(w.type)) + (w.normalize ? " normalized" : "") + " " +
         TriangulationName(w.triangulation) + (w.rows_run_north ? " north" : " south") + " tiles " +
         std::to_string(w.layout.tile_rows) + "x" + std::to_string(w.layout.tile_cols) + " of " +
         std::to_string(w.layout.tile_width) + "x" + std::to_string(w.layout.tile_height) +
         (w.nodata ? " nodata" : "") + (w.hole ? " hole" : "");
}

struct World {
  SurfaceSpec spec;
  std::vector<std::optional<Tile>> tiles;  // the Surface's own copies are used for queries
  Surface surface;
  std::vector<Point2> points;
};

World MakeWorld(const WorldCase& wc, uint64_t seed) {
  SurfaceSpec spec;
  spec.layout = wc.layout;
  spec.triangulation = wc.triangulation;
  spec.rows_run_north = wc.rows_run_north;
  spec.encoding.normalize = wc.normalize;
  spec.encoding.scale = 0.37;
  spec.encoding.offset = 12.5;
  const int64_t rows = WorldRows(spec.layout), cols = WorldCols(spec.layout);
  spec.frame = CentredFrame(rows, cols, 30.0, 27.5);
  std::mt19937_64 rng(seed);
  RawGrid grid = RandomGrid(wc.type, rows, cols, rng);
  if (wc.nodata) {
    for (size_t i = 0; i < grid.raw.size(); i += 53) grid.raw[i] = wc.type == SampleType::kF32 ? std::nan("") : 7;
    if (wc.type != SampleType::kF32) spec.encoding.nodata = 7;
  }
  std::vector<bool> missing(size_t(wc.layout.tile_rows * wc.layout.tile_cols), false);
  if (wc.hole) missing[missing.size() / 2] = true;
  Result<Surface> s = Surface::Create(spec, CutIntoTiles(grid, wc.type, spec.layout, missing));
  EXPECT_TRUE(s.ok()) << s.status().message();
  World w{spec, CutIntoTiles(grid, wc.type, spec.layout, missing), std::move(s).value(), {}};
  for (const QueryPoint& p : MakeQueryPoints(spec, rows, cols, rng, 150)) w.points.push_back({p.x, p.z});
  // Mostly interior points, as a real batch is, and a batch length that is
  // not a multiple of the vector width.
  const Bounds b = w.surface.bounds();
  std::uniform_real_distribution<double> ux(b.min_x, b.max_x), uz(b.min_z, b.max_z);
  for (int i = 0; i < 3001; ++i) w.points.push_back({ux(rng), uz(rng)});
  // Just off grid lines, inside and outside the snap tolerance (1e-9 cells),
  // on both sides: the scalar kernel snaps the first kind.
  std::uniform_int_distribution<int64_t> any_col(1, cols - 2), any_row(1, rows - 2);
  std::uniform_real_distribution<double> unit(0.1, 0.9);
  for (const double off : {1e-11, -1e-11, 5e-10, -5e-10, 2e-9, -2e-9}) {
    for (int i = 0; i < 40; ++i) {
      const double c = double(any_col(rng)) + off, d = double(any_row(rng)) + unit(rng);
      const double c2 = double(any_col(rng)) + unit(rng), d2 = double(any_row(rng)) + off;
      w.points.push_back({spec.frame.origin_x + c * spec.frame.spacing_x, spec.frame.origin_z - d * spec.frame.spacing_z});
      w.points.push_back({spec.frame.origin_x + c2 * spec.frame.spacing_x, spec.frame.origin_z - d2 * spec.frame.spacing_z});
    }
  }
  w.points.push_back({std::nan(""), 0});
  w.points.push_back({0, -INFINITY});
  w.points.push_back({1e300, 1e300});
  w.points.push_back({-0.0, -0.0});
  return w;
}

std::vector<WorldCase> AllCases() {
  std::vector<WorldCase> cases;
  const struct {
    SampleType type;
    bool normalize;
  } types[] = {{SampleType::kU8, false},  {SampleType::kU8, true},  {SampleType::kU16, false},
               {SampleType::kU16, true}, {SampleType::kI16, false}, {SampleType::kF32, false}};
  const TileLayout layouts[] = {Layout(4, 3, 17, 9), Layout(3, 2, 13, 11), Layout(1, 1, 41, 30)};
  for (const auto& t : types) {
    for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
      for (const TileLayout& L : layouts) {
        for (int variant = 0; variant < 2; ++variant) {
          const bool several_tiles = L.tile_rows * L.tile_cols > 1;
          cases.push_back({t.type, t.normalize, tri, variant == 1, L, variant == 1, variant == 1 && several_tiles});
        }
      }
    }
  }
  return cases;
}

TEST(SurfaceVector, BatchWithTheVectorKernelEqualsTheScalarKernelBitForBit) {
  if (!detail::VectorBatchKernelActive()) GTEST_SKIP() << "this CPU has no AVX2: the scalar kernel answers all";
  uint64_t seed = 1;
  for (const WorldCase& wc : AllCases()) {
    SCOPED_TRACE(Describe(wc));
    const World w = MakeWorld(wc, seed++);
    std::vector<double> vector_out(w.points.size(), 1.0), scalar_out(w.points.size(), 2.0);
    w.surface.Heights(w.points, vector_out);
    detail::SetVectorBatchKernel(false);
    w.surface.Heights(w.points, scalar_out);
    detail::SetVectorBatchKernel(true);
    int answered = 0;
    for (size_t i = 0; i < w.points.size(); ++i) {
      const HeightQuery single = w.surface.Height(w.points[i].x, w.points[i].z);
      ASSERT_TRUE(SameAnswer(vector_out[i], scalar_out[i]))
          << "point " << i << " (" << w.points[i].x << ", " << w.points[i].z << "): vector " << vector_out[i]
          << ", scalar " << scalar_out[i];
      ASSERT_TRUE(SameAnswer(vector_out[i], single.height)) << "point " << i;
      answered += single.status == QueryStatus::kOk;
    }
    EXPECT_GT(answered, 2500);
  }
}

// The view Surface builds, built here from the spec by hand.
detail::GridBatchView ViewOf(const World& w, std::vector<const void*>& tile_data) {
  const SurfaceSpec& s = w.spec;
  const TileLayout& L = s.layout;
  tile_data.clear();
  for (const auto& t : w.tiles) tile_data.push_back(t ? t->data() : nullptr);
  const int64_t rows = WorldRows(L), cols = WorldCols(L);
  auto shift_of = [](int64_t step) { return std::has_single_bit(uint64_t(step)) ? std::countr_zero(uint64_t(step)) : -1; };
  return detail::GridBatchView{s.frame.origin_x, s.frame.origin_z, s.frame.spacing_x, s.frame.spacing_z,
                               double(cols - 1), double(rows - 1), cols - 2, rows - 2,
                               L.tile_height - 1, L.tile_width - 1, shift_of(L.tile_height - 1),
                               shift_of(L.tile_width - 1), L.tile_rows, L.tile_cols, L.tile_width,
                               tile_data.data(), s.encoding.scale, s.encoding.offset,
                               s.encoding.nodata ? *s.encoding.nodata : std::nan(""), w.tiles.front()->type(),
                               s.encoding.normalize, s.triangulation, s.rows_run_north};
}

TEST(SurfaceVector, TheVectorKernelAnswersInteriorPointsAndDefersTheRest) {
  if (!detail::VectorBatchKernelActive()) GTEST_SKIP() << "this CPU has no AVX2";
  for (const WorldCase& wc : AllCases()) {
    if (wc.hole) continue;  // the view's tiles come from w.tiles; every tile present here
    SCOPED_TRACE(Describe(wc));
    const World w = MakeWorld(wc, 99);
    std::vector<const void*> tile_data;
    const detail::GridBatchView v = ViewOf(w, tile_data);
    ASSERT_TRUE(detail::VectorKernelSupports(v));
    std::vector<double> out(w.points.size());
    std::vector<uint32_t> deferred(w.points.size());
    const size_t n_deferred = detail::HeightsVector(v, w.points.data(), w.points.size(), out.data(), deferred.data());
    std::vector<bool> is_deferred(w.points.size(), false);
    for (size_t j = 0; j < n_deferred; ++j) is_deferred[deferred[j]] = true;
    size_t answered = 0, interior_deferred = 0;
    for (size_t i = 0; i < w.points.size(); ++i) {
      const HeightQuery single = w.surface.Height(w.points[i].x, w.points[i].z);
      if (!is_deferred[i]) {
        ++answered;
        ASSERT_EQ(single.status, QueryStatus::kOk) << "point " << i << " answered by the vector kernel";
        ASSERT_TRUE(SameAnswer(out[i], single.height)) << "point " << i << ": " << out[i] << " vs " << single.height;
      } else if (single.status == QueryStatus::kOk) {
        const CellPoint p = w.surface.Locate(w.points[i].x, w.points[i].z);
        const double eps = 1e-6;  // far from every grid line, with data: the vector kernel's own case
        if (p.s > eps && p.s < 1 - eps && p.t > eps && p.t < 1 - eps && !wc.nodata) ++interior_deferred;
      }
    }
    EXPECT_EQ(interior_deferred, 0u);
    EXPECT_GT(answered, 2800u);
    // NaN, infinity and far out of bounds (the last points but one) are never the vector kernel's.
    const size_t last = w.points.size() - 1;
    EXPECT_TRUE(is_deferred[last - 3] && is_deferred[last - 2] && is_deferred[last - 1]);
  }
}

// 8-bit corners are read as 32-bit words that end at the pair wanted. A tile
// whose bytes fill one page between two pages that cannot be read: a word
// read before its first byte or after its last would fault. Every cell is
// asked, the first and the last included, on both triangulation diagonals.
TEST(SurfaceVector, EightBitTileIsNeverReadOutsideItsBytes) {
  if (!detail::VectorBatchKernelActive()) GTEST_SKIP() << "this CPU has no AVX2";
  const size_t page = size_t(sysconf(_SC_PAGESIZE));
  const int side = 64;  // 64 x 64 bytes: one 4 KiB page
  ASSERT_EQ(page, size_t(side * side));
  char* pages = static_cast<char*>(mmap(nullptr, 3 * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
  ASSERT_NE(pages, MAP_FAILED);
  std::shared_ptr<void> owner(pages, [page](void* p) { munmap(p, 3 * page); });
  unsigned char* samples = reinterpret_cast<unsigned char*>(pages + page);
  std::mt19937_64 rng(5);
  for (size_t i = 0; i < page; ++i) samples[i] = static_cast<unsigned char>(rng());
  ASSERT_EQ(mprotect(pages, page, PROT_NONE), 0);
  ASSERT_EQ(mprotect(pages + 2 * page, page, PROT_NONE), 0);

  for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD}) {
    SurfaceSpec spec;
    spec.layout = Layout(1, 1, side, side);
    spec.triangulation = tri;
    spec.frame = {0.0, 0.0, 1.0, 1.0};  // sample (row, col) at x = col, z = -row
    std::vector<std::optional<Tile>> tiles;
    tiles.emplace_back(Tile(SampleType::kU8, side, side, owner, samples, "guarded"));
    Result<Surface> made = Surface::Create(spec, std::move(tiles));
    ASSERT_TRUE(made.ok()) << made.status().message();
    const Surface& surface = made.value();
    std::vector<Point2> points;
    for (int row = 0; row + 1 < side; ++row) {
      for (int col = 0; col + 1 < side; ++col) {
        points.push_back({col + 0.3, -(row + 0.6)});
        points.push_back({col + 0.7, -(row + 0.2)});
      }
    }
    std::vector<double> out(points.size());
    surface.Heights(points, out);  // a stray read would end the test here
    for (size_t i = 0; i < points.size(); ++i) {
      const HeightQuery single = surface.Height(points[i].x, points[i].z);
      ASSERT_TRUE(SameAnswer(out[i], single.height)) << "point " << i;
    }
    // And the vector kernel answered them itself, all but the tail that
    // does not fill a vector of four.
    std::vector<const void*> tile_data = {samples};
    const detail::GridBatchView v{0.0, 0.0, 1.0, 1.0, double(side - 1), double(side - 1), side - 2, side - 2,
                                  side - 1, side - 1, -1, -1, 1, 1, side, tile_data.data(), 1.0, 0.0,
                                  std::nan(""), SampleType::kU8, true, tri, false};
    std::vector<uint32_t> deferred(points.size());
    EXPECT_EQ(detail::HeightsVector(v, points.data(), points.size(), out.data(), deferred.data()), points.size() % 4);
  }
}

// Lends the world's own tiles (a Tile shares its samples) to a lazy surface.
class LendingProvider final : public TileProvider {
 public:
  explicit LendingProvider(const std::vector<std::optional<Tile>>& tiles) : tiles_(tiles) {}
  Result<Tile> Load(size_t i) const override { return *tiles_[i]; }

 private:
  std::vector<std::optional<Tile>> tiles_;
};

Surface LazyOf(const World& w, size_t budget_bytes) {
  std::vector<bool> present;
  for (const auto& t : w.tiles) present.push_back(t.has_value());
  Result<Surface> lazy = Surface::CreateLazy(w.spec, w.surface.sample_type(), present,
                                             std::make_shared<LendingProvider>(w.tiles),
                                             std::make_shared<TileCache>(budget_bytes));
  EXPECT_TRUE(lazy.ok()) << lazy.status().message();
  return std::move(lazy).value();
}

TEST(SurfaceVector, LazyBatchWithTheVectorKernelEqualsTheEagerScalarKernel) {
  if (!detail::VectorBatchKernelActive()) GTEST_SKIP() << "this CPU has no AVX2";
  uint64_t seed = 500;
  for (const WorldCase& wc : AllCases()) {
    SCOPED_TRACE(Describe(wc));
    const World w = MakeWorld(wc, seed++);
    std::vector<double> want(w.points.size());
    detail::SetVectorBatchKernel(false);
    w.surface.Heights(w.points, want);
    detail::SetVectorBatchKernel(true);
    const size_t tile_bytes = w.tiles.front()->byte_size();
    for (const size_t budget_tiles : {size_t(1), w.tiles.size()}) {
      SCOPED_TRACE("budget of " + std::to_string(budget_tiles) + " tiles");
      const Surface lazy = LazyOf(w, budget_tiles * tile_bytes);
      // Twice: first with nothing resident (the scalar kernel loads), then warm.
      for (int pass = 0; pass < 2; ++pass) {
        std::vector<double> got(w.points.size(), 3.0);
        lazy.Heights(w.points, got);
        for (size_t i = 0; i < w.points.size(); ++i) {
          ASSERT_TRUE(SameAnswer(got[i], want[i])) << "pass " << pass << ", point " << i << " (" << w.points[i].x
                                                   << ", " << w.points[i].z << "): lazy " << got[i] << ", eager "
                                                   << want[i];
        }
      }
    }
  }
}

// The vector kernel itself on a lazy surface's slots: it answers points on
// resident tiles, names the tile each read, and leaves the points on tiles not
// resident (and holes) to the scalar kernel.
TEST(SurfaceVector, OnLazySlotsTheVectorKernelAnswersResidentTilesAndDefersTheRest) {
  if (!detail::VectorBatchKernelActive()) GTEST_SKIP() << "this CPU has no AVX2";
  const WorldCase wc{SampleType::kU16, true, Triangulation::kAlternating, false, Layout(4, 3, 17, 9), false, false};
  const World w = MakeWorld(wc, 77);
  const Surface lazy = LazyOf(w, w.tiles.size() * w.tiles.front()->byte_size());
  std::vector<const void*> tile_data;
  detail::GridBatchView v = ViewOf(w, tile_data);
  v.tiles = lazy.lazy_tiles()->slot_pointers();
  v.tile_stride = int64_t(LazyTiles::slot_stride());
  ASSERT_TRUE(detail::VectorKernelSupports(v));
  const size_t n = w.points.size();
  std::vector<double> out(n);
  std::vector<uint32_t> deferred(n), used(n);
  auto tile_of = [&](const Point2& p) {
    const CellPoint c = lazy.Locate(p.x, p.z);
    return uint32_t(c.row / (wc.layout.tile_height - 1) * wc.layout.tile_cols + c.col / (wc.layout.tile_width - 1));
  };
  {
    ReadSection section;
    EXPECT_EQ(detail::HeightsVector(v, w.points.data(), n, out.data(), deferred.data(), used.data()), n)
        << "nothing is resident yet";
  }
  for (size_t i = 0; i < n; ++i) ASSERT_EQ(used[i], LazyTiles::kNoTile) << "point " << i;
  // Tiles 0..5 resident (the first two tile rows), the rest not.
  std::vector<Point2> warm;
  for (const Point2& p : w.points) {
    const CellPoint c = lazy.Locate(p.x, p.z);
    if (c.status == QueryStatus::kOk && tile_of(p) < 6) warm.push_back(p);
  }
  std::vector<double> ignored(warm.size());
  lazy.Heights(warm, ignored);
  for (size_t t = 0; t < w.tiles.size(); ++t) ASSERT_EQ(lazy.lazy_tiles()->resident(t), t < 6) << "tile " << t;
  size_t n_deferred;
  {
    ReadSection section;
    n_deferred = detail::HeightsVector(v, w.points.data(), n, out.data(), deferred.data(), used.data());
  }
  std::vector<bool> is_deferred(n, false);
  for (size_t j = 0; j < n_deferred; ++j) is_deferred[deferred[j]] = true;
  size_t answered = 0;
  for (size_t i = 0; i < n; ++i) {
    if (is_deferred[i]) {
      ASSERT_EQ(used[i], LazyTiles::kNoTile) << "point " << i;
      continue;
    }
    ++answered;
    ASSERT_LT(tile_of(w.points[i]), 6u) << "point " << i << " answered from a tile not resident";
    ASSERT_EQ(used[i], tile_of(w.points[i])) << "point " << i;
    const HeightQuery single = w.surface.Height(w.points[i].x, w.points[i].z);
    ASSERT_EQ(single.status, QueryStatus::kOk) << "point " << i;
    ASSERT_TRUE(SameAnswer(out[i], single.height)) << "point " << i;
  }
  // Half the tiles are resident and most points interior: about half answered.
  EXPECT_GT(answered, 1000u);
  EXPECT_LT(answered, 2200u);
}

TEST(SurfaceVector, HandComputedCellOfOneTile) {
  if (!detail::VectorBatchKernelActive()) GTEST_SKIP() << "this CPU has no AVX2";
  // One 2 x 2 tile: A = 10, B = 20 (north row), C = 30, D = 70; spacing 1,
  // A at (0, 0), so s = x, t = -z. bc: ABC where s + t <= 1.
  const std::vector<uint16_t> samples = {10, 20, 30, 70};
  const void* tiles[1] = {samples.data()};
  const detail::GridBatchView v{0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0, 0, 1, 1, 0, 0, 1, 1, 2,
                                tiles, 1.0, 0.0, std::nan(""), SampleType::kU16, false, Triangulation::kBC, false};
  const std::vector<Point2> points = {{0.25, -0.25}, {0.75, -0.5}, {0.5, -0.125}, {0.125, -0.75}, {1.0, 0.0}};
  std::vector<double> out(points.size());
  std::vector<uint32_t> deferred(points.size());
  const size_t n = detail::HeightsVector(v, points.data(), points.size(), out.data(), deferred.data());
  // (0.25, 0.25) in ABC: 10 + 0.25 * 10 + 0.25 * 20 = 17.5.
  EXPECT_EQ(out[0], 17.5);
  // (0.75, 0.5) in DCB: 70 + 0.25 * (30 - 70) + 0.5 * (20 - 70) = 35.
  EXPECT_EQ(out[1], 35.0);
  // (0.5, 0.125) in ABC: 10 + 5 + 2.5 = 17.5.
  EXPECT_EQ(out[2], 17.5);
  // (0.125, 0.75) in ABC: 10 + 1.25 + 15 = 26.25.
  EXPECT_EQ(out[3], 26.25);
  // The fifth point is a corner (and past the last group of four): deferred.
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(deferred[0], 4u);
}

}  // namespace
}  // namespace terrain::testing
