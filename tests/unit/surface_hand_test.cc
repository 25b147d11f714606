// Hand-computed cases from the seed's formulas (../shared/seed/README.md) on
// one small heightmap, and the seed's centring. The same cases are put to the
// MeshOracle, so the oracle the property tests rely on is checked by hand too.
//
// Tolerance: 1e-12 (every value below is exact in binary; the slack only
// allows for a different but equivalent order of operations).
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/surface.h"
#include "unit/mesh_oracle.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

constexpr double kTol = 1e-12;

// The heightmap, row 0 north, spacing 1, centred: width = depth = 2, so
// sample (i, j) is at x = -1 + j, z = 1 - i.
//     row 0:  1  2  4
//     row 1:  3  5  9
//     row 2:  0  6  8
const std::vector<double> kHeights = {1, 2, 4, 3, 5, 9, 0, 6, 8};

Surface MakeHand(Triangulation tri, double dx = 1.0, double dz = 1.0) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 3, 3);
  spec.frame = CentredFrame(3, 3, dx, dz);
  spec.triangulation = tri;
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kF32, 3, 3, kHeights, "hand.r32"));
  Result<Surface> s = Surface::Create(spec, std::move(tiles));
  EXPECT_TRUE(s.ok()) << s.status().message();
  return std::move(s).value();
}

MeshOracle HandOracle(Triangulation tri) {
  MeshOracle::Grid g;
  g.rows = g.cols = 3;
  g.heights = kHeights;
  g.origin_x = -1;
  g.origin_z = 1;
  g.triangulation = tri;
  return MeshOracle(g);
}

struct HandCase {
  const char* what;
  Triangulation tri;
  double x, z;
  double expected;
};

// With c = x + 1, d = 1 - z, (s, t) = (c - col, d - row). Cell corners
// A B / C D as in the seed; bc: ABC if s + t <= 1 else DCB; ad: ABD if s >= t
// else ADC; alternating: bc in cells (0,0), (1,1), ad in (0,1), (1,0).
const HandCase kCases[] = {
    // Corners and vertices take the sample's value.
    {"north-west corner = h[0][0]", Triangulation::kBC, -1, 1, 1},
    {"north-east corner: cell (0,1), s=1 t=0, ABC -> B = 4", Triangulation::kBC, 1, 1, 4},
    {"south-west corner: cell (1,0), s=0 t=1, ABC -> C = 0", Triangulation::kBC, -1, -1, 0},
    {"south-east corner: cell (1,1), s=t=1, DCB -> D = 8", Triangulation::kBC, 1, -1, 8},
    {"centre vertex h[1][1] = 5", Triangulation::kBC, 0, 0, 5},
    // Cell (0,0): A=1 B=2 C=3 D=5.
    {"cell(0,0) upper (s,t)=(.25,.25): 1 + .25*1 + .25*2 = 1.75", Triangulation::kBC, -0.75, 0.75, 1.75},
    {"cell(0,0) lower (.75,.5): 5 + .25*(3-5) + .5*(2-5) = 3", Triangulation::kBC, -0.25, 0.5, 3.0},
    {"cell(0,0) on B-C diagonal (.5,.5): 1 + .5 + 1 = 2.5", Triangulation::kBC, -0.5, 0.5, 2.5},
    {"cell(0,0) on B-C diagonal (.25,.75): 1 + .25 + 1.5 = 2.75", Triangulation::kBC, -0.75, 0.25, 2.75},
    // Cell (1,1): A=5 B=9 C=6 D=8.
    {"cell(1,1) upper (.5,.25): 5 + .5*4 + .25*1 = 7.25", Triangulation::kBC, 0.5, -0.25, 7.25},
    {"cell(1,1) lower (.75,.75): 8 + .25*(6-8) + .25*(9-8) = 7.75", Triangulation::kBC, 0.75, -0.75, 7.75},
    // Cell (1,0): A=3 B=5 C=0 D=6; cell (0,1): A=2 B=4 C=5 D=9.
    {"cell(1,0) upper (.25,.5): 3 + .25*2 + .5*(0-3) = 2", Triangulation::kBC, -0.75, -0.5, 2.0},
    {"cell(0,1) lower (.5,.75): 9 + .5*(5-9) + .25*(4-9) = 5.75", Triangulation::kBC, 0.5, 0.25, 5.75},
    // The closed boundary belongs to the last cell.
    {"east edge (1, .5): cell(0,1) s=1 t=.5, DCB: 9 + .5*(4-9) = 6.5", Triangulation::kBC, 1, 0.5, 6.5},
    {"south edge (-.5, -1): cell(1,0) s=.5 t=1, DCB: 6 + .5*(0-6) = 3", Triangulation::kBC, -0.5, -1, 3.0},
    // ad on cell (0,0): ABD y = A + s(B-A) + t(D-B); ADC y = A + s(D-C) + t(C-A).
    {"ad cell(0,0) ABD (.75,.25): 1 + .75 + .25*3 = 2.5 (bc: 2.25)", Triangulation::kAD, -0.25, 0.75, 2.5},
    {"ad cell(0,0) ADC (.25,.75): 1 + .25*2 + .75*2 = 3 (bc: 2.75)", Triangulation::kAD, -0.75, 0.25, 3.0},
    {"ad cell(0,0) on A-D diagonal (.5,.5): (A+D)/2 = 3", Triangulation::kAD, -0.5, 0.5, 3.0},
    {"ad south-east corner: ABD with s=t=1 -> D = 8", Triangulation::kAD, 1, -1, 8},
    // alternating: (0,0) is bc, (0,1) and (1,0) are ad.
    {"alt cell(0,0) is bc (.25,.75): 2.75", Triangulation::kAlternating, -0.75, 0.25, 2.75},
    {"alt cell(0,1) is ad, ADC (.25,.75): 2 + .25*4 + .75*3 = 5.25 (bc: 4.75)", Triangulation::kAlternating,
     0.25, 0.25, 5.25},
    {"alt cell(1,0) is ad, ABD (.75,.25): 3 + .75*2 + .25*1 = 4.75 (bc: 3.75)", Triangulation::kAlternating,
     -0.25, -0.25, 4.75},
};

TEST(SurfaceHand, HeightsMatchTheSeedFormulasWorkedByHand) {
  for (const HandCase& c : kCases) {
    SCOPED_TRACE(c.what);
    const Surface s = MakeHand(c.tri);
    const HeightQuery q = s.Height(c.x, c.z);
    ASSERT_EQ(q.status, QueryStatus::kOk);
    EXPECT_NEAR(q.height, c.expected, kTol);
  }
}

TEST(MeshOracleHand, OracleGivesTheHandValuesToo) {
  for (const HandCase& c : kCases) {
    SCOPED_TRACE(c.what);
    const OracleAnswer a = HandOracle(c.tri).Cast(c.x, c.z);
    ASSERT_FALSE(a.drawn_hits.empty());
    for (const OracleHit& h : a.drawn_hits) EXPECT_NEAR(h.height, c.expected, kTol);
  }
}

TEST(SurfaceHand, SampleZeroZeroIsTheNorthWestCornerWhenCentred) {
  // 5 rows x 4 cols, spacing (2, 3): width = 6, depth = 12, origin (-3, +6).
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 4, 5);
  spec.frame = GridFrame{-0.5 * 6.0, 0.5 * 12.0, 2.0, 3.0};
  std::vector<double> raw(20);
  for (int i = 0; i < 20; ++i) raw[size_t(i)] = 10.0 * i;  // sample (i, j) = 10 * (4i + j)
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kF32, 4, 5, raw, "centred.r32"));
  Result<Surface> made = Surface::Create(spec, std::move(tiles));
  ASSERT_TRUE(made.ok()) << made.status().message();
  const Surface& s = *made;

  const Bounds b = s.bounds();
  EXPECT_EQ(b.min_x, -3.0);
  EXPECT_EQ(b.max_x, 3.0);
  EXPECT_EQ(b.min_z, -6.0);
  EXPECT_EQ(b.max_z, 6.0);
  // The seed: c = (x + 0.5*width)/dx = 0 and d = (z - 0.5*depth)/-dz = 0 at (-3, 6).
  const CellPoint nw = s.Locate(-3.0, 6.0);
  EXPECT_EQ(nw.status, QueryStatus::kOk);
  EXPECT_EQ(nw.row, 0);
  EXPECT_EQ(nw.col, 0);
  EXPECT_EQ(nw.s, 0.0);
  EXPECT_EQ(nw.t, 0.0);
  EXPECT_EQ(s.Height(-3.0, 6.0).height, 0.0);    // sample (0, 0)
  EXPECT_EQ(s.Height(3.0, 6.0).height, 30.0);    // sample (0, 3): north-east
  EXPECT_EQ(s.Height(-3.0, -6.0).height, 160.0); // sample (4, 0): south-west
  EXPECT_EQ(s.Height(3.0, -6.0).height, 190.0);  // sample (4, 3): south-east
  EXPECT_EQ(s.Height(-1.0, 3.0).height, 50.0);   // sample (1, 1): x = -3 + 2, z = 6 - 3
  // The south-east corner is in the last cell with s = t = 1 (closed bounds).
  const CellPoint se = s.Locate(3.0, -6.0);
  EXPECT_EQ(se.row, 3);
  EXPECT_EQ(se.col, 2);
  EXPECT_EQ(se.s, 1.0);
  EXPECT_EQ(se.t, 1.0);
}

// SurfaceAt on cell (0,0) of the hand map. With s = (x - x0)/dx and
// t = (z0 - z)/dz: dy/dx = (dy/ds)/dx, dy/dz = -(dy/dt)/dz, n ~ (-dy/dx, 1, -dy/dz).
struct NormalCase {
  const char* what;
  Triangulation tri;
  double dx, dz;
  double s, t;            // inside cell (0,0)
  double gx, gz;          // dy/dx, dy/dz worked by hand
};

const NormalCase kNormalCases[] = {
    // ABC: dy/ds = B-A = 1, dy/dt = C-A = 2 -> n ~ (-1, 1, 2).
    {"bc ABC", Triangulation::kBC, 1, 1, 0.25, 0.25, 1, -2},
    // DCB: dy/ds = D-C = 2, dy/dt = D-B = 3 -> n ~ (-2, 1, 3).
    {"bc DCB", Triangulation::kBC, 1, 1, 0.75, 0.5, 2, -3},
    // On the B-C diagonal the point belongs to ABC (surface.h).
    {"bc diagonal belongs to ABC", Triangulation::kBC, 1, 1, 0.5, 0.5, 1, -2},
    // ABD: dy/ds = B-A = 1, dy/dt = D-B = 3 -> n ~ (-1, 1, 3).
    {"ad ABD", Triangulation::kAD, 1, 1, 0.75, 0.25, 1, -3},
    // ADC: dy/ds = D-C = 2, dy/dt = C-A = 2 -> n ~ (-2, 1, 2).
    {"ad ADC", Triangulation::kAD, 1, 1, 0.25, 0.75, 2, -2},
    {"ad diagonal belongs to ABD", Triangulation::kAD, 1, 1, 0.5, 0.5, 1, -3},
    // Non-square spacing dx = 2, dz = 0.5 on ABC: dy/dx = 1/2, dy/dz = -2/0.5 = -4.
    {"bc ABC dx=2 dz=0.5", Triangulation::kBC, 2, 0.5, 0.25, 0.25, 0.5, -4},
};

// Decimal coordinates of a sample (a lat/lon typed by a person) miss it by
// ~1e-12 cells; within kBoundsEpsilonCells of a grid line the point is on
// it, so the answer is the stored sample itself, bit for bit. Farther off
// it is interpolated as usual.
TEST(SurfaceHand, PointsWithinEpsilonOfASampleGiveTheSampleExactly) {
  // Irrational spacing: x = origin + j*dx is inexact, as in degree grids.
  const double dx = 1.0 / 1200.0, dz = 1.0 / 1200.0;
  std::vector<double> heights(9);
  for (size_t i = 0; i < 9; ++i) heights[i] = 100.1 + 7.3 * double(i) + 0.01 * double(i * i);
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 3, 3);
  spec.frame = CentredFrame(3, 3, dx, dz);
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kF32, 3, 3, heights, "eps.r32"));
  Result<Surface> made = Surface::Create(spec, std::move(tiles));
  ASSERT_TRUE(made.ok());
  const Surface& s = made.value();
  const double x0 = -dx, z0 = dz;  // sample (0, 0) when centred
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const float stored = float(heights[size_t(i) * 3 + size_t(j)]);
      for (double off : {0.0, 3e-10, -3e-10}) {  // cells
        const double x = x0 + (j + off) * dx, z = z0 - (i - off) * dz;
        const HeightQuery q = s.Height(x, z);
        ASSERT_EQ(q.status, QueryStatus::kOk) << i << "," << j;
        EXPECT_EQ(q.height, double(stored)) << "sample " << i << "," << j << " offset " << off;
      }
    }
  }
  // 1e-6 cells off a sample is a different point: interpolated, not snapped.
  const HeightQuery near = s.Height(x0 + 1e-6 * dx, z0);
  EXPECT_NE(near.height, double(float(heights[0])));
  EXPECT_NEAR(near.height, double(float(heights[0])), 1e-3);
}

// The closed boundary's tolerance is Surface::kBoundsEpsilonCells = 1e-9,
// in cells (LocateIn compares c = (x - origin_x) / spacing_x and the same d
// against [-eps, max + eps]), not in world units: the cases below are run on
// spacings of 1e-3 and 1e3, where a world-unit tolerance would move the
// boundary by a factor of 1e3 either way. On the hand map (corners by the
// cases above) a point 0.9e-9 cells outside an edge or a corner is clamped
// onto it and answers the edge's height; 2e-9 and 1e-8 cells outside are out
// of bounds, through Height, SurfaceAt and the batch Heights alike.
TEST(SurfaceHand, BoundaryToleranceIsOneBillionthOfACell) {
  struct EdgeCase {
    const char* what;
    double c, d;    // the boundary point, in cells (c east, d south)
    double dc, dd;  // outward direction, in cells
    double height;  // at the boundary point, by hand (bc)
  };
  const EdgeCase edges[] = {
      {"west edge, d = .5: cell(0,0) s=0 t=.5, ABC: 1 + .5*(3-1) = 2", 0, 0.5, -1, 0, 2.0},
      {"east edge, d = .5: cell(0,1) s=1 t=.5, DCB: 6.5", 2, 0.5, 1, 0, 6.5},
      {"north edge, c = .5: cell(0,0) s=.5 t=0, ABC: 1 + .5*(2-1) = 1.5", 0.5, 0, 0, -1, 1.5},
      {"south edge, c = .5: cell(1,0) s=.5 t=1, DCB: 3", 0.5, 2, 0, 1, 3.0},
      {"north-west corner", 0, 0, -1, -1, 1.0},
      {"north-east corner", 2, 0, 1, -1, 4.0},
      {"south-west corner", 0, 2, -1, 1, 0.0},
      {"south-east corner", 2, 2, 1, 1, 8.0},
  };
  for (double spacing : {1e-3, 1e3}) {
    const Surface s = MakeHand(Triangulation::kBC, spacing, spacing);
    const GridFrame f = s.spec().frame;
    for (const EdgeCase& e : edges) {
      for (double off : {0.9e-9, 2e-9, 1e-8}) {
        SCOPED_TRACE(std::string(e.what) + ", spacing " + std::to_string(spacing) + ", " + std::to_string(off * 1e9) +
                     "e-9 cells outside");
        const double x = f.origin_x + (e.c + e.dc * off) * spacing;
        const double z = f.origin_z - (e.d + e.dd * off) * spacing;
        const bool inside = off < 1e-9;
        const HeightQuery q = s.Height(x, z);
        const SurfaceQuery sq = s.SurfaceAt(x, z);
        double batch = 0;
        const Point2 pt{x, z};
        s.Heights(std::span<const Point2>(&pt, 1), std::span<double>(&batch, 1));
        if (inside) {
          EXPECT_EQ(q.status, QueryStatus::kOk);
          if (q.status != QueryStatus::kOk) continue;
          EXPECT_NEAR(q.height, e.height, 1e-9);
          EXPECT_EQ(q.height, s.Height(f.origin_x + e.c * spacing, f.origin_z - e.d * spacing).height);
          EXPECT_EQ(sq.status, QueryStatus::kOk);
          EXPECT_EQ(sq.height, q.height);
          EXPECT_EQ(batch, q.height);
        } else {
          EXPECT_EQ(q.status, QueryStatus::kOutOfBounds);
          EXPECT_TRUE(std::isnan(q.height));
          EXPECT_EQ(sq.status, QueryStatus::kOutOfBounds);
          EXPECT_TRUE(std::isnan(batch));
          EXPECT_EQ(s.Locate(x, z).status, QueryStatus::kOutOfBounds);
        }
      }
    }
  }
}

TEST(SurfaceHand, NormalsAndSlopesMatchTheFaceGradientWorkedByHand) {
  for (const NormalCase& c : kNormalCases) {
    SCOPED_TRACE(c.what);
    const Surface s = MakeHand(c.tri, c.dx, c.dz);
    const GridFrame f = s.spec().frame;
    const SurfaceQuery q = s.SurfaceAt(f.origin_x + c.s * c.dx, f.origin_z - c.t * c.dz);
    ASSERT_EQ(q.status, QueryStatus::kOk);
    const double len = std::sqrt(c.gx * c.gx + 1 + c.gz * c.gz);
    EXPECT_NEAR(q.normal[0], -c.gx / len, kTol);
    EXPECT_NEAR(q.normal[1], 1 / len, kTol);
    EXPECT_NEAR(q.normal[2], -c.gz / len, kTol);
    EXPECT_NEAR(q.slope_deg, std::atan(std::hypot(c.gx, c.gz)) * 180.0 / M_PI, 1e-9);
  }
}

TEST(SurfaceHand, AlternatingParityCountsRowsInTheManifestsDirection) {
  // 3x3 samples = 2x2 cells. rows_run south: cell (0,0) is even -> bc.
  // rows_run north: internal row 0 is manifest row 1, so cell (0,0) is odd -> ad.
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 3, 3);
  spec.triangulation = Triangulation::kAlternating;
  for (bool north : {false, true}) {
    spec.rows_run_north = north;
    std::vector<std::optional<Tile>> tiles;
    tiles.push_back(MakeTile(SampleType::kF32, 3, 3, kHeights, "hand.r32"));
    Result<Surface> s = Surface::Create(spec, std::move(tiles));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->CellUsesBCDiagonal(0, 0), !north);
    EXPECT_EQ(s->CellUsesBCDiagonal(0, 1), north);
    EXPECT_EQ(s->CellUsesBCDiagonal(1, 0), north);
    EXPECT_EQ(s->CellUsesBCDiagonal(1, 1), !north);
  }
}

}  // namespace
}  // namespace terrain::testing
