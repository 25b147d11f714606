#include "core/mesh_export.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/vec3.h"

namespace terrain {

bool SampleRangeForBounds(const Surface& surface, const Bounds& bbox, SampleRange* out) {
  const GridFrame& f = surface.spec().frame;
  const int64_t last_row = surface.rows() - 1, last_col = surface.cols() - 1;
  if (last_row < 1 || last_col < 1) return false;
  const double eps = Surface::kBoundsEpsilonCells;
  // Cell-space coordinates of the rectangle's edges: c grows east, d south.
  const double c_lo = (bbox.min_x - f.origin_x) / f.spacing_x;
  const double c_hi = (bbox.max_x - f.origin_x) / f.spacing_x;
  const double d_lo = (f.origin_z - bbox.max_z) / f.spacing_z;
  const double d_hi = (f.origin_z - bbox.min_z) / f.spacing_z;
  if (!(c_lo <= c_hi) || !(d_lo <= d_hi)) return false;  // NaN or inverted
  if (c_hi < -eps || d_hi < -eps || c_lo > double(last_col) + eps || d_lo > double(last_row) + eps) return false;
  auto clamp_floor = [eps](double v, int64_t hi) {
    return std::clamp<int64_t>(int64_t(std::floor(std::clamp(v + eps, -1.0, double(hi) + 1))), 0, hi);
  };
  auto clamp_ceil = [eps](double v, int64_t hi) {
    return std::clamp<int64_t>(int64_t(std::ceil(std::clamp(v - eps, -1.0, double(hi) + 1))), 0, hi);
  };
  SampleRange r{clamp_floor(d_lo, last_row), clamp_floor(c_lo, last_col), clamp_ceil(d_hi, last_row),
                clamp_ceil(c_hi, last_col)};
  // At least one cell each way, so a degenerate rectangle still has a mesh.
  if (r.row1 <= r.row0) {
    if (r.row0 < last_row) r.row1 = r.row0 + 1; else r.row0 = r.row1 - 1;
  }
  if (r.col1 <= r.col0) {
    if (r.col0 < last_col) r.col1 = r.col0 + 1; else r.col0 = r.col1 - 1;
  }
  *out = r;
  return true;
}

int64_t CoarseCount(int64_t first, int64_t last, int64_t k) {
  const int64_t span = last - first;
  return span / k + 1 + (span % k != 0 ? 1 : 0);
}

int64_t MeshVertexCount(const SampleRange& range, int64_t step) {
  return CoarseCount(range.row0, range.row1, step) * CoarseCount(range.col0, range.col1, step);
}

namespace {

// The coarse grid of a mesh: every step-th sample of the range, plus its last
// row and column.
struct CoarseGrid {
  SampleRange range;
  int64_t step;
  int64_t rows, cols;

  int64_t SampleRow(int64_t i) const { return std::min(range.row0 + i * step, range.row1); }
  int64_t SampleCol(int64_t j) const { return std::min(range.col0 + j * step, range.col1); }
  size_t Vertex(int64_t i, int64_t j) const { return size_t(i) * size_t(cols) + size_t(j); }
  size_t size() const { return size_t(rows) * size_t(cols); }
};

// Each vertex's height (has_data marks those with one); returns the lowest,
// or 0 when none has data.
double SampleVertexHeights(const Surface& surface, const CoarseGrid& g, ExportedMesh& m, std::vector<double>& heights) {
  double min_h = std::numeric_limits<double>::infinity();
  for (int64_t i = 0; i < g.rows; ++i) {
    for (int64_t j = 0; j < g.cols; ++j) {
      const size_t v = g.Vertex(i, j);
      const std::optional<double> h = surface.VertexHeight(g.SampleRow(i), g.SampleCol(j));
      if (h && std::isfinite(*h)) {
        m.has_data[v] = 1;
        heights[v] = *h;
        min_h = std::min(min_h, *h);
      }
    }
  }
  return std::isfinite(min_h) ? min_h : 0.0;
}

// positions_exact in the glTF frame (x, y, -z), a vertex without data at the
// lowest height; sets the origin.
void WriteExactPositions(const GridFrame& f, const CoarseGrid& g, std::vector<double>& heights, double min_h,
                         ExportedMesh& m) {
  // Sample (r, c) is at x = ox + c*sx, z = oz - r*sz.
  auto gx = [&](int64_t j) { return f.origin_x + double(g.SampleCol(j)) * f.spacing_x; };
  auto gz = [&](int64_t i) { return -(f.origin_z - double(g.SampleRow(i)) * f.spacing_z); };
  m.origin = {gx(0), min_h, gz(0)};
  for (int64_t i = 0; i < g.rows; ++i) {
    for (int64_t j = 0; j < g.cols; ++j) {
      const size_t v = g.Vertex(i, j);
      if (!m.has_data[v]) heights[v] = min_h;
      m.positions_exact[3 * v + 0] = gx(j);
      m.positions_exact[3 * v + 1] = heights[v];
      m.positions_exact[3 * v + 2] = gz(i);
    }
  }
}

// The diagonal of coarse cell (i, j): the surface's own at step 1, else the
// manifest's rule on the coarse grid.
bool CoarseCellUsesBC(const Surface& surface, const CoarseGrid& g, int64_t i, int64_t j) {
  if (g.step == 1) return surface.CellUsesBCDiagonal(g.SampleRow(i), g.SampleCol(j));
  const Triangulation tri = surface.spec().triangulation;
  if (tri == Triangulation::kAlternating) {
    const int64_t row = surface.spec().rows_run_north ? (g.rows - 2 - i) : i;
    return ((row + j) & 1) == 0;
  }
  return tri == Triangulation::kBC;
}

// A cell in a missing tile has no faces even when its corners (shared with
// present tiles) have data; a coarse cell checks the fine cells at its four
// corners.
bool CoarseCellInPresentTiles(const Surface& surface, const CoarseGrid& g, int64_t i, int64_t j) {
  const int64_t r0 = g.SampleRow(i), r1 = g.SampleRow(i + 1) - 1, c0 = g.SampleCol(j), c1 = g.SampleCol(j + 1) - 1;
  CellHeights unused;
  return surface.CellCorners(r0, c0, &unused) &&
         (g.step == 1 || (surface.CellCorners(r0, c1, &unused) && surface.CellCorners(r1, c0, &unused) &&
                          surface.CellCorners(r1, c1, &unused)));
}

// Triangles, counter-clockwise seen from +y in the (x, y, -z) frame (A is
// north-west, B north-east, C south-west, D south-east):
//   bc: ABC -> (A, C, B), DCB -> (D, B, C); ad: ABD -> (A, D, B), ADC -> (A, C, D).
// Returns each vertex's sum of its faces' normals, weighted by area.
std::vector<Vec3> AddTriangles(const Surface& surface, const CoarseGrid& g, ExportedMesh& m) {
  m.indices.reserve(size_t(g.rows - 1) * size_t(g.cols - 1) * 6);
  std::vector<Vec3> acc(g.size(), Vec3{0, 0, 0});
  auto pos = [&](uint32_t v) {
    // Relative to the origin, in double, for the normals.
    return Vec3{m.positions_exact[3 * v] - m.origin[0], m.positions_exact[3 * v + 1] - m.origin[1],
                m.positions_exact[3 * v + 2] - m.origin[2]};
  };
  auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    if (!m.has_data[a] || !m.has_data[b] || !m.has_data[c]) return;
    m.indices.insert(m.indices.end(), {a, b, c});
    const Vec3 p = pos(a);
    const Vec3 nrm = Cross(pos(b) - p, pos(c) - p);  // length = twice the area: area weighting
    acc[a] = acc[a] + nrm;
    acc[b] = acc[b] + nrm;
    acc[c] = acc[c] + nrm;
  };
  for (int64_t i = 0; i + 1 < g.rows; ++i) {
    for (int64_t j = 0; j + 1 < g.cols; ++j) {
      const bool bc = CoarseCellUsesBC(surface, g, i, j);
      if (!CoarseCellInPresentTiles(surface, g, i, j)) continue;
      const uint32_t a = uint32_t(i * g.cols + j), b = a + 1, c = uint32_t((i + 1) * g.cols + j), d = c + 1;
      if (bc) {
        add(a, c, b);
        add(d, b, c);
      } else {
        add(a, d, b);
        add(a, c, d);
      }
    }
  }
  return acc;
}

// The float buffers: positions relative to the origin, their bounds, and
// unit normals (up where a vertex has no face).
void FinishFloatBuffers(const std::vector<Vec3>& acc, ExportedMesh& m) {
  const size_t n = acc.size();
  m.positions.resize(3 * n);
  m.normals.resize(3 * n);
  constexpr float kInf = std::numeric_limits<float>::infinity();
  m.pos_min = {kInf, kInf, kInf};
  m.pos_max = {-kInf, -kInf, -kInf};
  for (size_t v = 0; v < n; ++v) {
    for (int k = 0; k < 3; ++k) {
      const float p = float(m.positions_exact[3 * v + k] - m.origin[k]);
      m.positions[3 * v + k] = p;
      m.pos_min[k] = std::min(m.pos_min[k], p);
      m.pos_max[k] = std::max(m.pos_max[k], p);
    }
    const double len = Length(acc[v]);
    const Vec3 u = len > 0 ? (1.0 / len) * acc[v] : Vec3{0, 1, 0};
    m.normals[3 * v + 0] = float(u.x);
    m.normals[3 * v + 1] = float(u.y);
    m.normals[3 * v + 2] = float(u.z);
  }
}

}  // namespace

ExportedMesh BuildMesh(const Surface& surface, const SampleRange& range, int64_t step) {
  const CoarseGrid g{range, step, CoarseCount(range.row0, range.row1, step), CoarseCount(range.col0, range.col1, step)};
  ExportedMesh m;
  m.step = step;
  m.grid_rows = g.rows;
  m.grid_cols = g.cols;
  m.has_data.assign(g.size(), 0);
  m.positions_exact.resize(3 * g.size());
  std::vector<double> heights(g.size(), 0.0);
  const double min_h = SampleVertexHeights(surface, g, m, heights);
  WriteExactPositions(surface.spec().frame, g, heights, min_h, m);
  FinishFloatBuffers(AddTriangles(surface, g, m), m);
  return m;
}

}  // namespace terrain
