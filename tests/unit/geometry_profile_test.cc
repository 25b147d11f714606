// Profile: samples along a polyline.
//
// Checked: every path vertex is a sample at its cumulative distance (our own
// sum of segment lengths, within 1e-12 relative); spacing samples at
// k * spacing and sample counts at k * total / (N - 1), each on the path at
// that distance; distances strictly increasing; each height is
// Surface::Height at the sample (bit for bit, NaN where there is none).
// With exact = true, the surface between two consecutive samples is linear:
// at random intermediate points Surface::Height equals the interpolation of
// the two samples' heights within 1e-9 * max(1, |h|max), on random worlds
// and all three triangulations (also with rows running north, where the
// alternating parity flips). Without exact the same check fails somewhere on
// rough terrain, which shows the check has teeth.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/profile.h"
#include "core/surface.h"
#include "unit/geometry_test_util.h"
#include "unit/random_terrain.h"

namespace terrain::testing::geo {
namespace {

using Param = std::tuple<int, Triangulation, uint64_t, bool>;  // world, triangulation, seed, rows_run_north

std::string ParamName(const ::testing::TestParamInfo<Param>& info) {
  const auto [world, tri, seed, north] = info.param;
  std::string name = std::string(GeometryWorlds()[world].name) + "_" + TriangulationName(tri) + "_seed" +
                     std::to_string(seed) + (north ? "_rows_north" : "");
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// Paths of several kinds: random polylines inside the world, along grid lines
// (through vertices), along cell diagonals, one that leaves the world, and one
// with a repeated vertex (a zero-length segment).
std::vector<std::vector<Point2>> MakePaths(const World& w, std::mt19937_64& rng) {
  const Bounds& b = w.bounds;
  const GridFrame& f = w.spec.frame;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto in = [&] { return Point2{b.min_x + unit(rng) * (b.max_x - b.min_x), b.min_z + unit(rng) * (b.max_z - b.min_z)}; };
  const int64_t rows = w.surface->rows(), cols = w.surface->cols();
  std::vector<std::vector<Point2>> paths;
  for (int i = 0; i < 6; ++i) {
    std::vector<Point2> p;
    const int n = 2 + i % 4;
    for (int k = 0; k < n; ++k) p.push_back(in());
    paths.push_back(p);
  }
  // A row line from the west to the east edge and a column line north to south.
  const double z_row = f.origin_z - double(rows / 2) * f.spacing_z, x_col = f.origin_x + double(cols / 2) * f.spacing_x;
  paths.push_back({{b.min_x, z_row}, {b.max_x, z_row}});
  paths.push_back({{x_col, b.max_z}, {x_col, b.min_z}});
  // Diagonals from vertex to vertex (B-C and A-D directions).
  const int64_t k = std::min(rows, cols) - 1;
  paths.push_back({{f.origin_x, f.origin_z}, {f.origin_x + double(k) * f.spacing_x, f.origin_z - double(k) * f.spacing_z}});
  paths.push_back({{f.origin_x, f.origin_z - double(k) * f.spacing_z}, {f.origin_x + double(k) * f.spacing_x, f.origin_z}});
  // Leaving the world, and a repeated vertex.
  const Point2 a = in();
  paths.push_back({a, {b.max_x + (b.max_x - b.min_x), a.z + 0.3}});
  const Point2 c = in(), d = in();
  paths.push_back({c, c, d});
  return paths;
}

std::vector<double> Cumulative(const std::vector<Point2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + std::sqrt((p[i].x - p[i - 1].x) * (p[i].x - p[i - 1].x) + (p[i].z - p[i - 1].z) * (p[i].z - p[i - 1].z));
  return s;
}

// The point of the path at arc length `s`.
Point2 AtDistance(const std::vector<Point2>& p, const std::vector<double>& cum, double s) {
  size_t i = 0;
  while (i + 2 < p.size() && s > cum[i + 1]) ++i;
  const double len = cum[i + 1] - cum[i];
  const double u = len > 0 ? std::clamp((s - cum[i]) / len, 0.0, 1.0) : 0.0;
  return {p[i].x + u * (p[i + 1].x - p[i].x), p[i].z + u * (p[i + 1].z - p[i].z)};
}

void ExpectBasicInvariants(const Surface& s, const std::vector<Point2>& path, const std::vector<ProfileSample>& out) {
  const std::vector<double> cum = Cumulative(path);
  const double total = cum.back(), tol = 1e-12 * std::max(1.0, total);
  for (size_t i = 1; i < out.size(); ++i) EXPECT_GT(out[i].distance, out[i - 1].distance) << "sample " << i;
  // Every vertex (zero-length segments give one sample for both ends).
  for (size_t v = 0; v < path.size(); ++v) {
    bool found = false;
    for (const ProfileSample& p : out) {
      if (std::fabs(p.distance - cum[v]) <= tol && p.x == path[v].x && p.z == path[v].z) found = true;
    }
    EXPECT_TRUE(found) << "vertex " << v << " (" << path[v].x << ", " << path[v].z << ") at distance " << cum[v];
  }
  EXPECT_EQ(out.front().distance, 0.0);
  EXPECT_NEAR(out.back().distance, total, tol);
  for (const ProfileSample& p : out) {
    // On the path at its distance.
    const Point2 q = AtDistance(path, cum, p.distance);
    const double scale = std::max({1.0, std::fabs(q.x), std::fabs(q.z)});
    EXPECT_NEAR(p.x, q.x, 1e-9 * scale) << "sample at distance " << p.distance;
    EXPECT_NEAR(p.z, q.z, 1e-9 * scale) << "sample at distance " << p.distance;
    const HeightQuery h = s.Height(p.x, p.z);
    if (h.status == QueryStatus::kOk) EXPECT_EQ(p.height, h.height);
    else EXPECT_TRUE(std::isnan(p.height)) << p.height;
  }
}

// The number of intermediate points where the surface is not the linear
// interpolation of the neighbouring samples (both with data).
int LinearityViolations(const Surface& s, const std::vector<ProfileSample>& out, double tol, std::mt19937_64& rng,
                        int per_gap, std::string* first) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int bad = 0;
  for (size_t i = 0; i + 1 < out.size(); ++i) {
    const ProfileSample& a = out[i];
    const ProfileSample& b = out[i + 1];
    if (std::isnan(a.height) || std::isnan(b.height)) continue;
    for (int k = 0; k < per_gap; ++k) {
      const double u = unit(rng);
      const double x = a.x + u * (b.x - a.x), z = a.z + u * (b.z - a.z);
      const HeightQuery h = s.Height(x, z);
      if (h.status != QueryStatus::kOk) continue;  // a hole between two samples with data
      const double lin = a.height + u * (b.height - a.height);
      if (std::fabs(h.height - lin) > tol) {
        if (bad++ == 0 && first) {
          std::ostringstream os;
          os.precision(17);
          os << "between samples at distance " << a.distance << " (" << a.x << ", " << a.z << ", h " << a.height
             << ") and " << b.distance << " (" << b.x << ", " << b.z << ", h " << b.height << "): at u " << u
             << " height " << h.height << " vs linear " << lin;
          *first = os.str();
        }
      }
    }
  }
  return bad;
}

class ProfileOnRandomWorlds : public ::testing::TestWithParam<Param> {};

TEST_P(ProfileOnRandomWorlds, ExactProfileIsPiecewiseLinearBetweenSamples) {
  const auto [world_index, tri, seed, north] = GetParam();
  std::string error;
  const World w = MakeWorld(GeometryWorlds()[world_index], tri, seed, &error, north);
  ASSERT_TRUE(w.surface.has_value()) << error;
  const Surface& s = *w.surface;
  const double tol = 1e-9 * w.max_abs_h;
  const double cell = std::max(w.spec.frame.spacing_x, w.spec.frame.spacing_z);
  std::mt19937_64 rng(seed ^ 0xabcdef);
  int total_violations_without_exact = 0, checked_gaps = 0;
  for (const std::vector<Point2>& path : MakePaths(w, rng)) {
    SCOPED_TRACE("path of " + std::to_string(path.size()) + " vertices from (" + std::to_string(path[0].x) + ", " +
                 std::to_string(path[0].z) + ")");
    ProfileRequest r;
    r.path = path;
    r.spacing = cell * 0.37;  // no relation to the grid
    r.exact = true;
    const Result<std::vector<ProfileSample>> exact = Profile(s, r);
    ASSERT_TRUE(exact.ok()) << exact.status().message();
    ExpectBasicInvariants(s, path, *exact);
    std::string first;
    EXPECT_EQ(LinearityViolations(s, *exact, tol, rng, 8, &first), 0) << first;
    checked_gaps += int(exact->size());

    r.exact = false;
    const Result<std::vector<ProfileSample>> plain = Profile(s, r);
    ASSERT_TRUE(plain.ok()) << plain.status().message();
    ExpectBasicInvariants(s, path, *plain);
    for (const ProfileSample& p : *plain) EXPECT_NE(p.kind, ProfileSampleKind::kCellEdge);
    total_violations_without_exact += LinearityViolations(s, *plain, tol, rng, 8, nullptr);
    // The exact profile holds every plain sample too.
    for (const ProfileSample& p : *plain) {
      bool found = false;
      for (const ProfileSample& e : *exact) found = found || std::fabs(e.distance - p.distance) <= 1e-12 * std::max(1.0, e.distance);
      EXPECT_TRUE(found) << "spaced sample at " << p.distance << " missing from the exact profile";
    }
  }
  EXPECT_GT(checked_gaps, 20);
  // Random heights are rough: sampling at 0.37 cells misses breaks (the
  // one-cell world too, whose diagonal a path crosses).
  EXPECT_GT(total_violations_without_exact, 0) << "the linearity check would pass without exact samples";
}

INSTANTIATE_TEST_SUITE_P(RandomWorlds, ProfileOnRandomWorlds,
                         ::testing::Combine(::testing::Range(0, int(GeometryWorlds().size())),
                                            ::testing::Values(Triangulation::kBC, Triangulation::kAD,
                                                              Triangulation::kAlternating),
                                            ::testing::Values(uint64_t{5}, uint64_t{606}), ::testing::Values(false)),
                         ParamName);
INSTANTIATE_TEST_SUITE_P(RowsRunNorth, ProfileOnRandomWorlds,
                         ::testing::Combine(::testing::Values(1, 2, 5), ::testing::Values(Triangulation::kAlternating),
                                            ::testing::Values(uint64_t{5}), ::testing::Values(true)),
                         ParamName);

// ---------------------------------------------------------------------------
// Spacing and sample counts.

Surface Flat(int n, double dx = 1.0, double dz = 1.0) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, n, n);
  spec.frame = CentredFrame(n, n, dx, dz);
  spec.encoding.normalize = false;
  return std::move(*Surface::Create(spec, {MakeTile(SampleType::kF32, n, n, std::vector<double>(size_t(n) * n, 2.0), "flat")}));
}

TEST(ProfileSpacing, SamplesAtMultiplesOfTheSpacingPlusEveryVertex) {
  const Surface s = Flat(21);  // x, z in [-10, 10]
  const std::vector<Point2> path = {{-9, -9}, {-6, -5}, {6, -5}, {6, 4.5}};  // lengths 5, 12, 9.5: total 26.5
  const struct {
    double spacing;
  } cases[] = {{1.0}, {0.7}, {2.5}, {26.5}, {100.0}};
  for (const auto& c : cases) {
    SCOPED_TRACE("spacing " + std::to_string(c.spacing));
    ProfileRequest r;
    r.path = path;
    r.spacing = c.spacing;
    const Result<std::vector<ProfileSample>> out = Profile(s, r);
    ASSERT_TRUE(out.ok()) << out.status().message();
    ExpectBasicInvariants(s, path, *out);
    const std::vector<double> cum = Cumulative(path);
    ASSERT_DOUBLE_EQ(cum.back(), 26.5);
    // Exactly the multiples of the spacing up to the total, and the vertices.
    std::vector<double> want;
    for (int k = 0; double(k) * c.spacing <= 26.5 + 1e-12; ++k) want.push_back(double(k) * c.spacing);
    for (double v : cum) want.push_back(v);
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end(), [](double a, double b) { return std::fabs(a - b) <= 1e-9; }),
               want.end());
    ASSERT_EQ(out->size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) {
      EXPECT_NEAR((*out)[i].distance, want[i], 1e-12) << i;
      EXPECT_EQ((*out)[i].height, 2.0);
    }
  }
}

TEST(ProfileSamples, NEvenlySpacedSamplesPlusEveryVertex) {
  const Surface s = Flat(21);
  const std::vector<Point2> path = {{-9, -9}, {-6, -5}, {6, -5}, {6, 4.5}};  // total 26.5
  for (int64_t n : {2, 3, 7, 54, 1000}) {
    SCOPED_TRACE("samples " + std::to_string(n));
    ProfileRequest r;
    r.path = path;
    r.samples = n;
    const Result<std::vector<ProfileSample>> out = Profile(s, r);
    ASSERT_TRUE(out.ok()) << out.status().message();
    ExpectBasicInvariants(s, path, *out);
    // Each k * total / (N - 1) is a sample; the others are vertices.
    int spaced_found = 0;
    for (int64_t k = 0; k < n; ++k) {
      const double d = 26.5 * double(k) / double(n - 1);
      for (const ProfileSample& p : *out) {
        if (std::fabs(p.distance - d) <= 1e-9) {
          ++spaced_found;
          break;
        }
      }
    }
    EXPECT_EQ(spaced_found, n);
    size_t vertices_not_on_a_step = 0;
    for (double v : Cumulative(path)) {
      const double k = v / 26.5 * double(n - 1);
      if (std::fabs(k - std::round(k)) > 1e-9) ++vertices_not_on_a_step;
    }
    EXPECT_EQ(out->size(), size_t(n) + vertices_not_on_a_step);
    for (const ProfileSample& p : *out) {
      EXPECT_TRUE(p.kind == ProfileSampleKind::kSpaced || p.kind == ProfileSampleKind::kVertex);
    }
  }
}

// A hand-computed exact profile: one cell, heights A 0, B 4, C 8, D 0
// (bc). The path along z = 0 from x = -0.5 to 0.5 crosses the B-C diagonal
// at the centre (s = t = 0.5): heights 4 (A-C midpoint) -> 6 (diagonal:
// (B + C) / 2) -> 2 (B-D midpoint). exact adds exactly that one break.
TEST(ProfileExact, OneCellCrossingTheDiagonal) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 2, 2);
  spec.frame = CentredFrame(2, 2, 1.0, 1.0);
  spec.encoding.normalize = false;
  const Surface s = std::move(*Surface::Create(spec, {MakeTile(SampleType::kF32, 2, 2, {0, 4, 8, 0}, "one")}));
  const std::vector<Point2> path = {{-0.5, 0}, {0.5, 0}};
  ProfileRequest r;
  r.path = path;
  r.samples = 2;
  r.exact = true;
  const Result<std::vector<ProfileSample>> out = Profile(s, r);
  ASSERT_TRUE(out.ok()) << out.status().message();
  ASSERT_EQ(out->size(), 3u);
  EXPECT_NEAR((*out)[0].height, 4.0, 1e-12);
  EXPECT_NEAR((*out)[1].distance, 0.5, 1e-12);
  EXPECT_NEAR((*out)[1].height, 6.0, 1e-12);
  EXPECT_EQ((*out)[1].kind, ProfileSampleKind::kCellEdge);
  EXPECT_NEAR((*out)[2].height, 2.0, 1e-12);
  // With ad the path crosses the A-D diagonal at the same centre, where the height is (A + D) / 2 = 0.
  spec.triangulation = Triangulation::kAD;
  const Surface ad = std::move(*Surface::Create(spec, {MakeTile(SampleType::kF32, 2, 2, {0, 4, 8, 0}, "one")}));
  const Result<std::vector<ProfileSample>> out_ad = Profile(ad, r);
  ASSERT_TRUE(out_ad.ok());
  ASSERT_EQ(out_ad->size(), 3u);
  EXPECT_NEAR((*out_ad)[1].height, 0.0, 1e-12);
  // A path parallel to the B-C diagonal (c + d = 0.7 all along) crosses no
  // break in bc: only its two vertices. In ad it crosses A-D once.
  const std::vector<Point2> parallel = {{-0.4, -0.1}, {0.1, 0.4}};
  r.path = parallel;
  const Result<std::vector<ProfileSample>> par_bc = Profile(s, r), par_ad = Profile(ad, r);
  ASSERT_TRUE(par_bc.ok());
  ASSERT_TRUE(par_ad.ok());
  EXPECT_EQ(par_bc->size(), 2u);
  ASSERT_EQ(par_ad->size(), 3u);
  EXPECT_EQ((*par_ad)[1].kind, ProfileSampleKind::kCellEdge);
  EXPECT_NEAR((*par_ad)[1].distance, 0.5 * std::hypot(0.5, 0.5), 1e-12);
}

// Cell edges exist only on the grid: a path that starts and ends far outside
// gets the crossings of the grid's lines and diagonals, none outside (they
// would only be null heights), and a path nowhere near it gets none at all,
// however far out it lies (at 1e19 a step of one no longer moves a double).
TEST(ProfileExact, CrossingsAreThoseOnTheGridOnly) {
  const Surface s = Flat(11);  // x, z in [-5, 5], 10 x 10 cells, bc
  ProfileRequest r;
  const std::vector<Point2> across = {{-20, 0.5}, {20, 0.5}};  // d = 4.5 all along
  r.path = across;
  r.samples = 2;
  r.exact = true;
  const Result<std::vector<ProfileSample>> out = Profile(s, r);
  ASSERT_TRUE(out.ok()) << out.status().message();
  size_t edges = 0;
  for (const ProfileSample& p : *out) {
    if (p.kind != ProfileSampleKind::kCellEdge) continue;
    ++edges;
    EXPECT_GE(p.x, -5 - 1e-12);
    EXPECT_LE(p.x, 5 + 1e-12);
    EXPECT_EQ(p.height, 2.0) << "at x " << p.x;
  }
  // The 11 column lines c = 0..10 (the grid's edges included) and the 10
  // B-C diagonals c + d = 5..14 of the cells the row of d = 4.5 passes.
  EXPECT_EQ(edges, 21u);

  const std::vector<Point2> far = {{1e19, 0}, {1.000000000001e19, 0}};
  r.path = far;
  r.samples = 0;
  r.spacing = 1e8;
  const Result<std::vector<ProfileSample>> away = Profile(s, r);
  ASSERT_TRUE(away.ok()) << away.status().message();
  for (const ProfileSample& p : *away) EXPECT_NE(p.kind, ProfileSampleKind::kCellEdge);
  EXPECT_EQ(away->size(), 2u);  // 1e7 long at a spacing of 1e8: the two vertices (the sample at 0 merges)
}

// A path whose origin is so far out that its cell coordinates carry more
// than 2^53 of rounding still ends, with only the grid's lines; and paths
// that cross the grid from outside to outside get every line of it, its
// edges included (recomputed on the clipped part, the edge came out a hair
// inside and was lost in 8 % of such paths).
TEST(ProfileExact, EveryLineOfTheGridAndNoMoreFromAnyPath) {
  const Surface s = Flat(11);  // x, z in [-5, 5]
  ProfileRequest r;
  r.samples = 2;
  r.exact = true;
  const std::vector<Point2> far = {{-2.5713530000000009e+32, 0.5}, {2e32, 0.5}};
  r.path = far;
  const Result<std::vector<ProfileSample>> out = Profile(s, r);
  ASSERT_TRUE(out.ok()) << out.status().message();
  EXPECT_LE(out->size(), 40u);
  std::mt19937_64 rng(12);
  // Near and far ends: from 1e7 out, recomputing the clipped part's values
  // rounds by more than Height's 1e-9 cells.
  std::uniform_real_distribution<double> west(-40, -5.5), east(5.5, 40), inside(-4.9, 4.9), far_out(1e7, 1e9);
  for (int i = 0; i < 4000; ++i) {
    const bool distant = i % 2 == 1;
    const std::vector<Point2> path = {{distant ? -far_out(rng) : west(rng), inside(rng)},
                                      {distant ? far_out(rng) : east(rng), inside(rng)}};
    r.path = path;
    const Result<std::vector<ProfileSample>> got = Profile(s, r);
    ASSERT_TRUE(got.ok()) << got.status().message();
    for (int col = 0; col <= 10; ++col) {
      const double x = -5.0 + col;
      bool found = false;
      for (const ProfileSample& p : *got) found = found || std::fabs(p.x - x) < 1e-6;
      ASSERT_TRUE(found) << "no sample on x = " << x << " for the path from (" << path[0].x << ", " << path[0].z
                         << ") to (" << path[1].x << ", " << path[1].z << ")";
    }
  }
}

// A path along the grid's east edge, where the edge's cell coordinate is a
// hair past the last column (rounding of origin + n * spacing): inside by
// Height's tolerance, so it crosses every row line.
TEST(ProfileExact, APathAlongTheEdgeCrossesEveryRowLine) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 11, 11);
  spec.frame = {1234.5, 987.25, 0.07, 0.07};
  spec.encoding.normalize = false;
  std::vector<double> h(121);
  for (size_t i = 0; i < h.size(); ++i) h[i] = double(i % 7) * 3.0;
  const Surface s = std::move(*Surface::Create(spec, {MakeTile(SampleType::kF32, 11, 11, h, "edge")}));
  const Bounds b = s.bounds();
  const std::vector<Point2> path = {{b.max_x, b.max_z}, {b.max_x, b.min_z}};
  ProfileRequest r;
  r.path = path;
  r.samples = 2;
  r.exact = true;
  const Result<std::vector<ProfileSample>> out = Profile(s, r);
  ASSERT_TRUE(out.ok()) << out.status().message();
  EXPECT_EQ(out->size(), 11u);  // the 2 ends and the 9 row lines between them
  for (const ProfileSample& p : *out) EXPECT_FALSE(std::isnan(p.height)) << p.z;
}

// Samples merge when their distances agree to rounding, judged at their own
// size: a short first segment of a very long path keeps both its vertices.
TEST(ProfileSamples, AShortSegmentOfALongPathKeepsItsVertices) {
  const Surface s = Flat(21);
  const std::vector<Point2> path = {{0, 0}, {10, 0}, {1e13, 0}};
  ProfileRequest r;
  r.path = path;
  r.samples = 2;
  const Result<std::vector<ProfileSample>> out = Profile(s, r);
  ASSERT_TRUE(out.ok()) << out.status().message();
  ASSERT_EQ(out->size(), 3u);
  EXPECT_EQ((*out)[0].x, 0.0);
  EXPECT_EQ((*out)[0].distance, 0.0);
  EXPECT_EQ((*out)[1].x, 10.0);
  EXPECT_EQ((*out)[1].distance, 10.0);
  EXPECT_EQ((*out)[2].x, 1e13);
  // And judged at the coordinates' size too: a crossing on the line the path
  // starts on, 10 000 units from the origin, is that vertex (1e-12 off it).
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 200001, 2);
  spec.frame = {0.0, 0.1, 0.1, 0.1};  // x in [0, 20000], z in [0, 0.1]
  spec.encoding.normalize = false;
  const Surface long_grid =
      std::move(*Surface::Create(spec, {MakeTile(SampleType::kF32, 200001, 2, std::vector<double>(400002, 1.0), "long")}));
  const std::vector<Point2> from_a_line = {{10000.3, 0.05}, {10000.65, 0.05}, {19000, 0.05}};
  ProfileRequest e;
  e.path = from_a_line;
  e.spacing = 1000;
  e.exact = true;
  const Result<std::vector<ProfileSample>> exact = Profile(long_grid, e);
  ASSERT_TRUE(exact.ok()) << exact.status().message();
  for (size_t i = 1; i < exact->size(); ++i) {
    ASSERT_GT((*exact)[i].distance - (*exact)[i - 1].distance, 1e-9) << "samples " << i - 1 << " and " << i;
  }
}

// ---------------------------------------------------------------------------
// Errors.

TEST(ProfileErrors, BadRequestsAreInvalidArgument) {
  const Surface s = Flat(5);
  const std::vector<Point2> two = {{-1, 0}, {1, 0}}, one = {{0, 0}}, none = {};
  const std::vector<Point2> nan_path = {{0, 0}, {std::nan(""), 0}}, inf_path = {{0, 0}, {1, kInf}};
  const struct {
    const char* name;
    const std::vector<Point2>* path;
    double spacing;
    int64_t samples;
    size_t max_samples;
    StatusCode code = StatusCode::kInvalidArgument;
  } cases[] = {
      {"empty_path", &none, 1, 0, 1000},
      {"one_point", &one, 1, 0, 1000},
      {"neither_spacing_nor_samples", &two, 0, 0, 1000},
      {"both_spacing_and_samples", &two, 0.5, 10, 1000},
      {"negative_spacing", &two, -1, 0, 1000},
      {"nan_spacing", &two, std::nan(""), 0, 1000},
      {"inf_spacing", &two, kInf, 0, 1000},
      {"one_sample", &two, 0, 1, 1000},
      {"negative_samples", &two, 0, -5, 1000},
      {"nan_in_path", &nan_path, 1, 0, 1000},
      {"inf_in_path", &inf_path, 1, 0, 1000},
      {"too_many_by_spacing", &two, 1e-6, 0, 1000, StatusCode::kResourceExhausted},
      {"too_many_by_count", &two, 0, 5000, 1000, StatusCode::kResourceExhausted},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    ProfileRequest r;
    r.path = *c.path;
    r.spacing = c.spacing;
    r.samples = c.samples;
    r.max_samples = c.max_samples;
    const Result<std::vector<ProfileSample>> out = Profile(s, r);
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(out.status().code(), c.code);
    EXPECT_FALSE(out.status().message().empty());
  }
  // The valid neighbours.
  ProfileRequest ok;
  ok.path = two;
  ok.samples = 998;  // 998 spaced + 2 vertices = the limit
  ok.max_samples = 1000;
  EXPECT_TRUE(Profile(s, ok).ok());
  ok.samples = 0;
  ok.spacing = 0.5;
  EXPECT_TRUE(Profile(s, ok).ok());
}

// exact adds a sample at every cell-edge crossing: a long path over a large
// grid with a tight limit is refused rather than growing without bound.
TEST(ProfileErrors, ExactCrossingsPastTheLimitAreResourceExhausted) {
  const Surface s = Flat(201);  // 200 x 200 cells
  ProfileRequest r;
  const std::vector<Point2> path = {{-100, -100}, {100, 99.5}};
  r.path = path;
  r.samples = 2;
  r.exact = true;
  r.max_samples = 100;  // the path crosses ~ 600 lines
  const Result<std::vector<ProfileSample>> out = Profile(s, r);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.status().code(), StatusCode::kResourceExhausted);
  r.max_samples = 100000;
  EXPECT_TRUE(Profile(s, r).ok());
}

}  // namespace
}  // namespace terrain::testing::geo
