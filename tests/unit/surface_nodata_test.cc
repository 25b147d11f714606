// No-data samples: a triangle that touches one has no height; the other
// triangle of the same cell keeps its height when it does not touch it.
// NaN float samples are no-data whatever the nodata value.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "core/surface.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

// 3x3 samples, spacing 1, origin (0, 0): x = col, z = -row. Only the centre
// sample (1, 1) is a hole:
//     1  2  4
//     3  *  9
//     0  6  8
Surface CentreHole(SampleType type, std::optional<double> nodata, double marker, Triangulation tri) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 3, 3);
  spec.encoding.normalize = false;
  spec.encoding.nodata = nodata;
  spec.triangulation = tri;
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(type, 3, 3, {1, 2, 4, 3, marker, 9, 0, 6, 8}, "hole.bin"));
  Result<Surface> s = Surface::Create(spec, std::move(tiles));
  EXPECT_TRUE(s.ok()) << s.status().message();
  return std::move(s).value();
}

struct TriangleCase {
  const char* what;
  Triangulation tri;
  double x, z;
  std::optional<double> expected;  // nullopt: no_data
};

// Which faces touch the centre vertex (1,1): in cell (0,0) it is D, in (0,1)
// C, in (1,0) B, in (1,1) A.
const TriangleCase kTriangles[] = {
    // bc: ABC of cell (0,0) = {(0,0),(0,1),(1,0)} misses the centre: 1 + .25*1 + .25*2.
    {"bc cell(0,0) ABC has height", Triangulation::kBC, 0.25, -0.25, 1.75},
    {"bc cell(0,0) on the diagonal belongs to ABC: 1 + .5 + 1", Triangulation::kBC, 0.5, -0.5, 2.5},
    {"bc cell(0,0) DCB touches D", Triangulation::kBC, 0.75, -0.75, std::nullopt},
    {"bc cell(0,1) ABC touches C", Triangulation::kBC, 1.25, -0.25, std::nullopt},
    {"bc cell(0,1) DCB touches C", Triangulation::kBC, 1.75, -0.75, std::nullopt},
    {"bc cell(1,0) ABC touches B", Triangulation::kBC, 0.25, -1.25, std::nullopt},
    {"bc cell(1,0) DCB touches B", Triangulation::kBC, 0.75, -1.75, std::nullopt},
    {"bc cell(1,1) ABC touches A", Triangulation::kBC, 1.25, -1.25, std::nullopt},
    // DCB of cell (1,1) = {(2,2),(2,1),(1,2)}: 8 + .25*(6-8) + .25*(9-8).
    {"bc cell(1,1) DCB has height", Triangulation::kBC, 1.75, -1.75, 7.75},
    {"bc the hole vertex itself", Triangulation::kBC, 1.0, -1.0, std::nullopt},
    {"bc data vertex (0,0) is in cell (0,0)'s ABC", Triangulation::kBC, 0.0, 0.0, 1.0},
    // A data vertex or edge is on the mesh if any complete triangle has it:
    // vertex (0,1) = 2 is cell (0,1)'s A (its ABC touches the hole) but also
    // the end of cell (0,0)'s drawn ABC.
    {"bc data vertex (0,1): cell (0,0)'s ABC ends there", Triangulation::kBC, 1.0, 0.0, 2.0},
    {"bc data vertex (1,0): cell (0,0)'s ABC ends there", Triangulation::kBC, 0.0, -1.0, 3.0},
    // Vertex (2,1) = 6 falls in cell (1,1) at s = 0, t = 1: on its diagonal, so DCB has it.
    {"bc data vertex (2,1): cell (1,1)'s DCB", Triangulation::kBC, 1.0, -2.0, 6.0},
    // The edge (0,1)-(1,1) ends at the hole: every triangle along it touches it.
    {"bc edge into the hole vertex is not drawn", Triangulation::kBC, 1.0, -0.25, std::nullopt},
    {"bc diagonal of cell (0,1) touches the hole", Triangulation::kBC, 1.5, -0.5, std::nullopt},
    {"bc point just west of vertex (0,1) is in cell (0,0)'s ABC", Triangulation::kBC, 0.999, 0.0, 1.999},
    // ad: every face of cells (0,0) and (1,1) contains A-D, so touches the centre;
    // cell (0,1): ABD = {(0,1),(0,2),(1,2)} misses it: A=2 B=4 D=9, s=.75 t=.25: 2 + .75*2 + .25*5.
    {"ad cell(0,0) ABD touches D", Triangulation::kAD, 0.75, -0.25, std::nullopt},
    {"ad cell(0,1) ABD has height", Triangulation::kAD, 1.75, -0.25, 4.75},
    {"ad cell(0,1) ADC touches C", Triangulation::kAD, 1.25, -0.75, std::nullopt},
    // cell (1,0): ADC = {(1,0),(2,1),(2,0)} misses it: A=3 C=0 D=6, s=.25 t=.75: 3 + .25*6 + .75*(-3).
    {"ad cell(1,0) ADC has height", Triangulation::kAD, 0.25, -1.75, 2.25},
    {"ad cell(1,0) ABD touches B", Triangulation::kAD, 0.75, -1.25, std::nullopt},
};

TEST(SurfaceNoData, OnlyTrianglesTouchingTheHoleHaveNoHeight) {
  struct Encoding {
    const char* what;
    SampleType type;
    std::optional<double> nodata;
    double marker;
  };
  const Encoding encodings[] = {
      {"f32 NaN sample, no nodata value", SampleType::kF32, std::nullopt, std::nan("")},
      {"f32 NaN sample, another nodata value", SampleType::kF32, -9999.0, std::nan("")},
      {"f32 nodata -9999", SampleType::kF32, -9999.0, -9999.0},
      {"i16 nodata -32768", SampleType::kI16, -32768.0, -32768.0},
      {"u16 nodata 65535", SampleType::kU16, 65535.0, 65535.0},
      {"u8 nodata 255", SampleType::kU8, 255.0, 255.0},
  };
  for (const Encoding& e : encodings) {
    for (const TriangleCase& c : kTriangles) {
      SCOPED_TRACE(std::string(e.what) + ": " + c.what);
      const Surface s = CentreHole(e.type, e.nodata, e.marker, c.tri);
      const HeightQuery q = s.Height(c.x, c.z);
      const SurfaceQuery sq = s.SurfaceAt(c.x, c.z);
      if (c.expected) {
        ASSERT_EQ(q.status, QueryStatus::kOk);
        EXPECT_NEAR(q.height, *c.expected, 1e-12);
        EXPECT_EQ(sq.status, QueryStatus::kOk);
      } else {
        EXPECT_EQ(q.status, QueryStatus::kNoData);
        EXPECT_TRUE(std::isnan(q.height));
        EXPECT_EQ(sq.status, QueryStatus::kNoData);
        EXPECT_TRUE(std::isnan(sq.normal[1]));
      }
    }
  }
}

TEST(SurfaceNoData, HoleVerticesAreExcludedFromVertexHeightAndTheHeightRange) {
  // The hole's marker is the largest raw value, so a range that counted it would show.
  const Surface s = CentreHole(SampleType::kU16, 65535.0, 65535.0, Triangulation::kBC);
  EXPECT_EQ(s.VertexHeight(1, 1), std::nullopt);
  EXPECT_EQ(s.VertexHeight(1, 2), 9.0);
  EXPECT_EQ(s.min_height(), 0.0);
  EXPECT_EQ(s.max_height(), 9.0);
}

TEST(SurfaceNoData, NodataComparesTheRawSampleNotTheDecodedHeight) {
  // u16 normalized with scale 65535: raw 7 decodes to 7, nodata = 7 is raw.
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 2, 2);
  spec.encoding.scale = 65535.0;
  spec.encoding.nodata = 7.0;
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kU16, 2, 2, {7, 1, 1, 1}, "raw.r16"));
  Result<Surface> s = Surface::Create(spec, std::move(tiles));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->Height(0.1, -0.1).status, QueryStatus::kNoData);  // ABC touches A = raw 7
  const HeightQuery lower = s->Height(0.9, -0.9);                // DCB = raw 1, 1, 1
  ASSERT_EQ(lower.status, QueryStatus::kOk);
  EXPECT_NEAR(lower.height, 1.0, 1e-12);
}

// A manifest nodata that is not exactly a float (-9999.9, as many DEMs give it)
// marks f32 samples that store float(-9999.9). GDAL compares float bands with
// the nodata value cast to float; a double comparison never matches and turns
// the void into a -9999.9 m pit. Regression test: the core compares in the
// sample type's precision since 8bc2b31.
TEST(SurfaceNoData, F32NodataMatchesTheSampleStoredAsFloat) {
  const Surface s = CentreHole(SampleType::kF32, -9999.9, double(float(-9999.9)), Triangulation::kBC);
  EXPECT_EQ(s.Height(1.0, -1.0).status, QueryStatus::kNoData);
  EXPECT_EQ(s.VertexHeight(1, 1), std::nullopt);
  EXPECT_EQ(s.min_height(), 0.0);
}

}  // namespace
}  // namespace terrain::testing
