// Property tests: Surface against the brute-force MeshOracle over random
// heightmaps, every sample type, the three triangulations, degenerate and
// non-square shapes, and points of every kind (random_terrain.h).
//
// Tolerance: heights agree within 1e-9 * max(1, H), H = the largest |vertex
// height| of the world (the oracle's barycentric arithmetic rounds relative
// to the vertex heights, not to the answer). Normals within 1e-9 (unit).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <tuple>

#include "core/surface.h"
#include "unit/mesh_oracle.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

struct WorldCase {
  const char* name;
  TileLayout layout;
  SampleType type;
  bool normalize;
  double scale, offset;
  double dx, dz;
  bool centred;            // else an off-centre origin
  double nodata_fraction;  // share of samples turned into holes
};

// Table: shapes (degenerate, square, tall, wide, tiled) x encodings.
const WorldCase kWorlds[] = {
    {"one_cell_u8_norm", Layout(1, 1, 2, 2), SampleType::kU8, true, 50.0, 0.0, 1.0, 1.0, true, 0},
    {"tiles2x2_size2_u16_norm", Layout(2, 2, 2, 2), SampleType::kU16, true, 1000.0, -10.0, 2.0, 2.0, true, 0},
    {"square_9x9_u16_raw", Layout(1, 1, 9, 9), SampleType::kU16, false, 0.01, 100.0, 1.0, 1.0, true, 0},
    {"tall_17x2_i16", Layout(1, 1, 2, 17), SampleType::kI16, false, 0.1, 0.0, 3.0, 0.5, true, 0},
    {"wide_2x17_f32", Layout(1, 1, 17, 2), SampleType::kF32, false, 1.0, 0.0, 0.25, 4.0, true, 0},
    {"nonsquare_5x9_u8_raw", Layout(1, 1, 9, 5), SampleType::kU8, false, 2.0, -3.0, 1.5, 0.75, false, 0},
    {"tiled_3x2_of_5x4_u16", Layout(3, 2, 5, 4), SampleType::kU16, true, 300.0, 5.0, 10.0, 10.0, true, 0},
    {"tiled_2x3_of_4x4_f32_offset", Layout(2, 3, 4, 4), SampleType::kF32, false, 0.5, 7.0, 1.0, 2.0, false, 0},
    {"tiled_2x2_of_5_i16_nodata", Layout(2, 2, 5, 5), SampleType::kI16, false, 1.0, 0.0, 1.0, 1.0, true, 0.1},
    {"tiled_2x2_of_5_f32_nan", Layout(2, 2, 5, 5), SampleType::kF32, false, 1.0, 0.0, 2.0, 1.0, true, 0.1},
    {"tiled_3x3_of_3_u8_nodata", Layout(3, 3, 3, 3), SampleType::kU8, true, 10.0, 0.0, 1.0, 1.0, false, 0.15},
};

using Param = std::tuple<int, Triangulation, uint64_t>;  // world index, triangulation, seed

class SurfaceVsOracle : public ::testing::TestWithParam<Param> {};

std::string Describe(const QueryPoint& p) {
  std::ostringstream os;
  os.precision(17);
  os << PointKindName(p.kind) << " point (x " << p.x << ", z " << p.z << "), cell coords (c " << p.c
     << ", d " << p.d << ")";
  return os.str();
}

TEST_P(SurfaceVsOracle, HeightsNormalsAndStatusesMatchTheMesh) {
  const auto [world_index, triangulation, seed] = GetParam();
  const WorldCase& w = kWorlds[world_index];
  std::mt19937_64 rng(seed);
  const int64_t rows = WorldRows(w.layout), cols = WorldCols(w.layout);

  SurfaceSpec spec;
  spec.layout = w.layout;
  spec.triangulation = triangulation;
  spec.encoding.scale = w.scale;
  spec.encoding.offset = w.offset;
  spec.encoding.normalize = w.normalize;
  spec.frame = w.centred ? CentredFrame(rows, cols, w.dx, w.dz) : GridFrame{123.25, -40.5, w.dx, w.dz};

  RawGrid grid = RandomGrid(w.type, rows, cols, rng);
  if (w.nodata_fraction > 0) {
    // Integer types use a nodata value; f32 uses NaN samples.
    const double marker = w.type == SampleType::kF32 ? std::nan("") : (w.type == SampleType::kI16 ? -32768.0 : 0.0);
    if (w.type != SampleType::kF32) spec.encoding.nodata = marker;
    std::bernoulli_distribution hole(w.nodata_fraction);
    for (double& v : grid.raw) {
      if (hole(rng)) v = marker;
      else if (spec.encoding.nodata && v == *spec.encoding.nodata) v += 1;  // keep data samples data
    }
  }

  Result<Surface> made = Surface::Create(spec, CutIntoTiles(grid, w.type, w.layout));
  ASSERT_TRUE(made.ok()) << made.status().message();
  const Surface& surface = *made;
  ASSERT_EQ(surface.rows(), rows);
  ASSERT_EQ(surface.cols(), cols);
  const MeshOracle oracle(OracleGridFor(grid, w.type, spec));

  double max_abs = 1.0;
  for (double raw : grid.raw) {
    if (!IsHoleSample(raw, spec.encoding)) max_abs = std::max(max_abs, std::fabs(DecodeSample(raw, w.type, spec.encoding)));
  }
  const double tol = 1e-9 * max_abs;
  constexpr double kNormalTol = 1e-9;

  const std::vector<QueryPoint> points = MakeQueryPoints(spec, rows, cols, rng, 24);
  int ok_count = 0, nodata_count = 0, out_count = 0;
  for (const QueryPoint& p : points) {
    SCOPED_TRACE(Describe(p));
    const OracleAnswer truth = oracle.Cast(p.x, p.z);
    const HeightQuery q = surface.Height(p.x, p.z);
    const SurfaceQuery sq = surface.SurfaceAt(p.x, p.z);
    ASSERT_EQ(sq.status, q.status);

    if (!KindIsInside(p.kind)) {
      ASSERT_FALSE(truth.inside()) << "oracle sanity: generated outside point hits the mesh";
      EXPECT_EQ(q.status, QueryStatus::kOutOfBounds) << QueryStatusName(q.status);
      EXPECT_TRUE(std::isnan(q.height));
      ++out_count;
      continue;
    }
    ASSERT_TRUE(truth.inside()) << "oracle sanity: generated inside point misses the mesh";
    if (truth.drawn_hits.empty()) {  // only holes under the point
      EXPECT_EQ(q.status, QueryStatus::kNoData) << QueryStatusName(q.status);
    }
    if (!truth.drawn_hits.empty()) {  // a drawn face under the point (maybe a hole beside it, on an edge)
      EXPECT_EQ(q.status, QueryStatus::kOk) << QueryStatusName(q.status);
    }
    if (q.status == QueryStatus::kNoData) {
      EXPECT_TRUE(truth.touches_hole) << "no_data where the mesh has no hole";
      EXPECT_TRUE(std::isnan(q.height));
      ++nodata_count;
      continue;
    }
    ASSERT_EQ(q.status, QueryStatus::kOk) << QueryStatusName(q.status);
    ++ok_count;
    EXPECT_EQ(std::bit_cast<uint64_t>(sq.height), std::bit_cast<uint64_t>(q.height))
        << "SurfaceAt and Height disagree";

    // The height is that of a drawn face under the point, and the normal is
    // that face's normal (on shared edges, one of the faces that give this height).
    bool matched = false;
    double nearest = INFINITY;
    for (const OracleHit& hit : truth.drawn_hits) {
      nearest = std::min(nearest, std::fabs(hit.height - q.height));
      if (std::fabs(hit.height - q.height) > tol) continue;
      const Vec3 n = oracle.Normal(hit.face);
      if (std::fabs(n[0] - sq.normal[0]) <= kNormalTol && std::fabs(n[1] - sq.normal[1]) <= kNormalTol &&
          std::fabs(n[2] - sq.normal[2]) <= kNormalTol) {
        matched = true;
      }
    }
    EXPECT_LE(nearest, tol) << "height " << q.height;
    EXPECT_TRUE(matched) << "normal (" << sq.normal[0] << ", " << sq.normal[1] << ", " << sq.normal[2]
                         << ") is no face's under the point";

    // Normal invariants: unit, up, perpendicular to the face's edges when the
    // face is unique; slope = acos(ny) (checked through cos and sin, which are
    // well-conditioned near 0 degrees where acos is not).
    const Vec3 n{sq.normal[0], sq.normal[1], sq.normal[2]};
    EXPECT_NEAR(Norm(n), 1.0, 1e-12);
    EXPECT_GT(n[1], 0.0);
    if (truth.drawn_hits.size() == 1) {
      for (const Vec3& e : oracle.Edges(truth.drawn_hits[0].face)) {
        EXPECT_NEAR(Dot(n, e) / Norm(e), 0.0, kNormalTol);
      }
    }
    const double slope_rad = sq.slope_deg * M_PI / 180.0;
    EXPECT_NEAR(std::cos(slope_rad), n[1], 1e-12);
    EXPECT_NEAR(std::sin(slope_rad), std::hypot(n[0], n[2]), 1e-12);
    EXPECT_GE(sq.slope_deg, 0.0);
    EXPECT_LT(sq.slope_deg, 90.0);
  }
  // The generator did produce every class of answer it was meant to.
  EXPECT_GT(ok_count, 0);
  EXPECT_GT(out_count, 0);
  if (w.nodata_fraction == 0) {
    EXPECT_EQ(nodata_count, 0);
  }
}

std::string ParamName(const ::testing::TestParamInfo<Param>& info) {
  const auto [world, tri, seed] = info.param;
  return std::string(kWorlds[world].name) + "_" + TriangulationName(tri) + "_seed" + std::to_string(seed);
}

INSTANTIATE_TEST_SUITE_P(
    RandomWorlds, SurfaceVsOracle,
    ::testing::Combine(::testing::Range(0, int(std::size(kWorlds))),
                       ::testing::Values(Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating),
                       ::testing::Values(uint64_t{1}, uint64_t{42}, uint64_t{0x5eed5eed})),
    ParamName);

// The oracle itself must not be trivially agreeable: a different
// triangulation gives a different height somewhere inside a cell.
TEST(MeshOracleSanity, TriangulationsDisagreeOffTheDiagonal) {
  MeshOracle::Grid g;
  g.rows = 2;
  g.cols = 2;
  g.heights = {0, 0, 0, 1};  // only D raised
  MeshOracle::Grid ad = g;
  ad.triangulation = Triangulation::kAD;
  // (s, t) = (0.25, 0.5): bc -> ABC = 0; ad -> ADC = A + s(D-C) + t(C-A) = 0.25.
  const OracleAnswer a = MeshOracle(g).Cast(0.25, -0.5), b = MeshOracle(ad).Cast(0.25, -0.5);
  ASSERT_EQ(a.drawn_hits.size(), 1u);
  ASSERT_EQ(b.drawn_hits.size(), 1u);
  EXPECT_NEAR(a.drawn_hits[0].height, 0.0, 1e-15);
  EXPECT_NEAR(b.drawn_hits[0].height, 0.25, 1e-15);
}

}  // namespace
}  // namespace terrain::testing
