// The tiled world: R x C tiles that share their edge samples must answer
// exactly (bit for bit) as the same grid stored as one tile, at seams and tile
// corners too; holes (missing tiles); seams that disagree.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/surface.h"
#include "unit/mesh_oracle.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

uint64_t Bits(double v) { return std::bit_cast<uint64_t>(v); }

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

struct TilingCase {
  const char* name;
  TileLayout tiled;
  SampleType type;
  bool normalize;
};

const TilingCase kTilings[] = {
    {"2x2_tiles_of_2_u8", Layout(2, 2, 2, 2), SampleType::kU8, true},
    {"3x4_tiles_of_5_u16", Layout(3, 4, 5, 5), SampleType::kU16, true},
    {"2x3_tiles_of_9x5_i16", Layout(2, 3, 9, 5), SampleType::kI16, false},
    {"4x1_tiles_of_3x6_f32", Layout(4, 1, 3, 6), SampleType::kF32, false},
    {"1x5_tiles_of_4_u16_raw", Layout(1, 5, 4, 4), SampleType::kU16, false},
};

TEST(SurfaceTiles, TiledWorldAnswersBitForBitAsItsUnsplitTwin) {
  for (const TilingCase& tc : kTilings) {
    for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
      SCOPED_TRACE(std::string(tc.name) + " " + TriangulationName(tri));
      const int64_t rows = WorldRows(tc.tiled), cols = WorldCols(tc.tiled);
      std::mt19937_64 rng(2024);
      const RawGrid grid = RandomGrid(tc.type, rows, cols, rng);

      SurfaceSpec tiled_spec;
      tiled_spec.layout = tc.tiled;
      tiled_spec.triangulation = tri;
      tiled_spec.encoding.normalize = tc.normalize;
      tiled_spec.encoding.scale = 12.5;
      tiled_spec.encoding.offset = -3.0;
      tiled_spec.frame = CentredFrame(rows, cols, 1.25, 2.5);
      SurfaceSpec whole_spec = tiled_spec;
      whole_spec.layout = Layout(1, 1, int(cols), int(rows));

      Result<Surface> tiled = Surface::Create(tiled_spec, CutIntoTiles(grid, tc.type, tiled_spec.layout));
      Result<Surface> whole = Surface::Create(whole_spec, CutIntoTiles(grid, tc.type, whole_spec.layout));
      ASSERT_TRUE(tiled.ok()) << tiled.status().message();
      ASSERT_TRUE(whole.ok()) << whole.status().message();
      ASSERT_EQ(tiled->rows(), whole->rows());
      ASSERT_EQ(tiled->cols(), whole->cols());
      EXPECT_EQ(tiled->min_height(), whole->min_height());
      EXPECT_EQ(tiled->max_height(), whole->max_height());

      const std::vector<QueryPoint> points = MakeQueryPoints(tiled_spec, rows, cols, rng, 40);
      std::vector<Point2> batch;
      for (const QueryPoint& p : points) batch.push_back({p.x, p.z});
      std::vector<double> tiled_out(batch.size()), whole_out(batch.size());
      tiled->Heights(batch, tiled_out);
      whole->Heights(batch, whole_out);

      int seam_points = 0;
      for (size_t i = 0; i < points.size(); ++i) {
        const QueryPoint& p = points[i];
        SCOPED_TRACE(PointKindName(p.kind));
        if (p.kind == PointKind::kTileSeam || p.kind == PointKind::kTileCorner) ++seam_points;
        const HeightQuery a = tiled->Height(p.x, p.z), b = whole->Height(p.x, p.z);
        EXPECT_EQ(a.status, b.status);
        EXPECT_EQ(Bits(a.height), Bits(b.height)) << a.height << " vs " << b.height;
        EXPECT_EQ(Bits(tiled_out[i]), Bits(whole_out[i]));
        const SurfaceQuery sa = tiled->SurfaceAt(p.x, p.z), sb = whole->SurfaceAt(p.x, p.z);
        EXPECT_EQ(sa.status, sb.status);
        EXPECT_EQ(Bits(sa.height), Bits(sb.height));
        for (int k = 0; k < 3; ++k) EXPECT_EQ(Bits(sa.normal[k]), Bits(sb.normal[k]));
        EXPECT_EQ(Bits(sa.slope_deg), Bits(sb.slope_deg));
      }
      EXPECT_GT(seam_points, 0);
      // Every vertex, including those on seams, decodes the same.
      for (int64_t r = 0; r < rows; ++r) {
        for (int64_t c = 0; c < cols; ++c) {
          ASSERT_EQ(tiled->VertexHeight(r, c), whole->VertexHeight(r, c)) << r << "," << c;
        }
      }
    }
  }
}

// A 2x2 world of 5x5 tiles (9x9 samples, spacing 1, origin (0, 0) so that
// x = col and z = -row) with the north-east tile (0, 1) missing.
struct HoleWorld {
  RawGrid grid;
  SurfaceSpec spec;
  std::vector<bool> missing = {false, true, false, false};
};

HoleWorld MakeHoleWorld() {
  HoleWorld w;
  std::mt19937_64 rng(99);
  w.grid = RandomGrid(SampleType::kU16, 9, 9, rng);
  w.spec.layout = Layout(2, 2, 5, 5);
  w.spec.frame = GridFrame{0, 0, 1, 1};
  return w;
}

TEST(SurfaceTiles, MissingTileIsNoDataInsideAndAgreesWithTheMeshAround) {
  const HoleWorld w = MakeHoleWorld();
  Result<Surface> s = Surface::Create(w.spec, CutIntoTiles(w.grid, SampleType::kU16, w.spec.layout, w.missing));
  ASSERT_TRUE(s.ok()) << s.status().message();
  // Strictly inside the hole: cols 4..8, rows 0..4.
  for (double x : {4.25, 5.0, 6.5, 7.999}) {
    for (double z : {-0.0, -0.5, -2.0, -3.75}) {
      EXPECT_EQ(s->Height(x, z).status, QueryStatus::kNoData) << x << "," << z;
    }
  }
  // Everywhere, the surface agrees with a mesh whose hole-tile cells are not drawn.
  const MeshOracle oracle(OracleGridFor(w.grid, SampleType::kU16, w.spec, w.missing));
  std::mt19937_64 rng(5);
  for (const QueryPoint& p : MakeQueryPoints(w.spec, 9, 9, rng, 40)) {
    SCOPED_TRACE(PointKindName(p.kind));
    const OracleAnswer truth = oracle.Cast(p.x, p.z);
    const HeightQuery q = s->Height(p.x, p.z);
    if (!truth.inside()) {
      EXPECT_EQ(q.status, QueryStatus::kOutOfBounds);
    } else if (truth.drawn_hits.empty()) {
      EXPECT_EQ(q.status, QueryStatus::kNoData);
    } else {
      EXPECT_EQ(q.status, QueryStatus::kOk);  // drawn, even on an edge the hole shares
    }
    if (q.status == QueryStatus::kOk) {
      bool any = false;
      for (const OracleHit& h : truth.drawn_hits) any |= std::fabs(h.height - q.height) <= 1e-9;
      EXPECT_TRUE(any);
    }
  }
}

// An edge between a present tile and a missing one is drawn by the present
// tile's triangles, so points on it have that tile's heights; points off it,
// inside the hole, have none. Height, Heights and SurfaceAt agree.
TEST(SurfaceTiles, EdgesSharedWithAHoleAreDrawnFromThePresentTile) {
  const HoleWorld w = MakeHoleWorld();
  Result<Surface> s = Surface::Create(w.spec, CutIntoTiles(w.grid, SampleType::kU16, w.spec.layout, w.missing));
  ASSERT_TRUE(s.ok());
  auto decoded = [&](int64_t r, int64_t c) { return DecodeSample(w.grid.at(r, c), SampleType::kU16, w.spec.encoding); };
  struct EdgeCase {
    const char* what;
    double x, z;
    QueryStatus expected;
  };
  const EdgeCase cases[] = {
      {"west edge of the hole (seam x = 4, drawn by tile (0,0))", 4.0, -1.5, QueryStatus::kOk},
      {"west edge of the hole at a vertex", 4.0, -2.0, QueryStatus::kOk},
      {"just east of the seam, in the hole", 4.001, -1.5, QueryStatus::kNoData},
      {"tile corner (4, 4): cell (4,4) is in present tile (1,1)", 4.0, -4.0, QueryStatus::kOk},
      {"south edge of the hole (seam z = -4), in tile (1,1)", 6.5, -4.0, QueryStatus::kOk},
      {"south edge of the hole at a vertex", 6.0, -4.0, QueryStatus::kOk},
      {"north-east world corner, in the hole", 8.0, 0.0, QueryStatus::kNoData},
      {"just west of the hole, in tile (0,0)", 3.999, -1.5, QueryStatus::kOk},
  };
  for (const EdgeCase& c : cases) {
    SCOPED_TRACE(c.what);
    const HeightQuery q = s->Height(c.x, c.z);
    EXPECT_EQ(q.status, c.expected) << QueryStatusName(q.status);
    EXPECT_EQ(s->SurfaceAt(c.x, c.z).status, q.status);
    double out = 0;
    const Point2 pt{c.x, c.z};
    s->Heights({&pt, 1}, {&out, 1});
    EXPECT_EQ(Bits(out), Bits(q.height));
  }
  EXPECT_EQ(s->Height(6.0, -4.0).height, decoded(4, 6));
  EXPECT_EQ(s->Height(4.0, -2.0).height, decoded(2, 4));  // the seam vertex, from tile (0,0)
  EXPECT_NEAR(s->Height(4.0, -1.5).height, 0.5 * (decoded(1, 4) + decoded(2, 4)), 1e-12);
  // Vertices on the hole's edges still have data from the present tile.
  EXPECT_EQ(s->VertexHeight(2, 4), decoded(2, 4));  // west edge, held by tile (0,0)
  EXPECT_EQ(s->VertexHeight(4, 6), decoded(4, 6));  // south edge, held by tile (1,1)
  EXPECT_EQ(s->VertexHeight(4, 4), decoded(4, 4));  // the tile corner
  EXPECT_EQ(s->VertexHeight(1, 6), std::nullopt);   // strictly inside the hole
}

TEST(SurfaceTiles, AllTilesMissingIsAllNoData) {
  SurfaceSpec spec;
  spec.layout = Layout(2, 2, 3, 3);
  Result<Surface> s = Surface::Create(spec, {std::nullopt, std::nullopt, std::nullopt, std::nullopt});
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->Height(1.0, -1.0).status, QueryStatus::kNoData);
  EXPECT_EQ(s->Height(5.0, -1.0).status, QueryStatus::kOutOfBounds);
  EXPECT_TRUE(std::isnan(s->min_height()));
  EXPECT_TRUE(std::isnan(s->max_height()));
  EXPECT_EQ(s->sample_bytes(), 0u);
}

// Disagreeing seams are a load error naming both tiles and the first
// differing sample (API.md section 2).
struct SeamCase {
  const char* what;
  int64_t row, col;              // the world sample made to disagree (in one tile only)
  int bad_tile_r, bad_tile_c;    // which tile gets the changed copy
  int local_row, local_col;      // its position in that tile
  const char* first_label;       // the two labels the message must name
  const char* second_label;
};

const SeamCase kSeams[] = {
    {"east seam", 2, 4, 0, 1, 2, 0, "tiles/r0_c0.png", "tiles/r0_c1.png"},
    {"south seam", 4, 1, 1, 0, 0, 1, "tiles/r0_c0.png", "tiles/r1_c0.png"},
    {"south seam of the east column", 4, 7, 0, 1, 4, 3, "tiles/r0_c1.png", "tiles/r1_c1.png"},
};

TEST(SurfaceTiles, DisagreeingSeamFailsNamingBothTilesAndTheSample) {
  for (const SeamCase& c : kSeams) {
    SCOPED_TRACE(c.what);
    std::mt19937_64 rng(3);
    const RawGrid grid = RandomGrid(SampleType::kU16, 9, 9, rng);
    SurfaceSpec spec;
    spec.layout = Layout(2, 2, 5, 5);
    std::vector<std::optional<Tile>> tiles = CutIntoTiles(grid, SampleType::kU16, spec.layout);
    // Rebuild the bad tile with one changed sample.
    std::vector<double> raw;
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) raw.push_back(grid.at(c.bad_tile_r * 4 + i, c.bad_tile_c * 4 + j));
    }
    double& v = raw[size_t(c.local_row * 5 + c.local_col)];
    v = v == 0 ? 1 : v - 1;
    tiles[size_t(c.bad_tile_r * 2 + c.bad_tile_c)] =
        MakeTile(SampleType::kU16, 5, 5, raw, TileLabel(c.bad_tile_r, c.bad_tile_c));
    Result<Surface> s = Surface::Create(spec, std::move(tiles));
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.status().code(), StatusCode::kFailedPrecondition);
    const std::string& m = s.status().message();
    EXPECT_TRUE(Contains(m, c.first_label)) << m;
    EXPECT_TRUE(Contains(m, c.second_label)) << m;
    EXPECT_TRUE(Contains(m, "row " + std::to_string(c.row) + ", col " + std::to_string(c.col))) << m;
  }
}

TEST(SurfaceTiles, SeamMessageNamesTheFirstDifferingSample) {
  std::mt19937_64 rng(4);
  const RawGrid grid = RandomGrid(SampleType::kI16, 5, 9, rng);
  SurfaceSpec spec;
  spec.layout = Layout(1, 2, 5, 5);
  std::vector<double> east;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) east.push_back(grid.at(i, 4 + j));
  }
  east[1 * 5] += 1;  // world (1, 4)
  east[3 * 5] += 1;  // world (3, 4)
  std::vector<std::optional<Tile>> tiles = CutIntoTiles(grid, SampleType::kI16, spec.layout);
  tiles[1] = MakeTile(SampleType::kI16, 5, 5, east, "east.r16");
  Result<Surface> s = Surface::Create(spec, std::move(tiles));
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(Contains(s.status().message(), "row 1, col 4")) << s.status().message();
  EXPECT_FALSE(Contains(s.status().message(), "row 3, col 4")) << s.status().message();
}

TEST(SurfaceTiles, NaNOnBothSidesOfASeamAgrees) {
  RawGrid grid{3, 5, std::vector<double>(15, 1.0)};
  grid.at(1, 2) = std::nan("");  // on the seam between the two 3x3 tiles
  SurfaceSpec spec;
  spec.layout = Layout(1, 2, 3, 3);
  Result<Surface> s = Surface::Create(spec, CutIntoTiles(grid, SampleType::kF32, spec.layout));
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->Height(2.0, -1.0).status, QueryStatus::kNoData);
}

// Tiles that meet only at a corner share one sample, too. When both tiles
// that would link them through edges are holes, nothing compares that sample:
// Create accepted such a world before 8bc2b31, and the height at the corner
// depended on the side it was approached from (a discontinuity no unsplit
// heightmap can have). Regression test for the corner check.
TEST(SurfaceTiles, DiagonalTilesDisagreeingOnTheirSharedCornerFailCreate) {
  for (bool anti : {false, true}) {
    SCOPED_TRACE(anti ? "tiles (0,1) and (1,0) present" : "tiles (0,0) and (1,1) present");
    RawGrid grid{5, 5, std::vector<double>(25, 10.0)};
    SurfaceSpec spec;
    spec.layout = Layout(2, 2, 3, 3);
    const std::vector<bool> missing = anti ? std::vector<bool>{true, false, false, true}
                                           : std::vector<bool>{false, true, true, false};
    std::vector<std::optional<Tile>> tiles = CutIntoTiles(grid, SampleType::kU16, spec.layout, missing);
    // The second present tile stores 99 at the shared corner, world (2, 2).
    std::vector<double> raw(9, 10.0);
    raw[anti ? 2 : 0] = 99;  // tile (1,0)'s north-east corner, or tile (1,1)'s north-west one
    const int r = 1, c = anti ? 0 : 1;
    tiles[size_t(r * 2 + c)] = MakeTile(SampleType::kU16, 3, 3, raw, TileLabel(r, c));
    Result<Surface> s = Surface::Create(spec, std::move(tiles));
    EXPECT_FALSE(s.ok()) << "Create accepted tiles that disagree on their shared corner sample (row 2, col 2)";
    if (!s.ok()) {
      EXPECT_EQ(s.status().code(), StatusCode::kFailedPrecondition);
      EXPECT_TRUE(Contains(s.status().message(), "row 2, col 2")) << s.status().message();
    }
  }
}

}  // namespace
}  // namespace terrain::testing
