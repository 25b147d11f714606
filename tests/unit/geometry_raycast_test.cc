// CastRay against a brute-force oracle: Moller-Trumbore on EVERY drawn
// triangle of the MeshOracle (geometry_test_util.h), two-sided, the smallest
// t >= 0 within max_distance; on random worlds of every shape (one cell,
// non-square spacing, tall/wide, tiled with missing tiles, no-data samples,
// far-from-origin coordinates), the three triangulations, and rays of every
// kind (see RayKind). Plus hand-computed cases, invalid input, line of sight
// and a long ray over a 4097 x 4097 world.
//
// How a hit is judged. The oracle is run twice: "generous" (every triangle
// widened by 1e-9 in barycentric units) and "strict" (shrunk by 1e-9).
//   - strict hits     -> CastRay must hit, at a distance in
//                        [generous - tol, strict + tol];
//   - generous misses -> CastRay must miss;
//   - only generous hits (the ray grazes an edge, a vertex or the border of a
//     hole, a measure-zero event) -> either answer is accepted, but a hit
//     must still be no nearer than generous - tol.
// For nearly all random rays both agree, and the test counts that they did.
// Every hit must also be on the mesh: position = origin + t * dir,
// Surface::Height there = position.y (when the point has a height), and the
// normal = the normal of a drawn face that contains the hit point at that
// height (on a shared edge either face's normal is accepted).
// Tolerance: tol = 1e-9 * (world extent + height range + distance), i.e.
// relative ~1e-9 of the ray's length scale; normals within 1e-9.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/raycast.h"
#include "core/surface.h"
#include "unit/geometry_test_util.h"
#include "unit/mesh_oracle.h"
#include "unit/random_terrain.h"

namespace terrain::testing::geo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBaryTol = 1e-9;
constexpr double kNormalTol = 1e-9;

const std::vector<WorldCase>& kWorlds = GeometryWorlds();

enum class RayKind {
  kFromAboveDown,
  kFromBelowUp,
  kNearlyHorizontal,
  kVertical,
  kAlongColumnLine,
  kAlongRowLine,
  kAlongCellDiagonal,
  kOutsideEntering,
  kOutsideMissing,
  kShortMaxDistance,
  kExactMaxDistance,
};

const char* RayKindName(RayKind k) {
  switch (k) {
    case RayKind::kFromAboveDown: return "from_above_down";
    case RayKind::kFromBelowUp: return "from_below_up";
    case RayKind::kNearlyHorizontal: return "nearly_horizontal";
    case RayKind::kVertical: return "vertical";
    case RayKind::kAlongColumnLine: return "along_column_line";
    case RayKind::kAlongRowLine: return "along_row_line";
    case RayKind::kAlongCellDiagonal: return "along_cell_diagonal";
    case RayKind::kOutsideEntering: return "outside_entering";
    case RayKind::kOutsideMissing: return "outside_missing";
    case RayKind::kShortMaxDistance: return "short_max_distance";
    case RayKind::kExactMaxDistance: return "exact_max_distance";
  }
  return "?";
}

bool OnGridLine(RayKind k) {
  return k == RayKind::kVertical || k == RayKind::kAlongColumnLine || k == RayKind::kAlongRowLine ||
         k == RayKind::kAlongCellDiagonal;
}

struct TestRay {
  Ray ray;
  RayKind kind;
};

std::string Describe(const TestRay& r) {
  std::ostringstream os;
  os.precision(17);
  os << RayKindName(r.kind) << " ray origin (" << r.ray.origin[0] << ", " << r.ray.origin[1] << ", "
     << r.ray.origin[2] << ") dir (" << r.ray.direction[0] << ", " << r.ray.direction[1] << ", "
     << r.ray.direction[2] << ") max_distance " << r.ray.max_distance;
  return os.str();
}


// Random rays of every kind for the world. Kinds that need the oracle's
// answer (max_distance before / at the hit) are derived from a from-above ray.
std::vector<TestRay> MakeRays(const World& w, std::mt19937_64& rng, int per_kind) {
  const GridFrame& f = w.spec.frame;
  const Bounds& b = w.bounds;
  const int64_t rows = w.surface->rows(), cols = w.surface->cols();
  const double hr = std::max(1.0, w.max_h - w.min_h);
  const double extent = std::max(b.max_x - b.min_x, b.max_z - b.min_z);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto in_x = [&] { return b.min_x + unit(rng) * (b.max_x - b.min_x); };
  auto in_z = [&] { return b.min_z + unit(rng) * (b.max_z - b.min_z); };
  auto sym = [&] { return 2.0 * unit(rng) - 1.0; };
  auto scale = [&] { return 0.1 + 10.0 * unit(rng); };  // directions need not be unit
  auto col_x = [&] { return f.origin_x + double(std::uniform_int_distribution<int64_t>(0, cols - 1)(rng)) * f.spacing_x; };
  auto row_z = [&] { return f.origin_z - double(std::uniform_int_distribution<int64_t>(0, rows - 1)(rng)) * f.spacing_z; };
  std::vector<TestRay> out;
  auto add = [&](Vec3 o, Vec3 d, RayKind k, double max_distance = kInf) {
    out.push_back({Ray{{o[0], o[1], o[2]}, {d[0], d[1], d[2]}, max_distance}, k});
  };
  for (int n = 0; n < per_kind; ++n) {
    {  // From above, going down at a random angle toward a point on the ground.
      const Vec3 target{in_x(), w.min_h + unit(rng) * hr, in_z()};
      const Vec3 o{target[0] + sym() * extent, w.max_h + 1.0 + unit(rng) * hr, target[2] + sym() * extent};
      add(o, Scale3(scale(), Sub3(target, o)), RayKind::kFromAboveDown);
    }
    {  // From below, going up.
      const Vec3 target{in_x(), w.min_h + unit(rng) * hr, in_z()};
      const Vec3 o{target[0] + sym() * extent, w.min_h - 1.0 - unit(rng) * hr, target[2] + sym() * extent};
      add(o, Scale3(scale(), Sub3(target, o)), RayKind::kFromBelowUp);
    }
    {  // Nearly horizontal, from inside the height range.
      const double a = unit(rng) * 2 * M_PI;
      add({in_x(), w.min_h + unit(rng) * hr, in_z()}, {std::cos(a), sym() * 1e-3, std::sin(a)},
          RayKind::kNearlyHorizontal);
    }
    {  // Exactly vertical, down or up, at interior points, vertices and edge points.
      const int where = n % 4;
      const double x = where == 1 || where == 3 ? col_x() : in_x();
      const double z = where == 2 || where == 3 ? row_z() : in_z();
      if (n % 2 == 0) add({x, w.max_h + 1.0, z}, {0, -scale(), 0}, RayKind::kVertical);
      else add({x, w.min_h - 1.0, z}, {0, scale(), 0}, RayKind::kVertical);
    }
    // Along grid lines: a target on the line, at a random height of the
    // terrain's range, seen from a point higher up on the same vertical plane.
    {  // Along a column line (x fixed on a grid line, dx = 0 exactly), north or south.
      const Vec3 target{col_x(), w.min_h + unit(rng) * hr, in_z()};
      const Vec3 o{target[0], w.max_h + 0.5 + unit(rng) * hr, target[2] + sym() * extent};
      add(o, Scale3(scale(), Sub3(target, o)), RayKind::kAlongColumnLine);
    }
    {  // Along a row line (z fixed, dz = 0 exactly), east or west.
      const Vec3 target{in_x(), w.min_h + unit(rng) * hr, row_z()};
      const Vec3 o{target[0] + sym() * extent, w.max_h + 0.5 + unit(rng) * hr, target[2]};
      add(o, Scale3(scale(), Sub3(target, o)), RayKind::kAlongRowLine);
    }
    {  // Along a cell diagonal: the line through a vertex with direction (sx dx, sz dz);
       // sz == sx is the B-C (north-east / south-west) direction, sz == -sx the A-D one.
      const double sx = n % 2 ? 1.0 : -1.0;
      const double sz = (n / 2) % 2 ? sx : -sx;
      const double vx = col_x(), vz = row_z();
      const double u = 4.0 * sym(), m = 4.0 * sym();
      const Vec3 target{vx + u * sx * f.spacing_x, w.min_h + unit(rng) * hr, vz + u * sz * f.spacing_z};
      const Vec3 o{vx + (u + m) * sx * f.spacing_x, w.max_h + 0.5 + unit(rng) * hr, vz + (u + m) * sz * f.spacing_z};
      add(o, Scale3(scale(), Sub3(target, o)), RayKind::kAlongCellDiagonal);
    }
    {  // From outside the rectangle, entering toward a point on the ground.
      const double a = unit(rng) * 2 * M_PI;
      const double cx = 0.5 * (b.min_x + b.max_x), cz = 0.5 * (b.min_z + b.max_z);
      const Vec3 o{cx + std::cos(a) * extent * 1.5, w.min_h + unit(rng) * 2 * hr, cz + std::sin(a) * extent * 1.5};
      const Vec3 target{in_x(), w.min_h + unit(rng) * hr, in_z()};
      add(o, Scale3(scale(), Sub3(target, o)), RayKind::kOutsideEntering);
    }
    {  // From outside, pointing away (or passing over everything).
      const double a = unit(rng) * 2 * M_PI;
      const double cx = 0.5 * (b.min_x + b.max_x), cz = 0.5 * (b.min_z + b.max_z);
      const Vec3 o{cx + std::cos(a) * extent * 1.5, w.min_h + unit(rng) * hr, cz + std::sin(a) * extent * 1.5};
      if (n % 2) add(o, {std::cos(a), sym(), std::sin(a)}, RayKind::kOutsideMissing);
      else add({o[0], w.max_h + 1.0, o[2]}, {-std::cos(a), 1e-3 * unit(rng), -std::sin(a)}, RayKind::kOutsideMissing);
    }
    // Rays whose max_distance relates to their own hit: filled in by the test.
    for (RayKind k : {RayKind::kShortMaxDistance, RayKind::kExactMaxDistance}) {
      const Vec3 target{in_x(), w.min_h + unit(rng) * hr, in_z()};
      const Vec3 o{target[0] + sym() * extent * 0.5, w.max_h + 1.0, target[2] + sym() * extent * 0.5};
      add(o, Scale3(scale(), Sub3(target, o)), k);
    }
  }
  return out;
}

using Param = std::tuple<int, Triangulation, uint64_t>;

class RaycastVsBruteForce : public ::testing::TestWithParam<Param> {};

TEST_P(RaycastVsBruteForce, FirstHitMatchesEveryTriangleOracle) {
  const auto [world_index, tri, seed] = GetParam();
  std::string error;
  const World w = MakeWorld(kWorlds[world_index], tri, seed, &error);
  ASSERT_TRUE(w.surface.has_value()) << error;
  const Surface& surface = *w.surface;
  const MeshOracle& mesh = *w.oracle;
  const double extent = std::max(w.bounds.max_x - w.bounds.min_x, w.bounds.max_z - w.bounds.min_z);
  const double hr = w.max_h - w.min_h;

  std::mt19937_64 rng(seed * 7919 + 17);
  std::vector<TestRay> rays = MakeRays(w, rng, 60);
  int agreed_hits = 0, agreed_misses = 0, grazes = 0;
  int kind_hits[16] = {}, kind_misses[16] = {};
  for (TestRay& tr : rays) {
    const Vec3 o{tr.ray.origin[0], tr.ray.origin[1], tr.ray.origin[2]};
    const Vec3 d{tr.ray.direction[0], tr.ray.direction[1], tr.ray.direction[2]};
    const double len = Norm(d);
    if (tr.kind == RayKind::kShortMaxDistance || tr.kind == RayKind::kExactMaxDistance) {
      const OracleRay full = CastOracleRay(mesh, o, d, kInf, -kBaryTol);
      if (std::isinf(full.t)) continue;  // fell through a hole: nothing to cut short
      // Short: half way to the hit. Exact: the oracle's hit distance, plus
      // 1e-12 relative for rounding (the core's t and the oracle's differ by
      // a few ulps; exact equality is covered by RaycastHand.FlatPlaneTable,
      // where the arithmetic is exact).
      tr.ray.max_distance = full.t * len * (tr.kind == RayKind::kShortMaxDistance ? 0.5 : 1.0 + 1e-12);
    }
    SCOPED_TRACE(Describe(tr));
    const OracleRay generous = CastOracleRay(mesh, o, d, tr.ray.max_distance, kBaryTol);
    const OracleRay strict = CastOracleRay(mesh, o, d, tr.ray.max_distance, -kBaryTol);
    const RayHit got = CastRay(surface, tr.ray);
    ASSERT_EQ(got.status, QueryStatus::kOk) << QueryStatusName(got.status);

    const double tol_t = 1e-9 * (extent + hr + (std::isfinite(generous.t) ? generous.t * len : 0.0) + 1.0) / len;
    const bool clean = std::isfinite(strict.t) == std::isfinite(generous.t) &&
                       (std::isinf(strict.t) || strict.t - generous.t <= tol_t);
    // Rays that run exactly along grid lines (and vertical rays at vertices
    // and on edges) meet the mesh ON an edge by construction: for them the
    // truth is the oracle with a 1e-11 barycentric slack, and it is decisive
    // unless the edge point borders a hole (then Surface's own convention for
    // shared edges decides, and either answer is accepted).
    bool on_edge_decisive = false;
    OracleRay edge_truth;
    if (OnGridLine(tr.kind)) {
      edge_truth = CastOracleRay(mesh, o, d, tr.ray.max_distance, 1e-11);
      if (std::isfinite(edge_truth.t)) {
        const Vec3 p = Add3(o, Scale3(edge_truth.t, d));
        on_edge_decisive = !mesh.Cast(p[0], p[2], 1e-7).touches_hole;
      }
    }
    if (clean || on_edge_decisive) {
      const bool hits = on_edge_decisive || std::isfinite(strict.t);
      hits ? ++agreed_hits : ++agreed_misses;
      hits ? ++kind_hits[int(tr.kind)] : ++kind_misses[int(tr.kind)];
    } else {
      ++grazes;
    }
    if (std::isfinite(strict.t)) {
      ASSERT_TRUE(got.hit) << "missed; the oracle hits at distance " << strict.t * len << " on face "
                           << FaceNameString(mesh.faces()[strict.face].name) << " of cell ("
                           << mesh.faces()[strict.face].row << ", " << mesh.faces()[strict.face].col << ")";
    }
    if (on_edge_decisive) {
      const OracleFace& face = mesh.faces()[edge_truth.face];
      ASSERT_TRUE(got.hit) << "missed a ray along a grid line; the oracle hits the edge at distance "
                           << edge_truth.t * len << " (face " << FaceNameString(face.name) << " of cell ("
                           << face.row << ", " << face.col << "))";
      EXPECT_NEAR(got.distance / len, edge_truth.t, tol_t) << "along a grid line";
    }
    if (std::isinf(generous.t)) {
      EXPECT_FALSE(got.hit) << "hit at distance " << got.distance << " where no triangle is";
      continue;
    }
    if (!got.hit) continue;  // a graze, accepted
    const double t = got.distance / len;
    EXPECT_GE(t, generous.t - tol_t) << "hit nearer than any triangle: distance " << got.distance << " vs "
                                     << generous.t * len;
    if (std::isfinite(strict.t)) {
      EXPECT_LE(t, strict.t + tol_t) << "hit beyond the first triangle: distance " << got.distance << " vs "
                                     << strict.t * len;
    }
    EXPECT_LE(got.distance, tr.ray.max_distance) << "hit past max_distance";
    // The position is on the ray at that distance.
    const Vec3 pos{got.position[0], got.position[1], got.position[2]};
    const Vec3 expect = Add3(o, Scale3(t, d));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(pos[i], expect[i], tol_t * len) << "position[" << i << "]";
    // ... and on the mesh, on a face whose normal is reported.
    // Faces are selected by a loose barycentric tolerance (1e-7) and a
    // height match of 1e-6 * max(1, |h|): only faces sharing the hit point pass.
    const double tol_match = 1e-6 * w.max_abs_h;
    const HeightQuery hq = surface.Height(pos[0], pos[2]);
    if (hq.status == QueryStatus::kOk) {
      EXPECT_NEAR(hq.height, pos[1], tol_match) << "the hit is not on the surface";
    }
    const OracleAnswer under = mesh.Cast(pos[0], pos[2], 1e-7);
    bool normal_matched = false;
    for (const OracleHit& h : under.drawn_hits) {
      if (std::fabs(h.height - pos[1]) > tol_match) continue;
      const Vec3 n = mesh.Normal(h.face);
      if (std::fabs(n[0] - got.normal[0]) <= kNormalTol && std::fabs(n[1] - got.normal[1]) <= kNormalTol &&
          std::fabs(n[2] - got.normal[2]) <= kNormalTol) {
        normal_matched = true;
      }
    }
    EXPECT_TRUE(normal_matched) << "normal (" << got.normal[0] << ", " << got.normal[1] << ", " << got.normal[2]
                                << ") is not that of a drawn face at the hit (" << pos[0] << ", " << pos[1] << ", "
                                << pos[2] << ")";
    EXPECT_NEAR(Norm({got.normal[0], got.normal[1], got.normal[2]}), 1.0, 1e-12);
    EXPECT_GT(got.normal[1], 0.0);
  }
  // The generator produced decisive cases of both answers, so the test can fail.
  EXPECT_GT(agreed_hits, int(rays.size()) / 6);
  EXPECT_GT(agreed_misses, 0);
  EXPECT_GT(kind_hits[int(RayKind::kFromAboveDown)], 0);
  EXPECT_GT(kind_hits[int(RayKind::kFromBelowUp)], 0);
  EXPECT_GT(kind_hits[int(RayKind::kVertical)], 0);
  EXPECT_GT(kind_hits[int(RayKind::kAlongColumnLine)], 0);
  EXPECT_GT(kind_hits[int(RayKind::kAlongRowLine)], 0);
  EXPECT_GT(kind_hits[int(RayKind::kAlongCellDiagonal)], 0);
  EXPECT_GT(kind_misses[int(RayKind::kShortMaxDistance)], 0);
  EXPECT_GT(kind_misses[int(RayKind::kOutsideMissing)], 0);
  RecordProperty("grazes", grazes);
}

std::string ParamName(const ::testing::TestParamInfo<Param>& info) {
  const auto [world, tri, seed] = info.param;
  std::string name = std::string(kWorlds[world].name) + "_" + TriangulationName(tri) + "_seed" + std::to_string(seed);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(RandomWorlds, RaycastVsBruteForce,
                         ::testing::Combine(::testing::Range(0, int(GeometryWorlds().size())),
                                            ::testing::Values(Triangulation::kBC, Triangulation::kAD,
                                                              Triangulation::kAlternating),
                                            ::testing::Values(uint64_t{3}, uint64_t{2024})),
                         ParamName);

// The oracle is not trivially agreeable: on a random world the generous and
// strict passes agree for most rays, and a ray hits where the surface says.
TEST(RaycastOracleSanity, VerticalOracleRayHitsAtSurfaceHeight) {
  std::string error;
  const World w = MakeWorld(kWorlds[1], Triangulation::kBC, 5, &error);
  ASSERT_TRUE(w.surface.has_value()) << error;
  const OracleRay r = CastOracleRay(*w.oracle, {0.3, 1000.0, -0.7}, {0, -1, 0}, kInf, 0.0);
  ASSERT_TRUE(std::isfinite(r.t));
  EXPECT_NEAR(1000.0 - r.t, w.surface->Height(0.3, -0.7).height, 1e-9);
}

// ---------------------------------------------------------------------------
// Hand-computed cases on a 3 x 3 world.

// Heights (row 0 north), spacing 1, centred: x in [-1, 1], z in [-1, 1].
Surface HandSurface(const std::vector<double>& h, Triangulation tri = Triangulation::kBC,
                    std::optional<double> nodata = std::nullopt) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 3, 3);
  spec.frame = CentredFrame(3, 3, 1.0, 1.0);
  spec.encoding.normalize = false;
  spec.encoding.nodata = nodata;
  spec.triangulation = tri;
  Result<Surface> s = Surface::Create(spec, {MakeTile(SampleType::kF32, 3, 3, h, "hand")});
  EXPECT_TRUE(s.ok()) << s.status().message();
  return std::move(*s);
}

struct HandRayCase {
  const char* name;
  Ray ray;
  bool hit;
  std::array<double, 3> position;  // when hit
  double distance;
  std::array<double, 3> normal;
};

TEST(RaycastHand, FlatPlaneTable) {
  const Surface s = HandSurface(std::vector<double>(9, 5.0));
  const double inf = kInf;
  const HandRayCase cases[] = {
      {"vertical_down_unit", {{0.25, 10, 0.5}, {0, -1, 0}, inf}, true, {0.25, 5, 0.5}, 5, {0, 1, 0}},
      {"vertical_down_long_direction", {{0.25, 10, 0.5}, {0, -4, 0}, inf}, true, {0.25, 5, 0.5}, 5, {0, 1, 0}},
      {"vertical_up_from_below", {{-0.5, 1, 0.5}, {0, 2, 0}, inf}, true, {-0.5, 5, 0.5}, 4, {0, 1, 0}},
      {"vertical_on_a_vertex", {{0, 9, 0}, {0, -1, 0}, inf}, true, {0, 5, 0}, 4, {0, 1, 0}},
      {"vertical_on_the_far_corner", {{1, 9, -1}, {0, -1, 0}, inf}, true, {1, 5, -1}, 4, {0, 1, 0}},
      {"max_distance_exactly_at_hit", {{0.25, 10, 0.5}, {0, -1, 0}, 5.0}, true, {0.25, 5, 0.5}, 5, {0, 1, 0}},
      {"max_distance_just_short", {{0.25, 10, 0.5}, {0, -1, 0}, 4.999999}, false, {}, 0, {}},
      {"slanted_3_4_5", {{-0.9, 5.8, 0.5}, {0.6, -0.8, 0}, inf}, true, {-0.3, 5, 0.5}, 1, {0, 1, 0}},
      {"slanted_leaves_before_reaching_ground", {{-0.8, 9, 0}, {0.6, -0.8, 0}, inf}, false, {}, 0, {}},
      {"parallel_above", {{-2, 6, 0.1}, {1, 0, 0}, inf}, false, {}, 0, {}},
      {"parallel_below", {{-2, 4, 0.1}, {1, 0, 0.3}, inf}, false, {}, 0, {}},
      {"pointing_up_from_above", {{0, 6, 0}, {0.1, 1, 0}, inf}, false, {}, 0, {}},
      {"outside_entering", {{-3, 7, 0.5}, {1, -1, 0}, inf}, true, {-1, 5, 0.5}, 2 * M_SQRT2, {0, 1, 0}},
      {"outside_passing_beside", {{-3, 7, 1.5}, {1, -1, 0}, inf}, false, {}, 0, {}},
      {"outside_pointing_away", {{-3, 4, 0}, {-1, 1, 0}, inf}, false, {}, 0, {}},
  };
  for (const HandRayCase& c : cases) {
    SCOPED_TRACE(c.name);
    const HandRayCase& e = c;
    const RayHit h = CastRay(s, e.ray);
    ASSERT_EQ(h.status, QueryStatus::kOk);
    ASSERT_EQ(h.hit, e.hit);
    if (!e.hit) continue;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(h.position[i], e.position[i], 1e-12) << i;
    EXPECT_NEAR(h.distance, e.distance, 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(h.normal[i], e.normal[i], 1e-12) << i;
  }
}

// y = x + 2 (heights rise 1 per unit east): a ray from high up going west and
// down at 45 degrees meets it where 10 - u = (1 - u) + 2 (u along x from 1).
TEST(RaycastHand, TiltedPlaneSlantedRay) {
  const Surface s = HandSurface({1, 2, 3, 1, 2, 3, 1, 2, 3});
  // Origin (1, 10, 0), direction (-1, -1, 0): point (1 - u, 10 - u); surface y = (1 - u) + 2 = 3 - u.
  // 10 - u = 3 - u has no solution: parallel. Use (-1, -2, 0): 10 - 2u = 3 - u -> u = 7, x = -6: outside.
  // Use (-1, -8, 0): 10 - 8u = 3 - u -> u = 1, hit at (0, 2, 0), distance sqrt(65).
  const RayHit h = CastRay(s, Ray{{1, 10, 0}, {-1, -8, 0}, kInf});
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.position[0], 0.0, 1e-12);
  EXPECT_NEAR(h.position[1], 2.0, 1e-12);
  EXPECT_NEAR(h.position[2], 0.0, 1e-12);
  EXPECT_NEAR(h.distance, std::sqrt(65.0), 1e-12);
  EXPECT_NEAR(h.normal[0], -M_SQRT1_2, 1e-12);
  EXPECT_NEAR(h.normal[1], M_SQRT1_2, 1e-12);
  EXPECT_NEAR(h.normal[2], 0.0, 1e-12);
  // Parallel to the plane, above it: no hit.
  EXPECT_FALSE(CastRay(s, Ray{{1, 10, 0}, {-1, -1, 0}, kInf}).hit);
  // From below going up through it: the two-sided face is hit from beneath at (0, 2, 0).
  const RayHit up = CastRay(s, Ray{{0, -5, 0}, {0, 1, 0}, kInf});
  ASSERT_TRUE(up.hit);
  EXPECT_NEAR(up.position[1], 2.0, 1e-12);
  EXPECT_NEAR(up.distance, 7.0, 1e-12);
}

// A single spike (the centre vertex at 10, the rest 0): a horizontal ray at
// y = 5 along z = 0 from the west meets the spike's west faces at x = -0.5.
TEST(RaycastHand, HorizontalRayMeetsSpikeAndPassesOverIt) {
  for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
    SCOPED_TRACE(TriangulationName(tri));
    const Surface s = HandSurface({0, 0, 0, 0, 10, 0, 0, 0, 0}, tri);
    const RayHit h = CastRay(s, Ray{{-5, 5, 0}, {1, 0, 0}, kInf});
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.position[0], -0.5, 1e-12);
    EXPECT_NEAR(h.distance, 4.5, 1e-12);
    EXPECT_FALSE(CastRay(s, Ray{{-5, 10.5, 0}, {1, 0, 0}, kInf}).hit) << "passes over the spike";
    EXPECT_FALSE(CastRay(s, Ray{{-5, 5, 0}, {1, 0, 0}, 4.4}).hit) << "ends before the spike";
  }
}

// A hole: the no-data corner's faces are not drawn, so a ray falls through them.
TEST(RaycastHand, RayFallsThroughNoDataFacesAndHitsBeyond) {
  // NW corner sample (row 0, col 0) is no-data; the ABC face of cell (0, 0) is a hole (bc).
  const Surface s = HandSurface({-9999, 1, 1, 1, 1, 1, 1, 1, 1}, Triangulation::kBC, -9999.0);
  EXPECT_FALSE(CastRay(s, Ray{{-0.8, 5, 0.8}, {0, -1, 0}, kInf}).hit) << "inside the hole";
  // Slanting out of the hole: y = 1 is reached after 4 steps, at (0.2, -0.2), on data.
  const RayHit h = CastRay(s, Ray{{-0.8, 5, 0.8}, {0.25, -1, -0.25}, kInf});
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.position[0], 0.2, 1e-12);
  EXPECT_NEAR(h.position[1], 1.0, 1e-12);
  EXPECT_NEAR(h.position[2], -0.2, 1e-12);
  EXPECT_NEAR(h.distance, 4.0 * std::sqrt(1.125), 1e-12);
  // Just beside the hole, on the drawn DCB face of the same cell: hit.
  const RayHit beside = CastRay(s, Ray{{-0.2, 5, 0.2}, {0, -1, 0}, kInf});
  ASSERT_TRUE(beside.hit);
  EXPECT_NEAR(beside.distance, 4.0, 1e-12);
}

// ---------------------------------------------------------------------------
// Invalid input.

TEST(RaycastInvalid, NonFiniteOrDegenerateRaysAreInvalid) {
  const Surface s = HandSurface(std::vector<double>(9, 5.0));
  const double nan = kNaN, inf = kInf;
  const struct {
    const char* name;
    Ray ray;
  } cases[] = {
      {"nan_origin_x", {{nan, 10, 0}, {0, -1, 0}, inf}},
      {"nan_origin_y", {{0, nan, 0}, {0, -1, 0}, inf}},
      {"inf_origin_z", {{0, 10, inf}, {0, -1, 0}, inf}},
      {"minus_inf_origin_x", {{-inf, 10, 0}, {1, 0, 0}, inf}},
      {"nan_direction", {{0, 10, 0}, {0, nan, 0}, inf}},
      {"inf_direction", {{0, 10, 0}, {inf, -1, 0}, inf}},
      {"zero_direction", {{0, 10, 0}, {0, 0, 0}, inf}},
      {"zero_max_distance", {{0, 10, 0}, {0, -1, 0}, 0.0}},
      {"negative_max_distance", {{0, 10, 0}, {0, -1, 0}, -1.0}},
      {"nan_max_distance", {{0, 10, 0}, {0, -1, 0}, nan}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const RayHit h = CastRay(s, c.ray);
    EXPECT_EQ(h.status, QueryStatus::kInvalid) << QueryStatusName(h.status);
    EXPECT_FALSE(h.hit);
  }
  // The valid neighbour: an infinite max_distance is fine.
  EXPECT_TRUE(CastRay(s, Ray{{0, 10, 0}, {0, -1, 0}, inf}).hit);
}

// "The direction need not be unit length" (API.md), and only NaN/inf input
// or a zero direction is invalid: a tiny or huge but finite, non-zero
// direction is a valid ray. Its squared length underflows to 0 below ~1e-162
// and overflows to inf above ~1e154, which must not make it "zero" or "inf".
TEST(RaycastInvalid, TinyOrHugeFiniteDirectionIsValid) {
  const Surface s = HandSurface(std::vector<double>(9, 5.0));
  for (double k : {1e-100, 1e-170, 1e-300, 1e100, 1e200, 1e300}) {
    SCOPED_TRACE(k);
    const RayHit h = CastRay(s, Ray{{0.25, 10, 0.5}, {0, -k, 0}, kInf});
    EXPECT_EQ(h.status, QueryStatus::kOk) << QueryStatusName(h.status);
    EXPECT_TRUE(h.hit);
    EXPECT_NEAR(h.distance, 5.0, 1e-12);
    const RayHit slanted = CastRay(s, Ray{{-0.9, 5.8, 0.5}, {0.6 * k, -0.8 * k, 0}, kInf});
    EXPECT_EQ(slanted.status, QueryStatus::kOk) << QueryStatusName(slanted.status);
    EXPECT_TRUE(slanted.hit);
    EXPECT_NEAR(slanted.distance, 1.0, 1e-12);
  }
}

// ---------------------------------------------------------------------------
// Line of sight: a ray from the eye toward the target with max_distance = |target - eye|.

TEST(RaycastLineOfSight, RidgeBlocksAndClearSkyDoesNot) {
  // A north-south ridge along x = 0 (column 1) of height 10; the rest 0.
  const Surface s = HandSurface({0, 10, 0, 0, 10, 0, 0, 10, 0});
  auto los_blocked = [&](Vec3 eye, Vec3 target) {
    const Vec3 d = Sub3(target, eye);
    return CastRay(s, Ray{{eye[0], eye[1], eye[2]}, {d[0], d[1], d[2]}, Norm(d)}).hit;
  };
  EXPECT_TRUE(los_blocked({-1, 2, 0}, {1, 2, 0})) << "over the ridge at 2 m";
  EXPECT_FALSE(los_blocked({-1, 11, 0}, {1, 11, 0})) << "above the ridge";
  // The ridge's west flank is y = 10 (x + 1) for x in [-1, 0]: it reaches y = 2 at x = -0.8.
  EXPECT_FALSE(los_blocked({-1, 2, 0}, {-0.85, 2, 0})) << "stops short of the ridge";
  EXPECT_TRUE(los_blocked({-1, 2, 0}, {-0.75, 2, 0})) << "reaches into the ridge's flank";
  // Target on the ground beyond the ridge: the ridge is hit first, well before the target.
  const Vec3 eye{-1, 3, 0.5}, target{1, 0, 0.5};
  const Vec3 d = Sub3(target, eye);
  const RayHit h = CastRay(s, Ray{{eye[0], eye[1], eye[2]}, {d[0], d[1], d[2]}, Norm(d)});
  ASSERT_TRUE(h.hit);
  EXPECT_LT(h.distance, Norm(d) * 0.9);
  // Target on the ground, nothing in between: the hit is the target itself (at the max distance).
  const Vec3 eye2{-1, 20, 0.5}, target2{-0.75, s.Height(-0.75, 0.5).height, 0.5};
  const Vec3 d2 = Sub3(target2, eye2);
  const RayHit h2 = CastRay(s, Ray{{eye2[0], eye2[1], eye2[2]}, {d2[0], d2[1], d2[2]}, Norm(d2) * (1 + 1e-12)});
  ASSERT_TRUE(h2.hit);
  EXPECT_NEAR(h2.distance, Norm(d2), 1e-9);
}

// Random line-of-sight queries against the oracle: a clear segment is one
// the strict oracle does not cut before the target (the target itself lifted
// 1e-6 above the ground so that it is not its own obstacle).
TEST(RaycastLineOfSight, RandomSegmentsAgreeWithOracle) {
  std::string error;
  const World w = MakeWorld(kWorlds[5], Triangulation::kAlternating, 99, &error);
  ASSERT_TRUE(w.surface.has_value()) << error;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> ux(w.bounds.min_x, w.bounds.max_x), uz(w.bounds.min_z, w.bounds.max_z);
  int blocked = 0, clear = 0;
  for (int i = 0; i < 300; ++i) {
    const double ax = ux(rng), az = uz(rng), bx = ux(rng), bz = uz(rng);
    const Vec3 a{ax, w.surface->Height(ax, az).height + 2.0, az};
    const Vec3 b{bx, w.surface->Height(bx, bz).height + 1e-6 + 3.0 * (i % 2), bz};
    const Vec3 d = Sub3(b, a);
    const double dist = Norm(d);
    const OracleRay g = CastOracleRay(*w.oracle, a, d, dist, kBaryTol);
    const OracleRay st = CastOracleRay(*w.oracle, a, d, dist, -kBaryTol);
    if (std::isfinite(g.t) != std::isfinite(st.t)) continue;  // a graze
    const bool got = CastRay(*w.surface, Ray{{a[0], a[1], a[2]}, {d[0], d[1], d[2]}, dist}).hit;
    EXPECT_EQ(got, std::isfinite(st.t)) << "segment " << i;
    (got ? blocked : clear) += 1;
  }
  EXPECT_GT(blocked, 10);
  EXPECT_GT(clear, 10);
}

// ---------------------------------------------------------------------------
// Cost: a 4097 x 4097 u16 world (32 MiB of samples). A ray across all of it
// must finish (walking its ~8000 cells, not 16.8 million) and be right.
TEST(RaycastCost, LongHorizontalRayAcrossA4097World) {
  constexpr int kN = 4097;
  std::vector<uint16_t> samples(size_t(kN) * kN, 1000);
  // A slow ripple so the world is not flat, all below y = 2000 raw.
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kN; ++j) samples[size_t(i) * kN + j] = uint16_t(1000 + ((i * 7 + j * 13) % 50));
  }
  // One tall spike at (row 2000, col 3000).
  const int spike_row = 2000, spike_col = 3000;
  samples[size_t(spike_row) * kN + spike_col] = 60000;
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, kN, kN);
  spec.frame = CentredFrame(kN, kN, 1.0, 1.0);
  spec.encoding.normalize = false;
  Result<Surface> made = Surface::Create(spec, {Tile::FromVector(SampleType::kU16, kN, kN, samples, "big")});
  ASSERT_TRUE(made.ok()) << made.status().message();
  const Surface& s = *made;
  const double spike_x = spec.frame.origin_x + spike_col, spike_z = spec.frame.origin_z - spike_row;

  // Horizontal at y = 31000, due east along the spike's row line, from beyond the west edge.
  // The spike's faces west of it rise from 1000-ish at x = spike_x - 1 to 60000 at spike_x:
  // the oracle is the 2 x 2 cells around the spike as an explicit mesh.
  MeshOracle::Grid g;
  g.rows = 3;
  g.cols = 3;
  for (int i = spike_row - 1; i <= spike_row + 1; ++i) {
    for (int j = spike_col - 1; j <= spike_col + 1; ++j) g.heights.push_back(samples[size_t(i) * kN + j]);
  }
  g.origin_x = spike_x - 1;
  g.origin_z = spike_z + 1;
  g.triangulation = Triangulation::kBC;  // the local cells have the world's parity (bc everywhere)
  const MeshOracle local(g);
  const Vec3 o{-3000.0, 31000.0, spike_z - 0.3}, dir{2.0, 0.0, 0.0};
  const OracleRay truth = CastOracleRay(local, o, dir, kInf, -kBaryTol);
  ASSERT_TRUE(std::isfinite(truth.t));
  const RayHit h = CastRay(s, Ray{{o[0], o[1], o[2]}, {dir[0], dir[1], dir[2]}, kInf});
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.distance, truth.t * 2.0, 1e-6);
  EXPECT_NEAR(h.position[0], o[0] + truth.t * 2.0, 1e-6);
  // Just above the spike: nothing in the whole world is hit.
  EXPECT_FALSE(CastRay(s, Ray{{-3000.0, 60000.5, spike_z}, {1, 0, 0}, kInf}).hit);
  // A diagonal ray across the whole world, slightly descending from above the
  // ripple: it lands on the ripple where y crosses the surface; check it is on the ground.
  const RayHit far = CastRay(s, Ray{{-2048, 1100, 2048}, {1, -0.5 / 4096.0 * 200, -1}, kInf});
  ASSERT_TRUE(far.hit);
  EXPECT_NEAR(far.position[1], s.Height(far.position[0], far.position[2]).height, 1e-6);
}

// Vertical rays, down and up, at every vertex, edge midpoint and cell centre
// hit at Surface::Height (the edge and vertex cases are where the cell
// walk's start cell and the triangle slack matter).
TEST(RaycastHand, VerticalRaysAgreeWithHeightEverywhereOnAGrid) {
  std::string error;
  const World w = MakeWorld(kWorlds[2], Triangulation::kAlternating, 11, &error);
  ASSERT_TRUE(w.surface.has_value()) << error;
  const GridFrame& f = w.spec.frame;
  // Every vertex, every edge midpoint, every cell centre: down and up.
  for (int64_t i = 0; i <= 2 * (w.surface->rows() - 1); ++i) {
    for (int64_t j = 0; j <= 2 * (w.surface->cols() - 1); ++j) {
      const double x = f.origin_x + 0.5 * double(j) * f.spacing_x, z = f.origin_z - 0.5 * double(i) * f.spacing_z;
      const double hgt = w.surface->Height(x, z).height;
      const RayHit down = CastRay(*w.surface, Ray{{x, w.max_h + 3, z}, {0, -1, 0}, kInf});
      const RayHit up = CastRay(*w.surface, Ray{{x, w.min_h - 3, z}, {0, 1, 0}, kInf});
      ASSERT_TRUE(down.hit) << "down at (" << x << ", " << z << ")";
      ASSERT_TRUE(up.hit) << "up at (" << x << ", " << z << ")";
      EXPECT_NEAR(down.position[1], hgt, 1e-9) << x << ", " << z;
      EXPECT_NEAR(up.position[1], hgt, 1e-9) << x << ", " << z;
      EXPECT_NEAR(down.distance, w.max_h + 3 - hgt, 1e-9);
    }
  }
}

// The same on worlds with holes (a missing tile, no-data samples), where a
// vertical ray on a grid line walks one of the two cells beside it: a hit
// exactly where Height answers, at its height, also on the hole's edges, and
// also just outside the grid's edge, within Height's tolerance of it.
TEST(RaycastHand, VerticalRaysAgreeWithHeightOnHoleEdgesAndJustOutsideTheEdge) {
  for (const size_t world : {size_t(8), size_t(9), size_t(6)}) {
    for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
      SCOPED_TRACE(std::string(kWorlds[world].name) + " " + TriangulationName(tri));
      std::string error;
      const World w = MakeWorld(kWorlds[world], tri, 17, &error);
      ASSERT_TRUE(w.surface.has_value()) << error;
      const GridFrame& f = w.spec.frame;
      const int64_t rows = w.surface->rows(), cols = w.surface->cols();
      // Just outside the west and south edges by 0.4e-9 cells, inside Height's tolerance.
      const double out_c = -0.4e-9, out_d = double(rows - 1) + 0.4e-9;
      int hits = 0;
      for (int64_t i = -1; i <= 2 * (rows - 1); ++i) {
        for (int64_t j = -1; j <= 2 * (cols - 1); ++j) {
          if (i == -1 && j == -1) continue;
          const double c = j == -1 ? out_c : 0.5 * double(j), d = i == -1 ? out_d : 0.5 * double(i);
          const double x = f.origin_x + c * f.spacing_x, z = f.origin_z - d * f.spacing_z;
          const HeightQuery q = w.surface->Height(x, z);
          const RayHit down = CastRay(*w.surface, Ray{{x, w.max_h + 3, z}, {0, -1, 0}, kInf});
          ASSERT_EQ(down.hit, q.status == QueryStatus::kOk) << "at cell (" << c << ", " << d << "): height "
                                                            << QueryStatusName(q.status);
          if (!down.hit) continue;
          ++hits;
          EXPECT_NEAR(down.position[1], q.height, 1e-9 * w.max_abs_h) << "at cell (" << c << ", " << d << ")";
        }
      }
      EXPECT_GT(hits, 20);
    }
  }
}

// RayCells bounds the cells the walk visits: one under a vertical ray, the
// whole row for a horizontal one inside the height range, none for a ray
// that cannot hit; and CastRay never walks more than it says.
TEST(RaycastCost, RayCellsBoundsTheWalk) {
  const Surface s = HandSurface(std::vector<double>(9, 5.0));  // 3 x 3 samples, 2 x 2 cells, x in [-1, 1]
  EXPECT_EQ(RayCells(s, Ray{{0.25, 10, 0.5}, {0, -1, 0}, kInf}), 1.0);
  EXPECT_NEAR(RayCells(s, Ray{{-5, 5, 0.5}, {1, 0, 0}, kInf}), 2 + 1, 1e-8);    // x in [-1, 1] (slabs 1e-9 wide)
  EXPECT_EQ(RayCells(s, Ray{{-5, 50, 0.5}, {1, 0, 0}, kInf}), 0.0);             // above every height
  EXPECT_EQ(RayCells(s, Ray{{-5, 5, 0.5}, {-1, 0, 0}, kInf}), 0.0);             // looking away
  EXPECT_EQ(RayCells(s, Ray{{0, 5, 0}, {0, 0, 0}, kInf}), 0.0);                 // invalid
  EXPECT_NEAR(RayCells(s, Ray{{-5, 5, 0.5}, {1, 0, 0}, 4.5}), 0.5 + 1, 1e-8);   // max_distance ends it at x = -0.5
}

// A direction whose largest component is subnormal is still a direction:
// the same hit as the unit one.
TEST(RaycastInvalid, SubnormalDirectionHitsAsTheUnitOne) {
  const Surface s = HandSurface(std::vector<double>(9, 5.0));
  for (const std::array<double, 3> d : {std::array<double, 3>{0, -1e-320, 0}, std::array<double, 3>{0, -1e-310, 0},
                                        std::array<double, 3>{1e-309, -1e-309, 0}, std::array<double, 3>{0, -5e-324, 0}}) {
    SCOPED_TRACE(d[0]);
    SCOPED_TRACE(d[1]);
    const RayHit h = CastRay(s, Ray{{-0.9, 5.8, 0.5}, d, kInf});
    EXPECT_EQ(h.status, QueryStatus::kOk);
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.position[1], 5.0, 1e-12);
    EXPECT_NEAR(h.distance, d[0] == 0 ? 0.8 : 0.8 * std::sqrt(2.0), 1e-12);
  }
}

// Cell coordinates that overflow (an origin near the largest double on a
// grid finer than one unit, no max_distance) cannot be walked: a miss, not a
// NaN turned into a cell index (UBSan's "signed integer overflow" before).
// A ray from on the surface is 0 away, not -0.
TEST(RaycastInvalid, CellCoordinatesThatOverflowMissAndDistanceZeroIsPositive) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 3, 3);
  spec.frame = {-0.001, 0.001, 0.001, 0.001};
  spec.encoding.normalize = false;
  const Surface fine = std::move(*Surface::Create(spec, {MakeTile(SampleType::kF32, 3, 3, std::vector<double>(9, 5.0), "fine")}));
  const RayHit far = CastRay(fine, Ray{{-1.7976931348623157e308, 1e300, -1.6179238213760842e308}, {1, -1e-300, 1}, kInf});
  EXPECT_EQ(far.status, QueryStatus::kOk);
  EXPECT_FALSE(far.hit);
  const RayHit below = CastRay(fine, Ray{{0, 0, 0}, {0, 5e-324, 1}, kInf});
  EXPECT_EQ(below.status, QueryStatus::kOk);
  const RayHit on = CastRay(fine, Ray{{0.0004, 5, -0.0003}, {0, -1, 0}, kInf});
  ASSERT_TRUE(on.hit);
  EXPECT_EQ(on.distance, 0.0);
  EXPECT_FALSE(std::signbit(on.distance));
}

}  // namespace
}  // namespace terrain::testing::geo
