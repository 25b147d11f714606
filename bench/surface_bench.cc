// Benchmarks of the core's query kernel: Surface::Heights (the batch fast
// path) and single-point Surface::Height, on
//   small: 257 x 257 u16 samples in one tile (132 KiB, cache-resident; small_u8:
//          the same grid as 8-bit samples), and
//   large: 8193 x 8193 u16 samples as 32 x 32 tiles of 257 (~129 MiB),
//   many_tiles: 513 x 513 u16 samples as 8 x 8 small tiles of 65 (a tile
//          switch every few random points: the lazy hit path's cost, moved
//          here from cache_core_test's former HitPathCost),
// each also as a lazy (--cache-mb) surface with every tile resident,
// with random points (uniform over the terrain) and coherent points (a random
// walk with steps of at most half a cell). Each thread queries its own batch
// of kBatch points; items/s counts points, so ns/point = 1e9 / items_per_second
// (with several threads, that is the aggregate rate over wall time).
//
// Heights are synthetic (a cheap deterministic function of the global sample
// position, so tiles agree on their seams); the kernel's cost does not depend
// on the values.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <vector>

#include "core/heights_avx2.h"
#include "core/surface.h"
#include "core/tile.h"
#include "core/tile_cache.h"

namespace {

using terrain::Point2;
using terrain::Surface;

constexpr size_t kBatch = size_t{1} << 16;

uint16_t SyntheticSample(int64_t row, int64_t col) {
  uint64_t h = uint64_t(row) * 0x9E3779B97F4A7C15ull ^ uint64_t(col) * 0xC2B2AE3D27D4EB4Full;
  h ^= h >> 31;
  return uint16_t(((row * 3 + col * 5) & 0x7fff) + (h & 0x3ff));
}

// Lends prepared tiles to a lazy surface (a Tile shares its samples).
class LendingProvider final : public terrain::TileProvider {
 public:
  explicit LendingProvider(std::vector<std::optional<terrain::Tile>> tiles) : tiles_(std::move(tiles)) {}
  terrain::Result<terrain::Tile> Load(size_t i) const override { return *tiles_[i]; }

 private:
  std::vector<std::optional<terrain::Tile>> tiles_;
};

// lazy: a --cache-mb surface over the same tiles, with a budget that holds
// them all, every tile loaded before the first timing (warm).
Surface BuildWorld(int tiles_per_side, int tile_size, bool eight_bit = false, bool lazy = false) {
  terrain::SurfaceSpec spec;
  spec.layout = {tiles_per_side, tiles_per_side, tile_size, tile_size};
  const int64_t n = int64_t(tiles_per_side) * (tile_size - 1) + 1;
  spec.frame = {-0.5 * double(n - 1), 0.5 * double(n - 1), 1.0, 1.0};
  spec.encoding.scale = 1000.0;
  std::vector<std::optional<terrain::Tile>> tiles;
  for (int tr = 0; tr < tiles_per_side; ++tr) {
    for (int tc = 0; tc < tiles_per_side; ++tc) {
      std::vector<uint16_t> samples(size_t(tile_size) * size_t(tile_size));
      for (int i = 0; i < tile_size; ++i) {
        for (int j = 0; j < tile_size; ++j) {
          samples[size_t(i) * tile_size + j] =
              SyntheticSample(int64_t(tr) * (tile_size - 1) + i, int64_t(tc) * (tile_size - 1) + j);
        }
      }
      if (eight_bit) {
        std::vector<uint8_t> bytes(samples.size());
        for (size_t k = 0; k < samples.size(); ++k) bytes[k] = uint8_t(samples[k]);
        tiles.push_back(terrain::Tile::FromVector(terrain::SampleType::kU8, tile_size, tile_size,
                                                  std::move(bytes), "synthetic"));
      } else {
        tiles.push_back(terrain::Tile::FromVector(terrain::SampleType::kU16, tile_size, tile_size,
                                                  std::move(samples), "synthetic"));
      }
    }
  }
  terrain::Result<Surface> s = [&]() -> terrain::Result<Surface> {
    if (!lazy) return Surface::Create(spec, std::move(tiles));
    const terrain::SampleType type = tiles.front()->type();
    size_t bytes = 0;
    for (const auto& t : tiles) bytes += t->byte_size();
    const size_t count = tiles.size();
    return Surface::CreateLazy(spec, type, std::vector<bool>(count, true),
                               std::make_shared<LendingProvider>(std::move(tiles)),
                               std::make_shared<terrain::TileCache>(bytes));
  }();
  if (lazy && s.ok()) {  // warm: one point in every tile
    for (int64_t row = 0; row + 1 < s.value().rows(); row += tile_size - 1) {
      for (int64_t col = 0; col + 1 < s.value().cols(); col += tile_size - 1) {
        s.value().Height(spec.frame.origin_x + double(col) + 0.5, spec.frame.origin_z - double(row) - 0.5);
      }
    }
  }
  if (!s.ok()) {
    std::fprintf(stderr, "surface_bench: %s\n", s.status().message().c_str());
    std::abort();
  }
  return std::move(s).value();
}

const Surface& SmallWorld() {
  static const Surface s = BuildWorld(1, 257);
  return s;
}
// The small world with 8-bit samples (a game's 8-bit heightmap).
const Surface& SmallWorld8() {
  static const Surface s = BuildWorld(1, 257, /*eight_bit=*/true);
  return s;
}
const Surface& LargeWorld() {
  static const Surface s = BuildWorld(32, 257);
  return s;
}

const Surface& ManyTilesWorld() {
  static const Surface s = BuildWorld(8, 65);
  return s;
}
const Surface& ManyTilesWorldLazy() {
  static const Surface s = BuildWorld(8, 65, false, /*lazy=*/true);
  return s;
}

const Surface& SmallWorldLazy() {
  static const Surface s = BuildWorld(1, 257, false, /*lazy=*/true);
  return s;
}
const Surface& LargeWorldLazy() {
  static const Surface s = BuildWorld(32, 257, false, /*lazy=*/true);
  return s;
}

enum class Pattern { kRandom, kWalk };

std::vector<Point2> MakePoints(const Surface& s, Pattern pattern, uint64_t seed) {
  const terrain::Bounds b = s.bounds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(b.min_x, b.max_x), uz(b.min_z, b.max_z);
  std::vector<Point2> pts(kBatch);
  if (pattern == Pattern::kRandom) {
    for (Point2& p : pts) p = {ux(rng), uz(rng)};
    return pts;
  }
  const double step = 0.5 * s.spec().frame.spacing_x;
  std::uniform_real_distribution<double> du(-step, step);
  Point2 p{ux(rng), uz(rng)};
  for (Point2& q : pts) {
    p.x = std::clamp(p.x + du(rng), b.min_x, b.max_x);
    p.z = std::clamp(p.z + du(rng), b.min_z, b.max_z);
    q = p;
  }
  return pts;
}

void BM_Heights(benchmark::State& state, const Surface& (*world)(), Pattern pattern) {
  const Surface& s = world();
  const std::vector<Point2> pts = MakePoints(s, pattern, 1000 + uint64_t(state.thread_index()));
  std::vector<double> out(pts.size());
  for (auto _ : state) {
    s.Heights(pts, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(pts.size()));
}

// The same batch through the scalar kernel (the vector kernel switched off):
// the side-by-side ratio of the two on this machine.
void BM_HeightsScalar(benchmark::State& state, const Surface& (*world)(), Pattern pattern) {
  terrain::detail::SetVectorBatchKernel(false);
  BM_Heights(state, world, pattern);
  terrain::detail::SetVectorBatchKernel(true);
}

void BM_Height(benchmark::State& state, const Surface& (*world)(), Pattern pattern) {
  const Surface& s = world();
  const std::vector<Point2> pts = MakePoints(s, pattern, 1000 + uint64_t(state.thread_index()));
  for (auto _ : state) {
    for (const Point2& p : pts) {
      terrain::HeightQuery q = s.Height(p.x, p.z);
      benchmark::DoNotOptimize(q);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(pts.size()));
}

BENCHMARK_CAPTURE(BM_Heights, small_random, &SmallWorld, Pattern::kRandom)->ThreadRange(1, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, small_walk, &SmallWorld, Pattern::kWalk)->ThreadRange(1, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, large_random, &LargeWorld, Pattern::kRandom)->ThreadRange(1, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, large_walk, &LargeWorld, Pattern::kWalk)->ThreadRange(1, 2)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, small_u8_random, &SmallWorld8, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, small_u8_random, &SmallWorld8, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, small_random, &SmallWorld, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, small_walk, &SmallWorld, Pattern::kWalk)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, large_random, &LargeWorld, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, large_walk, &LargeWorld, Pattern::kWalk)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, lazy_small_random, &SmallWorldLazy, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, lazy_large_random, &LargeWorldLazy, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, lazy_large_walk, &LargeWorldLazy, Pattern::kWalk)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, lazy_small_random, &SmallWorldLazy, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, lazy_large_random, &LargeWorldLazy, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_HeightsScalar, lazy_large_walk, &LargeWorldLazy, Pattern::kWalk)->UseRealTime();
// The lazy hit path: eager vs lazy-but-resident over many small tiles, batch
// and single calls.
BENCHMARK_CAPTURE(BM_Heights, many_tiles_random, &ManyTilesWorld, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Heights, lazy_many_tiles_random, &ManyTilesWorldLazy, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Height, many_tiles_random, &ManyTilesWorld, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Height, lazy_many_tiles_random, &ManyTilesWorldLazy, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Height, lazy_large_random, &LargeWorldLazy, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Height, small_random, &SmallWorld, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Height, small_walk, &SmallWorld, Pattern::kWalk)->UseRealTime();
BENCHMARK_CAPTURE(BM_Height, large_random, &LargeWorld, Pattern::kRandom)->UseRealTime();
BENCHMARK_CAPTURE(BM_Height, large_walk, &LargeWorld, Pattern::kWalk)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
