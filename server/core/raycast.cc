#include "core/raycast.h"

#include <algorithm>
#include <cmath>

#include "core/cell_faces.h"
#include "core/vec3.h"

namespace terrain {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Barycentric slack, so a ray along an edge or through a vertex still hits
// one of the faces that share it; as wide as Surface::Height's tolerance at
// grid lines and the grid's edge, so a ray down at a point Height answers
// hits there too.
constexpr double kEdgeSlack = Surface::kBoundsEpsilonCells;

// Moller-Trumbore, two-sided. Returns t of the hit or +inf.
double IntersectFace(const CellFace& face, Vec3 origin, Vec3 dir) {
  const Vec3 e1 = face.v[1] - face.v[0];
  const Vec3 e2 = face.v[2] - face.v[0];
  const Vec3 p = Cross(dir, e2);
  const double det = Dot(e1, p);
  if (det == 0.0) return kInf;  // the ray is parallel to the face's plane
  const double inv = 1.0 / det;
  const Vec3 s = origin - face.v[0];
  const double u = Dot(s, p) * inv;
  if (u < -kEdgeSlack || u > 1.0 + kEdgeSlack) return kInf;
  const Vec3 q = Cross(s, e1);
  const double v = Dot(dir, q) * inv;
  if (v < -kEdgeSlack || u + v > 1.0 + kEdgeSlack) return kInf;
  return Dot(e2, q) * inv;
}

// Narrows [t0, t1] to where lo <= p0 + t * dp <= hi (a slab); false if empty.
bool ClipSlab(double p0, double dp, double lo, double hi, double* t0, double* t1) {
  if (dp == 0.0) return p0 >= lo && p0 <= hi;
  double a = (lo - p0) / dp, b = (hi - p0) / dp;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
  return *t0 <= *t1;
}

bool AllFinite(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// A ray made ready for the cell walk: its unit direction, in cell space, and
// the part [t0, t1] of it inside the terrain's rectangle and height range.
struct ClippedRay {
  Vec3 o, dir;
  double c0, d0, dc, dd;  // cell space: c grows east, d grows south, one unit a cell
  double t0, t1;
};

enum class Clip { kInvalid, kMiss, kWalk };

Clip ClipRay(const Surface& surface, const Ray& ray, ClippedRay* r) {
  r->o = {ray.origin[0], ray.origin[1], ray.origin[2]};
  // Work with the unit direction (scaled first, so a direction of 1e-300 or
  // 1e300 neither underflows nor overflows); t is then the distance itself.
  const Vec3 raw{ray.direction[0], ray.direction[1], ray.direction[2]};
  const double largest = std::max({std::fabs(raw.x), std::fabs(raw.y), std::fabs(raw.z)});
  if (!AllFinite(ray.origin) || !AllFinite(ray.direction) || !(largest > 0) || std::isnan(ray.max_distance) ||
      !(ray.max_distance > 0)) {
    return Clip::kInvalid;
  }
  // Divided, not multiplied by 1 / largest: that overflows for a subnormal largest.
  const Vec3 scaled{raw.x / largest, raw.y / largest, raw.z / largest};
  r->dir = (1.0 / Length(scaled)) * scaled;
  if (std::isnan(surface.max_height())) return Clip::kMiss;  // no data anywhere

  const GridFrame& f = surface.spec().frame;
  r->c0 = (r->o.x - f.origin_x) / f.spacing_x;
  r->dc = r->dir.x / f.spacing_x;
  r->d0 = (f.origin_z - r->o.z) / f.spacing_z;
  r->dd = -r->dir.z / f.spacing_z;
  const double max_c = double(surface.cols() - 1), max_d = double(surface.rows() - 1);

  r->t0 = 0.0;
  r->t1 = ray.max_distance;
  // Slightly widened slabs: a ray exactly along the edge stays inside.
  constexpr double kSlabSlack = 1e-9;
  if (!ClipSlab(r->c0, r->dc, -kSlabSlack, max_c + kSlabSlack, &r->t0, &r->t1) ||
      !ClipSlab(r->d0, r->dd, -kSlabSlack, max_d + kSlabSlack, &r->t0, &r->t1)) {
    return Clip::kMiss;
  }
  const double h_slack = 1e-9 * std::max(1.0, std::fabs(surface.max_height()) + std::fabs(surface.min_height()));
  if (!ClipSlab(r->o.y, r->dir.y, surface.min_height() - h_slack, surface.max_height() + h_slack, &r->t0, &r->t1)) {
    return Clip::kMiss;
  }
  // A ray whose cell coordinates do not stay finite (an origin near the
  // largest double on a grid finer than one unit) can be walked by no cell
  // index: it misses.
  const double c_enter = r->c0 + r->t0 * r->dc, d_enter = r->d0 + r->t0 * r->dd;
  if (!std::isfinite(r->t0) || !std::isfinite(r->c0) || !std::isfinite(r->d0) || !std::isfinite(c_enter) ||
      !std::isfinite(d_enter)) {
    return Clip::kMiss;
  }
  return Clip::kWalk;
}

// The cell walk (a 2-D DDA, Amanatides & Woo) along a clipped ray's ground
// track, from where it enters the terrain's rectangle: the cell (row, col)
// it is in, and the t at which it crosses the next column and row line.
struct GridWalk {
  int64_t row = 0, col = 0;
  int64_t last_row = 0, last_col = 0;  // the grid's last row and column of cells
  double c_in = 0, d_in = 0;           // the entry point in cell space, held onto the grid
  int step_c = 0, step_d = 0;          // -1, 0 or 1: the way col and row go
  double next_c = 0, next_d = 0;       // t at which the ray crosses the next column / row line
  double delta_c = 0, delta_d = 0;     // t from one column / row line to the next
  double t1 = 0;                       // where the clipped ray ends

  void Start(const ClippedRay& r, const Surface& surface) {
    last_row = surface.rows() - 2;
    last_col = surface.cols() - 2;
    t1 = r.t1;
    const double max_c = double(surface.cols() - 1), max_d = double(surface.rows() - 1);
    const double c_enter = r.c0 + r.t0 * r.dc, d_enter = r.d0 + r.t0 * r.dd;
    c_in = std::clamp(c_enter, 0.0, max_c);
    d_in = std::clamp(d_enter, 0.0, max_d);
    col = std::min(int64_t(std::floor(c_in)), last_col);
    row = std::min(int64_t(std::floor(d_in)), last_row);
    step_c = r.dc > 0 ? 1 : (r.dc < 0 ? -1 : 0);
    step_d = r.dd > 0 ? 1 : (r.dd < 0 ? -1 : 0);
    next_c = step_c > 0 ? (double(col + 1) - r.c0) / r.dc : (step_c < 0 ? (double(col) - r.c0) / r.dc : kInf);
    next_d = step_d > 0 ? (double(row + 1) - r.d0) / r.dd : (step_d < 0 ? (double(row) - r.d0) / r.dd : kInf);
    delta_c = step_c ? 1.0 / std::fabs(r.dc) : kInf;
    delta_d = step_d ? 1.0 / std::fabs(r.dd) : kInf;
  }

  // Steps into the next cell along the ground track; false once the walk
  // has passed the clipped ray's end or left the grid.
  bool Advance() {
    double t_next;
    if (next_c < next_d) {
      t_next = next_c;
      col += step_c;
      next_c += delta_c;
    } else {
      t_next = next_d;
      row += step_d;
      next_d += delta_d;
    }
    return t_next <= t1 && !std::isinf(t_next) && col >= 0 && row >= 0 && col <= last_col && row <= last_row;
  }
};

// The nearest hit found so far: t along the ray (its distance, the direction
// being unit) and the face hit.
struct FaceHit {
  double t = kInf;
  CellFace face{};
  bool found() const { return !std::isinf(t); }
};

// Keeps in `best` the first hit on the drawn faces of cell (row, col), within
// `max_distance`, if it is nearer than what `best` holds.
inline void NearestFaceHit(const Surface& surface, const ClippedRay& r, double max_distance, int64_t row, int64_t col,
                           FaceHit* best) {
  CellFacePair faces;
  if (!GetCellFaces(surface, row, col, &faces)) return;
  const Vec3 rel{r.o.x - faces.anchor_x, r.o.y, r.o.z - faces.anchor_z};
  for (const CellFace* face : {&faces.first, &faces.second}) {
    if (!face->has_data) continue;
    const double t = IntersectFace(*face, rel, r.dir);
    if (t >= 0.0 && t <= max_distance && t < best->t) *best = {t, *face};
  }
}

// The rows (or columns) of cells, of 0..last, a ground track at cell
// coordinate v runs beside, written to out; returns how many. A track
// `along` a grid line (within Height's tolerance) runs between two of them,
// and the faces on both sides reach it; otherwise it is only the `walked` one.
inline int CellsBesideGridLine(double v, bool along, int64_t walked, int64_t last, int64_t out[2]) {
  const double line = std::round(v);
  if (!along || !(std::fabs(v - line) <= Surface::kBoundsEpsilonCells)) {
    out[0] = walked;
    return 1;
  }
  int n = 0;
  for (const double cell : {line - 1, line}) {
    if (cell >= 0 && cell <= double(last)) out[n++] = int64_t(cell);
  }
  return n;
}

// For a ground track along a row and/or column line: keeps in `best` the
// nearest hit in the cells beside the walked one across that line, where the
// walked cell is a hole but the other side may still be drawn.
inline void NearestFaceHitBesideGridLine(const Surface& surface, const ClippedRay& r, double max_distance,
                                         const GridWalk& walk, bool along_row_line, bool along_col_line,
                                         FaceHit* best) {
  int64_t near_rows[2], near_cols[2];
  const int n_rows = CellsBesideGridLine(walk.d_in, along_row_line, walk.row, walk.last_row, near_rows);
  const int n_cols = CellsBesideGridLine(walk.c_in, along_col_line, walk.col, walk.last_col, near_cols);
  for (int i = 0; i < n_rows; ++i) {
    for (int j = 0; j < n_cols; ++j) {
      if (near_rows[i] != walk.row || near_cols[j] != walk.col) {
        NearestFaceHit(surface, r, max_distance, near_rows[i], near_cols[j], best);
      }
    }
  }
}

// The answer for a ray that hits: where, how far, and the face's normal (in
// metres at the hit when the terrain has a geo frame).
RayHit MakeRayHit(const ClippedRay& r, const FaceHit& best, const GridFrame& f, const GeoFrame* geo) {
  RayHit result;
  const double t = best.t + 0.0;  // not -0: a ray from on the surface is 0 away
  result.hit = true;
  result.position = {r.o.x + t * r.dir.x, r.o.y + t * r.dir.y, r.o.z + t * r.dir.z};
  result.distance = t;
  result.normal =
      FaceNormal(best.face, f, geo ? geo->ScaleAt(result.position[0], result.position[2]) : MetricScale{}).array();
  return result;
}

}  // namespace

double RayCells(const Surface& surface, const Ray& ray) {
  ClippedRay r;
  if (ClipRay(surface, ray, &r) != Clip::kWalk) return 0;
  // The cells a ground track crosses: one more than the lines it crosses.
  const double span = std::isfinite(r.t1) ? r.t1 - r.t0 : 0;
  const double cells = (std::fabs(r.dc) + std::fabs(r.dd)) * span + 1;
  const double most = double(surface.cols() + surface.rows());
  return std::isfinite(cells) ? std::min(cells, most) : most;
}

RayHit CastRay(const Surface& surface, const Ray& ray, const GeoFrame* geo) {
  ClippedRay r;
  switch (ClipRay(surface, ray, &r)) {
    case Clip::kInvalid: {
      RayHit invalid;
      invalid.status = QueryStatus::kInvalid;
      return invalid;
    }
    case Clip::kMiss: return RayHit{};
    case Clip::kWalk: break;
  }
  GridWalk walk;
  walk.Start(r, surface);
  const bool along_row_line = r.dd == 0.0, along_col_line = r.dc == 0.0;
  do {
    FaceHit best;
    NearestFaceHit(surface, r, ray.max_distance, walk.row, walk.col, &best);
    if (!best.found() && (along_row_line || along_col_line)) {
      NearestFaceHitBesideGridLine(surface, r, ray.max_distance, walk, along_row_line, along_col_line, &best);
    }
    if (best.found()) return MakeRayHit(r, best, surface.spec().frame, geo);
  } while (walk.Advance());
  return RayHit{};
}

}  // namespace terrain
