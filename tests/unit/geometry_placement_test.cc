// Place / GroundUnderDisc / RotationFromUp.
//
// Radius 0: against Surface::SurfaceAt (position y = height + offset, normal
// and slope of the face under the point, per-object statuses), the rotation
// checked by turning +y with it (our own quaternion rotation).
// Radius > 0: against DiscExtremes (geometry_test_util.h), an exact maximum
// and minimum of the oracle mesh over the closed disc computed independently
// (edge chords clipped to the disc, rim arcs inside each face), and against a
// dense sampling of the disc (2000 random interior points, 720 rim points,
// every vertex inside) which the answer must bound.
// Tolerances: extremes within 1e-9 * max(1, |h|max) of the exact ones; the
// dense samples within the same of [ground_min, ground_max]; rotations 1e-12.
// Discs whose rim is within 1e-9 of a hole (a tangency) are not judged on
// no_data, since either answer is right there.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/placement.h"
#include "core/surface.h"
#include "unit/geometry_test_util.h"
#include "unit/mesh_oracle.h"
#include "unit/random_terrain.h"

namespace terrain::testing::geo {
namespace {

using Param = std::tuple<int, Triangulation, uint64_t>;

std::string ParamName(const ::testing::TestParamInfo<Param>& info) {
  const auto [world, tri, seed] = info.param;
  std::string name =
      std::string(GeometryWorlds()[world].name) + "_" + TriangulationName(tri) + "_seed" + std::to_string(seed);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

void ExpectUnitQuaternionTakingUpTo(const std::array<double, 4>& q, const std::array<double, 3>& n, double slope_deg) {
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12) << "not unit";
  const Vec3 up = Rotate(q, {0, 1, 0});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(up[i], n[i], 1e-12) << "R(+y)[" << i << "]";
  // The shortest rotation: its axis is horizontal and its angle is the slope.
  EXPECT_NEAR(q[1], 0.0, 1e-15);
  EXPECT_NEAR(q[3], std::cos(0.5 * slope_deg * M_PI / 180.0), 1e-12);
}

PlacementStatus Expected(QueryStatus s) {
  switch (s) {
    case QueryStatus::kOk: return PlacementStatus::kOk;
    case QueryStatus::kOutOfBounds: return PlacementStatus::kOutOfBounds;
    case QueryStatus::kNoData: return PlacementStatus::kNoData;
    // Finite coordinates too far to locate are simply not on the terrain.
    case QueryStatus::kInvalid: return PlacementStatus::kOutOfBounds;
    // A tile that cannot be loaded now is ground without a height (the
    // handler then answers 503 from the thread's TileFailureScope).
    case QueryStatus::kUnavailable: return PlacementStatus::kNoData;
  }
  return PlacementStatus::kInvalid;
}

// ---------------------------------------------------------------------------
// Radius 0.

class PlaceRadiusZero : public ::testing::TestWithParam<Param> {};

TEST_P(PlaceRadiusZero, IsTheWalkingCameraOverSurfaceAt) {
  const auto [world_index, tri, seed] = GetParam();
  std::string error;
  const World w = MakeWorld(GeometryWorlds()[world_index], tri, seed, &error);
  ASSERT_TRUE(w.surface.has_value()) << error;
  const Surface& s = *w.surface;
  std::mt19937_64 rng(seed + 1000);
  std::uniform_real_distribution<double> off(-5.0, 5.0);
  int ok = 0, steep = 0;
  for (const QueryPoint& p : MakeQueryPoints(w.spec, s.rows(), s.cols(), rng, 8)) {
    SCOPED_TRACE(std::string(PointKindName(p.kind)) + " (" + std::to_string(p.x) + ", " + std::to_string(p.z) + ")");
    const SurfaceQuery q = s.SurfaceAt(p.x, p.z);
    PlacementRequest r;
    r.x = p.x;
    r.z = p.z;
    r.offset = off(rng);
    r.align_to_normal = true;
    const Placement got = Place(s, r);
    ASSERT_EQ(got.status, Expected(q.status)) << PlacementStatusName(got.status);
    if (q.status != QueryStatus::kOk) continue;
    ++ok;
    EXPECT_EQ(got.position[0], p.x);
    EXPECT_EQ(got.position[1], q.height + r.offset);
    EXPECT_EQ(got.position[2], p.z);
    EXPECT_EQ(got.normal, q.normal);
    EXPECT_EQ(got.slope_deg, q.slope_deg);
    EXPECT_EQ(got.ground_min, q.height);
    EXPECT_EQ(got.ground_max, q.height);
    ExpectUnitQuaternionTakingUpTo(got.rotation, got.normal, got.slope_deg);

    r.align_to_normal = false;  // up: the identity
    const Placement up = Place(s, r);
    ASSERT_EQ(up.status, PlacementStatus::kOk);
    EXPECT_EQ(up.rotation, (std::array<double, 4>{0, 0, 0, 1}));
    EXPECT_EQ(up.position, got.position);

    // max_slope_deg: the face's own slope passes, anything below it fails.
    r.max_slope_deg = q.slope_deg;
    EXPECT_EQ(Place(s, r).status, PlacementStatus::kOk) << "slope equal to the limit";
    if (q.slope_deg > 1e-6) {
      r.max_slope_deg = q.slope_deg * (1 - 1e-9);
      EXPECT_EQ(Place(s, r).status, PlacementStatus::kTooSteep) << "slope " << q.slope_deg;
      r.max_slope_deg = 0;
      EXPECT_EQ(Place(s, r).status, PlacementStatus::kTooSteep);
      ++steep;
    }
  }
  EXPECT_GT(ok, 0);
  EXPECT_GT(steep, 0);
}

INSTANTIATE_TEST_SUITE_P(RandomWorlds, PlaceRadiusZero,
                         ::testing::Combine(::testing::Range(0, int(GeometryWorlds().size())),
                                            ::testing::Values(Triangulation::kBC, Triangulation::kAD,
                                                              Triangulation::kAlternating),
                                            ::testing::Values(uint64_t{7})),
                         ParamName);

// ---------------------------------------------------------------------------
// Radius > 0 against the exact disc extremes and a dense sampling.

class PlaceDiscVsOracle : public ::testing::TestWithParam<Param> {};

TEST_P(PlaceDiscVsOracle, GroundUnderDiscIsTheExactExtremeOfTheMesh) {
  const auto [world_index, tri, seed] = GetParam();
  std::string error;
  const World w = MakeWorld(GeometryWorlds()[world_index], tri, seed, &error);
  ASSERT_TRUE(w.surface.has_value()) << error;
  const Surface& s = *w.surface;
  const MeshOracle& mesh = *w.oracle;
  const GridFrame& f = w.spec.frame;
  const Bounds& b = w.bounds;
  const double tol = 1e-9 * w.max_abs_h;
  const double cell = std::min(f.spacing_x, f.spacing_z);
  const double min_extent = std::min(b.max_x - b.min_x, b.max_z - b.min_z);
  std::mt19937_64 rng(seed * 31 + 5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  int judged_ok = 0, judged_nodata = 0, judged_out = 0;
  for (int n = 0; n < 150; ++n) {
    // Radii from a fraction of a cell to a few cells; centres anywhere, some on vertices.
    double r = cell * (n % 3 == 0 ? 0.05 + 0.3 * unit(rng) : 0.3 + 2.5 * unit(rng));
    if (n % 2 == 0) r = std::min(r, 0.45 * min_extent * (0.2 + 0.8 * unit(rng)));  // often fits the world
    double cx = b.min_x + unit(rng) * (b.max_x - b.min_x), cz = b.min_z + unit(rng) * (b.max_z - b.min_z);
    if (n % 5 == 0) {  // on a vertex
      cx = f.origin_x + std::floor(unit(rng) * double(s.cols())) * f.spacing_x;
      cz = f.origin_z - std::floor(unit(rng) * double(s.rows())) * f.spacing_z;
    }
    std::ostringstream trace;
    trace.precision(17);
    trace << "disc centre (" << cx << ", " << cz << ") radius " << r;
    SCOPED_TRACE(trace.str());

    PlacementRequest req;
    req.x = cx;
    req.z = cz;
    req.radius = r;
    req.offset = 1.5;
    const Placement got = Place(s, req);
    double gmin = 0, gmax = 0;
    PlacementStatus gstatus = PlacementStatus::kOk;
    const bool gok = GroundUnderDisc(s, cx, cz, r, &gmin, &gmax, &gstatus);

    const bool leaves = cx - r < b.min_x || cx + r > b.max_x || cz - r < b.min_z || cz + r > b.max_z;
    if (leaves) {
      // Clear-cut only when it leaves by more than the bounds slack.
      const double by = std::max({b.min_x - (cx - r), (cx + r) - b.max_x, b.min_z - (cz - r), (cz + r) - b.max_z});
      if (by > 1e-6 * cell) {
        EXPECT_FALSE(gok);
        EXPECT_EQ(gstatus, PlacementStatus::kOutOfBounds) << PlacementStatusName(gstatus);
        // Place checks the centre first: a centre on a hole is no_data even
        // if the disc also leaves the terrain (both reasons hold; either is right).
        const QueryStatus centre = s.SurfaceAt(cx, cz).status;
        if (centre == QueryStatus::kNoData) {
          EXPECT_TRUE(got.status == PlacementStatus::kOutOfBounds || got.status == PlacementStatus::kNoData)
              << PlacementStatusName(got.status);
        } else {
          EXPECT_EQ(got.status, PlacementStatus::kOutOfBounds) << PlacementStatusName(got.status);
        }
        ++judged_out;
      }
      continue;
    }
    const DiscTruth truth = DiscExtremes(mesh, cx, cz, r);
    if (truth.hole_margin < 1e-9 * cell) continue;  // tangent to a hole: either answer
    if (truth.touches_hole) {
      EXPECT_FALSE(gok);
      EXPECT_EQ(gstatus, PlacementStatus::kNoData) << PlacementStatusName(gstatus);
      EXPECT_EQ(got.status, PlacementStatus::kNoData) << PlacementStatusName(got.status);
      ++judged_nodata;
      continue;
    }
    ASSERT_TRUE(gok) << PlacementStatusName(gstatus);
    ASSERT_EQ(got.status, PlacementStatus::kOk) << PlacementStatusName(got.status);
    ++judged_ok;
    EXPECT_NEAR(gmax, truth.max, tol) << "ground_max vs the exact maximum";
    EXPECT_NEAR(gmin, truth.min, tol) << "ground_min vs the exact minimum";
    EXPECT_EQ(got.ground_max, gmax);
    EXPECT_EQ(got.ground_min, gmin);
    EXPECT_EQ(got.position[1], gmax + 1.5) << "the base sits on the highest ground";
    const SurfaceQuery centre = s.SurfaceAt(cx, cz);
    EXPECT_EQ(got.normal, centre.normal) << "normal of the face under the centre";

    // Dense sampling: every sampled height lies within [ground_min, ground_max].
    std::vector<std::array<double, 2>> pts;
    for (int i = 0; i < 2000; ++i) {
      const double a = unit(rng) * 2 * M_PI, rr = r * std::sqrt(unit(rng));
      pts.push_back({cx + rr * std::cos(a), cz + rr * std::sin(a)});
    }
    for (int i = 0; i < 720; ++i) {
      const double a = (i + 0.5) * (2 * M_PI / 720);
      pts.push_back({cx + r * (1 - 1e-12) * std::cos(a), cz + r * (1 - 1e-12) * std::sin(a)});
    }
    for (int64_t i = 0; i < s.rows(); ++i) {
      for (int64_t j = 0; j < s.cols(); ++j) {
        const double x = f.origin_x + double(j) * f.spacing_x, z = f.origin_z - double(i) * f.spacing_z;
        if (std::hypot(x - cx, z - cz) <= r) pts.push_back({x, z});
      }
    }
    double sampled_max = -kInf, sampled_min = kInf;
    for (const auto& p : pts) {
      const HeightQuery h = s.Height(p[0], p[1]);
      if (h.status != QueryStatus::kOk) continue;  // a seam next to a hole, by Surface's edge rule
      sampled_max = std::max(sampled_max, h.height);
      sampled_min = std::min(sampled_min, h.height);
    }
    EXPECT_LE(sampled_max, gmax + tol) << "a sampled point is above ground_max";
    EXPECT_GE(sampled_min, gmin - tol) << "a sampled point is below ground_min";
    // And the sampling comes close to the extremes (the slack is the largest
    // slope times the rim's sampling gap, generous): it is not a bound of something else.
    const double gap = 2 * M_PI * r / 720;
    const double max_slope = (w.max_h - w.min_h) / cell * 2 + 1;
    EXPECT_GE(sampled_max, gmax - max_slope * gap * 2 - tol);
    EXPECT_LE(sampled_min, gmin + max_slope * gap * 2 + tol);
  }
  EXPECT_GT(judged_ok, 3);
  EXPECT_GT(judged_out, 0);
  if (GeometryWorlds()[world_index].nodata_fraction > 0 || !GeometryWorlds()[world_index].missing.empty()) {
    EXPECT_GT(judged_nodata, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(RandomWorlds, PlaceDiscVsOracle,
                         ::testing::Combine(::testing::Range(0, int(GeometryWorlds().size())),
                                            ::testing::Values(Triangulation::kBC, Triangulation::kAD,
                                                              Triangulation::kAlternating),
                                            ::testing::Values(uint64_t{1}, uint64_t{77})),
                         ParamName);

// ---------------------------------------------------------------------------
// Hand-computed cases.

// An f32 world of n x n samples, spacing 1, centred, heights h(x, z) at the vertices.
template <typename F>
Surface HandSurface(int n, F h, Triangulation tri = Triangulation::kBC, std::optional<double> nodata = std::nullopt) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, n, n);
  spec.frame = CentredFrame(n, n, 1.0, 1.0);
  spec.encoding.normalize = false;
  spec.encoding.nodata = nodata;
  spec.triangulation = tri;
  std::vector<double> raw;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) raw.push_back(h(spec.frame.origin_x + j, spec.frame.origin_z - i, i, j));
  }
  Result<Surface> s = Surface::Create(spec, {MakeTile(SampleType::kF32, n, n, raw, "hand")});
  EXPECT_TRUE(s.ok()) << s.status().message();
  return std::move(*s);
}

// On a plane y = a x + b z + c the disc's extremes are the centre's value
// plus and minus r |grad|, whatever the triangulation (the plane is exact in f32).
TEST(PlaceHand, PlaneDiscExtremesAreCentrePlusMinusRadiusTimesGradient) {
  const double a = 0.5, bz = -0.25, c = 3.0;
  for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
    SCOPED_TRACE(TriangulationName(tri));
    const Surface s = HandSurface(9, [&](double x, double z, int, int) { return a * x + bz * z + c; }, tri);
    const struct {
      double x, z, r;
    } discs[] = {{0.3, -0.2, 1.5}, {0, 0, 1}, {-2.1, 1.7, 0.25}, {1, 1, 3}, {0.5, -0.5, 0.01}, {-1, -1, 2.999}};
    for (const auto& d : discs) {
      SCOPED_TRACE("centre (" + std::to_string(d.x) + ", " + std::to_string(d.z) + ") r " + std::to_string(d.r));
      PlacementRequest req;
      req.x = d.x;
      req.z = d.z;
      req.radius = d.r;
      req.align_to_normal = true;
      const Placement p = Place(s, req);
      ASSERT_EQ(p.status, PlacementStatus::kOk) << PlacementStatusName(p.status);
      const double centre = a * d.x + bz * d.z + c, g = std::hypot(a, bz);
      EXPECT_NEAR(p.ground_max, centre + d.r * g, 1e-12);
      EXPECT_NEAR(p.ground_min, centre - d.r * g, 1e-12);
      EXPECT_NEAR(p.position[1], centre + d.r * g, 1e-12);
      const double len = std::sqrt(a * a + bz * bz + 1);
      EXPECT_NEAR(p.normal[0], -a / len, 1e-12);
      EXPECT_NEAR(p.normal[1], 1 / len, 1e-12);
      EXPECT_NEAR(p.normal[2], -bz / len, 1e-12);
      EXPECT_NEAR(p.slope_deg, std::atan(g) * 180 / M_PI, 1e-12);
      ExpectUnitQuaternionTakingUpTo(p.rotation, p.normal, p.slope_deg);
    }
  }
}

// A spike of 10 on one vertex, 0 elsewhere, disc centred on the spike. The
// max is the spike. The min lies on the rim: in a face with a right angle at
// the spike the height falls as 10 (1 - |s| - |t|), lowest at 45 degrees
// (10 (1 - r sqrt 2)); in a face with a 45-degree corner there it falls as
// 10 (1 - max(|s|, |t|)), lowest 10 (1 - r). bc and ad put right angles at
// every vertex; alternating puts them only at even vertices (row + col even),
// odd vertices having eight 45-degree corners around them.
TEST(PlaceHand, DiscCentredOnASpikeVertex) {
  const struct {
    const char* name;
    Triangulation tri;
    int row, col;
    double r;
    double min;
  } cases[] = {
      {"bc_r0.5", Triangulation::kBC, 2, 2, 0.5, 10 - 5 * M_SQRT2},
      {"bc_odd_vertex_r0.5", Triangulation::kBC, 2, 1, 0.5, 10 - 5 * M_SQRT2},
      {"ad_r0.5", Triangulation::kAD, 2, 2, 0.5, 10 - 5 * M_SQRT2},
      {"alternating_even_r0.5", Triangulation::kAlternating, 2, 2, 0.5, 10 - 5 * M_SQRT2},
      {"alternating_odd_r0.5", Triangulation::kAlternating, 2, 1, 0.5, 5},
      {"alternating_odd_r0.7", Triangulation::kAlternating, 2, 1, 0.7, 3},
      {"bc_r1_reaches_neighbours", Triangulation::kBC, 2, 2, 1.0, 0},
      {"ad_r1.5", Triangulation::kAD, 2, 2, 1.5, 0},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Surface s =
        HandSurface(5, [&](double, double, int i, int j) { return i == c.row && j == c.col ? 10.0 : 0.0; }, c.tri);
    const double x = -2.0 + c.col, z = 2.0 - c.row;
    double lo = 0, hi = 0;
    PlacementStatus st;
    ASSERT_TRUE(GroundUnderDisc(s, x, z, c.r, &lo, &hi, &st)) << PlacementStatusName(st);
    EXPECT_NEAR(hi, 10.0, 1e-12);
    EXPECT_NEAR(lo, c.min, 1e-12);
    // The normal at a vertex is that of the face Surface::SurfaceAt picks there (deterministic).
    PlacementRequest req;
    req.x = x;
    req.z = z;
    req.radius = c.r;
    const Placement p = Place(s, req);
    ASSERT_EQ(p.status, PlacementStatus::kOk);
    EXPECT_EQ(p.normal, s.SurfaceAt(x, z).normal);
    EXPECT_EQ(Place(s, req).normal, p.normal) << "deterministic";
  }
}

// A disc wholly inside one triangle: the face's plane over the disc.
TEST(PlaceHand, DiscInsideOneTriangle) {
  // Cell (0, 0) of a 2 x 2 world, spacing 1, x in [-0.5, 0.5], z in [-0.5, 0.5]:
  // A (-0.5, 0.5) = 1, B (0.5, 0.5) = 3, C (-0.5, -0.5) = 2, D = 7. ABC (bc) holds (-0.25, 0.25).
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 2, 2);
  spec.frame = CentredFrame(2, 2, 1.0, 1.0);
  spec.encoding.normalize = false;
  const Surface s = std::move(*Surface::Create(spec, {MakeTile(SampleType::kF32, 2, 2, {1, 3, 2, 7}, "one")}));
  // ABC: y = A + s (B - A) + t (C - A) = 1 + 2 s + t, s = x + 0.5, t = 0.5 - z:
  // dy/dx = 2, dy/dz = -1, |grad| = sqrt 5.
  const double cx = -0.25, cz = 0.25, r = 0.1;
  const double centre = 1 + 2 * (cx + 0.5) + (0.5 - cz);
  double lo, hi;
  PlacementStatus st;
  ASSERT_TRUE(GroundUnderDisc(s, cx, cz, r, &lo, &hi, &st));
  EXPECT_NEAR(hi, centre + r * std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(lo, centre - r * std::sqrt(5.0), 1e-12);
  // The disc crossing the diagonal into DCB (steeper there) picks up DCB's rim point.
  const DiscTruth t = DiscExtremes(
      MeshOracle({2, 2, {1, 3, 2, 7}, {}, {}, -0.5, 0.5, 1, 1, Triangulation::kBC}), 0.0, 0.0, 0.3);
  ASSERT_TRUE(GroundUnderDisc(s, 0.0, 0.0, 0.3, &lo, &hi, &st));
  EXPECT_NEAR(hi, t.max, 1e-12);
  EXPECT_NEAR(lo, t.min, 1e-12);
  // DCB: y = D + (1 - s)(C - D) + (1 - t)(B - D) = 7 - 5 (1 - s) - 4 (1 - t): dy/ds = 5, dy/dt = 4.
  // At the centre (s = t = 0.5, on the diagonal) y = 2.5; up the gradient the rim point is at
  // s = 0.5 + 0.3 * 5 / sqrt 41, t = 0.5 + 0.3 * 4 / sqrt 41 (s + t = 1.42 > 1: inside DCB), so the
  // max is 2.5 + 0.3 sqrt 41 (no vertex is within 0.3 of the centre).
  EXPECT_NEAR(hi, 2.5 + 0.3 * std::sqrt(41.0), 1e-12);
}

TEST(PlaceHand, DiscLeavingTheTerrainIsOutOfBounds) {
  const Surface s = HandSurface(5, [](double, double, int, int) { return 1.0; });  // x, z in [-2, 2]
  const struct {
    const char* name;
    double x, z, r;
    PlacementStatus want;
  } cases[] = {
      {"inside", 0, 0, 1.9, PlacementStatus::kOk},
      {"touching_east_edge", 1, 0, 1.0, PlacementStatus::kOk},
      {"touching_all_edges", 0, 0, 2.0, PlacementStatus::kOk},
      {"past_east_edge", 1, 0, 1.001, PlacementStatus::kOutOfBounds},
      {"past_west_edge", -1.5, 0, 0.6, PlacementStatus::kOutOfBounds},
      {"past_north_edge", 0, 1.5, 0.6, PlacementStatus::kOutOfBounds},
      {"past_south_edge", 0, -1.5, 0.6, PlacementStatus::kOutOfBounds},
      {"centre_outside", 3, 0, 0.5, PlacementStatus::kOutOfBounds},
      {"centre_on_corner", 2, 2, 0.1, PlacementStatus::kOutOfBounds},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    PlacementRequest req;
    req.x = c.x;
    req.z = c.z;
    req.radius = c.r;
    EXPECT_EQ(Place(s, req).status, c.want) << PlacementStatusName(Place(s, req).status);
  }
}

TEST(PlaceHand, DiscTouchingNoDataOrAMissingTileIsNoData) {
  // 5 x 5, sample (row 0, col 0) (x = -2, z = 2) is no-data: in bc only the
  // ABC face of cell (0, 0) touches it, the triangle (-2, 2), (-1, 2), (-2, 1).
  const Surface s = HandSurface(
      5, [](double, double, int i, int j) { return i == 0 && j == 0 ? -9999.0 : 1.0; }, Triangulation::kBC, -9999.0);
  const struct {
    const char* name;
    double x, z, r;
    PlacementStatus want;
  } cases[] = {
      {"clear_of_the_hole", 0, 0, 0.6, PlacementStatus::kOk},
      // The hole's hypotenuse is x - z = -3, i.e. from (-1, 2) to (-2, 1); the point (-1, 1) is
      // 1/sqrt 2 from it.
      {"just_short_of_the_hypotenuse", -1, 1, 0.7, PlacementStatus::kOk},
      {"crossing_the_hypotenuse", -1, 1, 0.72, PlacementStatus::kNoData},
      {"centre_in_the_hole", -1.8, 1.8, 0.1, PlacementStatus::kNoData},
      {"beside_the_hole_in_the_same_cell", -1.2, 1.2, 0.2, PlacementStatus::kOk},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    PlacementRequest req;
    req.x = c.x;
    req.z = c.z;
    req.radius = c.r;
    EXPECT_EQ(Place(s, req).status, c.want) << PlacementStatusName(Place(s, req).status);
  }

  // A 2 x 2 world of 3 x 3 tiles, the north-east tile missing: x in [-2, 2],
  // the missing tile covers x in [0, 2], z in [0, 2].
  SurfaceSpec spec;
  spec.layout = Layout(2, 2, 3, 3);
  spec.frame = CentredFrame(5, 5, 1.0, 1.0);
  spec.encoding.normalize = false;
  RawGrid g{5, 5, std::vector<double>(25, 4.0)};
  const Surface tiled = std::move(*Surface::Create(spec, CutIntoTiles(g, SampleType::kF32, spec.layout,
                                                                       {false, true, false, false})));
  const struct {
    const char* name;
    double x, z, r;
    PlacementStatus want;
  } tile_cases[] = {
      {"south_west_clear", -1, -1, 0.9, PlacementStatus::kOk},
      {"reaching_into_the_missing_tile", -0.5, 0.5, 0.6, PlacementStatus::kNoData},
      {"reaching_across_its_south_seam", 1, -0.5, 0.6, PlacementStatus::kNoData},
      {"south_of_its_seam", 1, -0.7, 0.6, PlacementStatus::kOk},
  };
  for (const auto& c : tile_cases) {
    SCOPED_TRACE(c.name);
    PlacementRequest req;
    req.x = c.x;
    req.z = c.z;
    req.radius = c.r;
    EXPECT_EQ(Place(tiled, req).status, c.want) << PlacementStatusName(Place(tiled, req).status);
  }
}

// The disc's bounding square reaches into a missing tile's corner cell, the
// disc itself does not: the tile's corner (0, 0) is 0.707 from the centre
// (-0.5, -0.5), the radius 0.6. Only what the disc touches is a hole.
TEST(PlaceHand, DiscNearAMissingTileCornerButNotTouchingItIsOk) {
  SurfaceSpec spec;
  spec.layout = Layout(2, 2, 3, 3);
  spec.frame = CentredFrame(5, 5, 1.0, 1.0);
  spec.encoding.normalize = false;
  RawGrid g{5, 5, std::vector<double>(25, 4.0)};
  const Surface tiled = std::move(*Surface::Create(spec, CutIntoTiles(g, SampleType::kF32, spec.layout,
                                                                       {false, true, false, false})));
  ASSERT_FALSE(DiscExtremes(MeshOracle(OracleGridFor(g, SampleType::kF32, spec, {false, true, false, false})),
                            -0.5, -0.5, 0.6)
                   .touches_hole)
      << "oracle sanity";
  PlacementRequest req;
  req.x = -0.5;
  req.z = -0.5;
  req.radius = 0.6;
  const Placement p = Place(tiled, req);
  ASSERT_EQ(p.status, PlacementStatus::kOk) << PlacementStatusName(p.status);
  EXPECT_EQ(p.ground_max, 4.0);
  EXPECT_EQ(p.ground_min, 4.0);
  req.radius = 0.75;  // now it reaches over the corner: no_data
  EXPECT_EQ(Place(tiled, req).status, PlacementStatus::kNoData);
}

TEST(PlaceHand, MaxSlopeOnA45DegreePlane) {
  const Surface s = HandSurface(5, [](double x, double, int, int) { return x; });  // y = x: 45 degrees
  PlacementRequest req;
  req.x = 0.3;
  req.z = 0.2;
  const SurfaceQuery q = s.SurfaceAt(req.x, req.z);
  EXPECT_NEAR(q.slope_deg, 45.0, 1e-12);
  const struct {
    double limit;
    PlacementStatus want;
  } cases[] = {{90, PlacementStatus::kOk}, {q.slope_deg, PlacementStatus::kOk}, {46, PlacementStatus::kOk},
               {44.999, PlacementStatus::kTooSteep}, {0, PlacementStatus::kTooSteep}};
  for (const auto& c : cases) {
    req.max_slope_deg = c.limit;
    EXPECT_EQ(Place(s, req).status, c.want) << "limit " << c.limit;
  }
  // The rotation turns +y onto (-1, 1, 0) / sqrt 2.
  req.max_slope_deg = 90;
  req.align_to_normal = true;
  const Placement p = Place(s, req);
  const Vec3 up = Rotate(p.rotation, {0, 1, 0});
  EXPECT_NEAR(up[0], -M_SQRT1_2, 1e-12);
  EXPECT_NEAR(up[1], M_SQRT1_2, 1e-12);
  EXPECT_NEAR(up[2], 0, 1e-12);
}

TEST(PlaceHand, RotationFromUpOfUpIsIdentityAndOfTiltsIsUnit) {
  EXPECT_EQ(RotationFromUp({0, 1, 0}), (std::array<double, 4>{0, 0, 0, 1}));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 1000; ++i) {
    Vec3 n{u(rng), std::fabs(u(rng)) + 1e-3, u(rng)};
    n = Scale3(1 / Norm(n), n);
    const auto q = RotationFromUp({n[0], n[1], n[2]});
    ExpectUnitQuaternionTakingUpTo(q, {n[0], n[1], n[2]}, std::acos(n[1]) * 180 / M_PI);
  }
}

TEST(PlaceInvalid, BadInputIsInvalidPerObject) {
  const Surface s = HandSurface(5, [](double, double, int, int) { return 1.0; });
  const double nan = std::nan(""), inf = kInf;
  const struct {
    const char* name;
    PlacementRequest r;
  } cases[] = {
      {"nan_x", {nan, 0, 0, 0, false, 90, {}}},     {"inf_z", {0, inf, 0, 0, false, 90, {}}},
      {"nan_offset", {0, 0, nan, 0, false, 90, {}}}, {"inf_offset", {0, 0, inf, 0, false, 90, {}}},
      {"negative_radius", {0, 0, 0, -1, false, 90, {}}}, {"nan_radius", {0, 0, 0, nan, false, 90, {}}},
      {"inf_radius", {0, 0, 0, inf, false, 90, {}}}, {"nan_max_slope", {0, 0, 0, 0, false, nan, {}}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(Place(s, c.r).status, PlacementStatus::kInvalid) << PlacementStatusName(Place(s, c.r).status);
  }
  EXPECT_EQ(Place(s, {0, 0, 0, 0, false, 90, {}}).status, PlacementStatus::kOk);
}

// A disc over more than kMaxDiscCells cells is refused (kDiscTooLarge), which bounds one placement's work.
TEST(PlaceInvalid, DiscCoveringTooManyCellsIsRefused) {
  constexpr int kN = 1101;
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, kN, kN);
  spec.frame = CentredFrame(kN, kN, 1.0, 1.0);
  const Surface s = std::move(*Surface::Create(
      spec, {Tile::FromVector(SampleType::kU8, kN, kN, std::vector<uint8_t>(size_t(kN) * kN, 9), "big")}));
  PlacementRequest req;
  req.radius = 540;  // its bounding square covers about 1081^2 > 2^20 cells
  EXPECT_EQ(Place(s, req).status, PlacementStatus::kDiscTooLarge);
  req.radius = 400;  // about 801^2 < 2^20 cells
  const Placement p = Place(s, req);
  ASSERT_EQ(p.status, PlacementStatus::kOk);
  EXPECT_NEAR(p.ground_max, 9.0 / 255.0, 1e-15);
  EXPECT_NEAR(p.ground_min, 9.0 / 255.0, 1e-15);
}

}  // namespace
}  // namespace terrain::testing::geo
