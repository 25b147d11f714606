// Mesh export (core/mesh_export.h) and its GLB/OBJ writers: the exported
// triangles are exactly the surface Height() answers on (every triangulation,
// tiles, rows running north), counter-clockwise from +y, with unit normals
// that are exact on a tilted plane and the area-weighted face mean elsewhere;
// holes drop the triangles that touch them; coarse steps keep the extent;
// bboxes round outwards; the GLB container is well formed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "api/preview_handlers.h"
#include "core/mesh_export.h"
#include "core/surface.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

Surface MakeSurface(Triangulation tri, bool rows_north, std::mt19937_64& rng, int tiles = 2, int size = 9) {
  SurfaceSpec spec;
  spec.layout = Layout(tiles, tiles, size, size);
  spec.frame = CentredFrame(WorldRows(spec.layout), WorldCols(spec.layout), 2.5, 1.5);
  spec.frame.origin_x += 350000.0;  // large coordinates: a UTM easting
  spec.triangulation = tri;
  spec.rows_run_north = rows_north;
  const RawGrid grid = RandomGrid(SampleType::kF32, WorldRows(spec.layout), WorldCols(spec.layout), rng);
  Result<Surface> s = Surface::Create(spec, CutIntoTiles(grid, SampleType::kF32, spec.layout));
  EXPECT_TRUE(s.ok()) << s.status().message();
  return std::move(s).value();
}

struct P3 {
  double x, y, z;  // glTF frame (x, y, -z)
};

P3 VertexOf(const ExportedMesh& m, uint32_t v) {
  return {m.positions_exact[3 * v], m.positions_exact[3 * v + 1], m.positions_exact[3 * v + 2]};
}

double CrossY(P3 a, P3 b, P3 c) {
  const double e1x = b.x - a.x, e1z = b.z - a.z, e2x = c.x - a.x, e2z = c.z - a.z;
  return e1z * e2x - e1x * e2z;
}

// The height of the exported triangle under (x, z), or NaN when no triangle
// of the cell holds the point; an independent barycentric interpolation.
double MeshHeight(const ExportedMesh& m, double x, double z) {
  const double X = x, Z = -z;
  double best = std::nan("");
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const P3 a = VertexOf(m, m.indices[t]), b = VertexOf(m, m.indices[t + 1]), c = VertexOf(m, m.indices[t + 2]);
    const double det = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
    const double u = ((X - a.x) * (c.z - a.z) - (c.x - a.x) * (Z - a.z)) / det;
    const double v = ((b.x - a.x) * (Z - a.z) - (X - a.x) * (b.z - a.z)) / det;
    constexpr double kTol = -1e-9;
    if (u >= kTol && v >= kTol && u + v <= 1 - kTol) {
      best = a.y + u * (b.y - a.y) + v * (c.y - a.y);
      break;
    }
  }
  return best;
}

TEST(MeshExport, TrianglesAreTheSurfaceForEveryTriangulation) {
  std::mt19937_64 rng(9);
  for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
    for (bool north : {false, true}) {
      const Surface s = MakeSurface(tri, north, rng);
      const SampleRange all{0, 0, s.rows() - 1, s.cols() - 1};
      const ExportedMesh m = BuildMesh(s, all, 1);
      SCOPED_TRACE(std::string(TriangulationName(tri)) + (north ? " rows north" : ""));
      ASSERT_EQ(m.grid_rows, s.rows());
      ASSERT_EQ(m.grid_cols, s.cols());
      ASSERT_EQ(m.indices.size(), size_t((s.rows() - 1) * (s.cols() - 1) * 6));
      const GridFrame& f = s.spec().frame;
      for (int64_t i = 0; i < s.rows(); ++i) {
        for (int64_t j = 0; j < s.cols(); ++j) {
          const P3 p = VertexOf(m, uint32_t(i * s.cols() + j));
          EXPECT_EQ(p.x, f.origin_x + double(j) * f.spacing_x);
          EXPECT_EQ(p.z, -(f.origin_z - double(i) * f.spacing_z));
          EXPECT_EQ(p.y, *s.VertexHeight(i, j));
        }
      }
      for (size_t t = 0; t < m.indices.size(); t += 3) {
        EXPECT_GT(CrossY(VertexOf(m, m.indices[t]), VertexOf(m, m.indices[t + 1]), VertexOf(m, m.indices[t + 2])), 0)
            << "triangle " << t / 3 << " is not counter-clockwise from +y";
      }
      for (size_t v = 0; v < m.normals.size(); v += 3) {
        const double n = std::hypot(m.normals[v], m.normals[v + 1], m.normals[v + 2]);
        EXPECT_NEAR(n, 1.0, 1e-6);
        EXPECT_GT(m.normals[v + 1], 0.0f);
      }
      // Random points: the mesh triangle's height is Height()'s.
      const Bounds b = s.bounds();
      std::uniform_real_distribution<double> ux(b.min_x, b.max_x), uz(b.min_z, b.max_z);
      for (int k = 0; k < 300; ++k) {
        const double x = ux(rng), z = uz(rng);
        const HeightQuery q = s.Height(x, z);
        ASSERT_EQ(q.status, QueryStatus::kOk);
        EXPECT_NEAR(MeshHeight(m, x, z), q.height, 1e-9 * (1 + std::fabs(q.height))) << x << ", " << z;
      }
    }
  }
}

// The exported frame (mesh_export.h): glTF's, X = x (east), Y = y (up),
// Z = -z (south), where (x, z) is the service's local frame with +z north.
// A plane h = a*x + b*z is, in that frame, Y = a*X - b*Z, whose upward unit
// normal is (-dY/dX, 1, -dY/dZ) / |.| = (-a, 1, b) / sqrt(a^2 + 1 + b^2).
// (In the service frame the same normal is (-a, 1, -b): a mesh that forgot to
// negate z would have the sign of the last component wrong.)
TEST(MeshExport, NormalsOfATiltedPlaneAreItsExactNormalInTheGltfFrame) {
  constexpr double a = 0.5, b = -0.75;  // dh/dx, dh/dz
  const double len = std::sqrt(a * a + 1 + b * b);
  const double want[3] = {-a / len, 1 / len, b / len};
  for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
    SCOPED_TRACE(TriangulationName(tri));
    SurfaceSpec spec;
    spec.layout = Layout(2, 2, 5, 5);  // 9 x 9 samples
    spec.frame = {10.0, 20.0, 2.5, 1.5};
    spec.encoding.normalize = false;
    spec.triangulation = tri;
    RawGrid grid{9, 9, std::vector<double>(81)};
    for (int64_t i = 0; i < 9; ++i) {
      for (int64_t j = 0; j < 9; ++j) {
        const double x = spec.frame.origin_x + double(j) * spec.frame.spacing_x;
        const double z = spec.frame.origin_z - double(i) * spec.frame.spacing_z;
        grid.at(i, j) = a * x + b * z;  // 1.25 j + 1.125 i - 10: exact in float
      }
    }
    Result<Surface> s = Surface::Create(spec, CutIntoTiles(grid, SampleType::kF32, spec.layout));
    ASSERT_TRUE(s.ok()) << s.status().message();
    for (int64_t step : {1, 3}) {
      SCOPED_TRACE("step " + std::to_string(step));
      const ExportedMesh m = BuildMesh(*s, {0, 0, 8, 8}, step);
      ASSERT_GT(m.indices.size(), 0u);
      for (size_t v = 0; v < m.normals.size() / 3; ++v) {
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(m.normals[3 * v + k], want[k], 1e-6) << "vertex " << v << " component " << k;
        }
      }
    }
  }
}

// On random terrain every vertex normal is the area-weighted mean of the
// faces around it (mesh_export.h), recomputed here from the exported float
// positions and the index list alone: each triangle's cross product
// (b - a) x (c - a) (length twice its area, up for a CCW triangle) summed
// over the triangles that use the vertex, normalised. The float positions
// round the geometry a little, so "equal" is within 0.05 degrees.
TEST(MeshExport, VertexNormalsAreTheMeanOfTheirFacesFromTheExportedGeometry) {
  std::mt19937_64 rng(17);
  for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
    for (bool north : {false, true}) {
      SCOPED_TRACE(std::string(TriangulationName(tri)) + (north ? " rows north" : ""));
      const Surface s = MakeSurface(tri, north, rng, 2, 7);
      const ExportedMesh m = BuildMesh(s, {0, 0, s.rows() - 1, s.cols() - 1}, 1);
      const size_t n = m.positions.size() / 3;
      std::vector<std::array<double, 3>> sum(n, {0, 0, 0});
      std::vector<int> faces(n, 0);
      auto p = [&](uint32_t v, int k) { return double(m.positions[3 * v + k]); };
      for (size_t t = 0; t < m.indices.size(); t += 3) {
        const uint32_t ia = m.indices[t], ib = m.indices[t + 1], ic = m.indices[t + 2];
        const double e1[3] = {p(ib, 0) - p(ia, 0), p(ib, 1) - p(ia, 1), p(ib, 2) - p(ia, 2)};
        const double e2[3] = {p(ic, 0) - p(ia, 0), p(ic, 1) - p(ia, 1), p(ic, 2) - p(ia, 2)};
        const std::array<double, 3> c = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                         e1[0] * e2[1] - e1[1] * e2[0]};
        for (uint32_t v : {ia, ib, ic}) {
          for (int k = 0; k < 3; ++k) sum[v][k] += c[k];
          ++faces[v];
        }
      }
      int interior = 0;
      for (int64_t i = 0; i < m.grid_rows; ++i) {
        for (int64_t j = 0; j < m.grid_cols; ++j) {
          const size_t v = size_t(i * m.grid_cols + j);
          ASSERT_GT(faces[v], 0) << "vertex " << v;
          const bool inner = i > 0 && j > 0 && i + 1 < m.grid_rows && j + 1 < m.grid_cols;
          if (inner) {
            // Six triangles around an interior vertex of a full mesh; with
            // alternating diagonals four or eight (all four cells' diagonals
            // meet at it, or none does).
            if (tri == Triangulation::kAlternating) {
              EXPECT_TRUE(faces[v] == 4 || faces[v] == 8) << faces[v];
            } else {
              EXPECT_EQ(faces[v], 6);
            }
            ++interior;
          }
          const double l = std::hypot(sum[v][0], sum[v][1], sum[v][2]);
          double dot = 0;
          for (int k = 0; k < 3; ++k) dot += sum[v][k] / l * double(m.normals[3 * v + k]);
          const double angle_deg = std::acos(std::min(1.0, dot)) * 180.0 / M_PI;
          EXPECT_LT(angle_deg, 0.05) << "vertex (" << i << ", " << j << "): exported normal ("
                                     << m.normals[3 * v] << ", " << m.normals[3 * v + 1] << ", "
                                     << m.normals[3 * v + 2] << ")";
        }
      }
      EXPECT_EQ(interior, int((m.grid_rows - 2) * (m.grid_cols - 2)));
    }
  }
}

TEST(MeshExport, HolesDropTheTrianglesThatTouchThem) {
  // 3x3 samples, the centre is no-data: every triangle but two touches it
  // (bc: ABC of cell (0,0) and DCB of cell (1,1)).
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 3, 3);
  spec.encoding.normalize = false;
  spec.encoding.nodata = -1.0;
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kF32, 3, 3, {1, 2, 4, 3, -1, 9, 0, 6, 8}, "hole"));
  Result<Surface> s = Surface::Create(spec, std::move(tiles));
  ASSERT_TRUE(s.ok());
  const ExportedMesh m = BuildMesh(*s, {0, 0, 2, 2}, 1);
  ASSERT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.has_data[4], 0);
  for (uint32_t v : m.indices) EXPECT_NE(v, 4u);
  EXPECT_NEAR(MeshHeight(m, 0.25, -0.25), 1.75, 1e-12);
  EXPECT_NEAR(MeshHeight(m, 1.75, -1.75), 7.75, 1e-12);
}

TEST(MeshExport, MissingTilesHaveNoTriangles) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 2, 3, 3);
  spec.encoding.normalize = false;
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kF32, 3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9}, "left"));
  tiles.push_back(std::nullopt);
  Result<Surface> s = Surface::Create(spec, std::move(tiles));
  ASSERT_TRUE(s.ok()) << s.status().message();
  const ExportedMesh m = BuildMesh(*s, {0, 0, 2, 4}, 1);
  EXPECT_EQ(m.indices.size(), size_t(2 * 2 * 6));  // only the left tile's 4 cells
}

TEST(MeshExport, CoarseStepsKeepTheExtentAndHitTheVertices) {
  std::mt19937_64 rng(3);
  const Surface s = MakeSurface(Triangulation::kAlternating, false, rng, 2, 11);  // 21 x 21
  EXPECT_EQ(CoarseCount(0, 20, 3), 8);  // 0 3 6 9 12 15 18 20
  EXPECT_EQ(CoarseCount(0, 20, 4), 6);  // 0 4 8 12 16 20
  const ExportedMesh m = BuildMesh(s, {0, 0, 20, 20}, 3);
  ASSERT_EQ(m.grid_rows, 8);
  ASSERT_EQ(m.grid_cols, 8);
  EXPECT_EQ(m.indices.size(), size_t(7 * 7 * 6));
  const GridFrame& f = s.spec().frame;
  const P3 last = VertexOf(m, uint32_t(8 * 8 - 1));
  EXPECT_EQ(last.x, f.origin_x + 20 * f.spacing_x);
  EXPECT_EQ(last.y, *s.VertexHeight(20, 20));
  const P3 mid = VertexOf(m, uint32_t(2 * 8 + 5));  // sample (6, 15)
  EXPECT_EQ(mid.y, *s.VertexHeight(6, 15));
  // The coarse grid alternates its own diagonals: cell (0,0) bc, (0,1) ad.
  auto tri_has = [&](size_t t, uint32_t v) {
    return m.indices[t] == v || m.indices[t + 1] == v || m.indices[t + 2] == v;
  };
  EXPECT_TRUE(tri_has(0, 1) && tri_has(0, 8));  // ABC of cell (0,0): B = 1, C = 8
  EXPECT_TRUE(tri_has(6, 1) && tri_has(6, 10));  // ABD of cell (0,1): A = 1, D = 10
}

TEST(MeshExport, BoundsRoundOutwards) {
  std::mt19937_64 rng(4);
  const Surface s = MakeSurface(Triangulation::kBC, false, rng, 1, 9);
  const GridFrame& f = s.spec().frame;
  auto x_of = [&](double c) { return f.origin_x + c * f.spacing_x; };
  auto z_of = [&](double d) { return f.origin_z - d * f.spacing_z; };
  SampleRange r;
  ASSERT_TRUE(SampleRangeForBounds(s, {x_of(1.5), x_of(3.2), z_of(5.5), z_of(2.0)}, &r));
  EXPECT_EQ(r.row0, 2);
  EXPECT_EQ(r.row1, 6);
  EXPECT_EQ(r.col0, 1);
  EXPECT_EQ(r.col1, 4);
  ASSERT_TRUE(SampleRangeForBounds(s, {x_of(-5), x_of(50), z_of(50), z_of(-5)}, &r));
  EXPECT_EQ(r.row0, 0);
  EXPECT_EQ(r.col1, 8);
  EXPECT_EQ(r.row1, 8);
  // A point-sized box on the last sample still gets one cell.
  ASSERT_TRUE(SampleRangeForBounds(s, {x_of(8), x_of(8), z_of(8), z_of(8)}, &r));
  EXPECT_EQ(r.col0, 7);
  EXPECT_EQ(r.col1, 8);
  EXPECT_FALSE(SampleRangeForBounds(s, {x_of(9), x_of(10), z_of(3), z_of(2)}, &r));
  EXPECT_EQ(MeshVertexCount({0, 0, 8, 8}, 1), 81);
}

uint32_t U32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

TEST(MeshExport, GlbContainerAndObjText) {
  std::mt19937_64 rng(5);
  const Surface s = MakeSurface(Triangulation::kBC, false, rng, 1, 5);
  const ExportedMesh m = BuildMesh(s, {0, 0, 4, 4}, 1);
  const std::string glb = api::WriteGlb(m, "t");
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(U32(glb, 4), 2u);
  EXPECT_EQ(U32(glb, 8), glb.size());
  const uint32_t json_len = U32(glb, 12);
  EXPECT_EQ(U32(glb, 16), 0x4E4F534Au);
  EXPECT_EQ(json_len % 4, 0u);
  const auto doc = nlohmann::json::parse(glb.substr(20, json_len));
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  const size_t bin_at = 20 + json_len;
  EXPECT_EQ(U32(glb, bin_at + 4), 0x004E4942u);
  EXPECT_EQ(bin_at + 8 + U32(glb, bin_at), glb.size());
  EXPECT_EQ(doc["accessors"][0]["count"], 25);
  EXPECT_EQ(doc["accessors"][2]["count"], 16 * 2 * 3);
  EXPECT_EQ(doc["nodes"][0]["translation"][0].get<double>(), m.origin[0]);
  // The first position, read back, plus the translation is vertex 0.
  const size_t pos_at = bin_at + 8 + doc["bufferViews"][0].value("byteOffset", 0);
  float p0[3];
  std::memcpy(p0, glb.data() + pos_at, sizeof p0);
  EXPECT_NEAR(double(p0[1]) + m.origin[1], *s.VertexHeight(0, 0), 1e-3);

  const std::string obj = api::WriteObj(m, "t");
  size_t v = 0, vn = 0, f = 0;
  for (size_t at = 0; at < obj.size();) {
    const size_t end = obj.find('\n', at);
    const std::string line = obj.substr(at, end - at);
    if (line.starts_with("v ")) ++v;
    if (line.starts_with("vn ")) ++vn;
    if (line.starts_with("f ")) ++f;
    at = end + 1;
  }
  EXPECT_EQ(v, 25u);
  EXPECT_EQ(vn, 25u);
  EXPECT_EQ(f, 32u);
}

}  // namespace
}  // namespace terrain::testing
