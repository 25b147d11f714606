#include "core/placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/cell_faces.h"
#include "core/vec3.h"

namespace terrain {
namespace {

// Points on a face in its own 2-D frame (x, z relative to the cell's A).
struct Point {
  double x, z;
};

double Cross2(Point a, Point b, Point c) { return (b.x - a.x) * (c.z - a.z) - (b.z - a.z) * (c.x - a.x); }

bool InsideTriangle(Point p, const CellFace& f) {
  const Point a{f.v[0].x, f.v[0].z}, b{f.v[1].x, f.v[1].z}, c{f.v[2].x, f.v[2].z};
  const double d1 = Cross2(a, b, p), d2 = Cross2(b, c, p), d3 = Cross2(c, a, p);
  const bool has_neg = d1 < 0 || d2 < 0 || d3 < 0, has_pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(has_neg && has_pos);
}

// The face's plane y = y0 + gx * (x - x0) + gz * (z - z0) through v[0].
struct Plane {
  double gx, gz;
  Vec3 v0;
  double At(Point p) const { return v0.y + gx * (p.x - v0.x) + gz * (p.z - v0.z); }
};

Plane PlaneOf(const CellFace& f) {
  const Vec3 n = Cross(f.v[1] - f.v[0], f.v[2] - f.v[0]);
  return {-n.x / n.y, -n.z / n.y, f.v[0]};
}

// Visits every point of `face` that can be an extreme of its plane over the
// disc (centre c, radius r), calling visit(height). Returns whether the face
// touches the disc at all (so holes under the disc are found too).
template <typename Visit>
bool VisitCandidates(const CellFace& face, Point c, double r, bool with_heights, Visit&& visit) {
  bool touches = false;
  const Plane plane = with_heights ? PlaneOf(face) : Plane{0, 0, {}};
  auto emit = [&](Point, double y) {
    touches = true;
    if (with_heights) visit(y);
  };
  // Vertices inside the disc.
  for (const Vec3& v : face.v) {
    if (std::hypot(v.x - c.x, v.z - c.z) <= r) emit({v.x, v.z}, v.y);
  }
  // Edge crossings of the rim: |p + u (q - p) - c| = r for u in [0, 1].
  for (int i = 0; i < 3; ++i) {
    const Vec3& p = face.v[i];
    const Vec3& q = face.v[(i + 1) % 3];
    const double ex = q.x - p.x, ez = q.z - p.z, fx = p.x - c.x, fz = p.z - c.z;
    const double a = ex * ex + ez * ez, b = 2 * (fx * ex + fz * ez), k = fx * fx + fz * fz - r * r;
    const double disc = b * b - 4 * a * k;
    if (a == 0 || disc < 0) continue;
    const double root = std::sqrt(disc);
    for (double u : {(-b - root) / (2 * a), (-b + root) / (2 * a)}) {
      if (u >= 0 && u <= 1) emit({p.x + u * ex, p.z + u * ez}, p.y + u * (q.y - p.y));
    }
  }
  // The centre, and the rim points up and down the face's gradient.
  if (InsideTriangle(c, face)) emit(c, plane.At(c));
  if (with_heights) {
    const double g = std::hypot(plane.gx, plane.gz);
    if (g > 0) {
      for (double sign : {1.0, -1.0}) {
        const Point p{c.x + sign * r * plane.gx / g, c.z + sign * r * plane.gz / g};
        if (InsideTriangle(p, face)) emit(p, plane.At(p));
      }
    }
  }
  return touches;
}

}  // namespace

const char* PlacementStatusName(PlacementStatus s) {
  switch (s) {
    case PlacementStatus::kOk: return "ok";
    case PlacementStatus::kOutOfBounds: return "out_of_bounds";
    case PlacementStatus::kNoData: return "no_data";
    case PlacementStatus::kTooSteep: return "too_steep";
    case PlacementStatus::kInvalid: return "invalid";
    case PlacementStatus::kDiscTooLarge: return "disc_too_large";
  }
  return "?";
}

std::array<double, 4> RotationFromUp(const std::array<double, 3>& n) {
  // q = (up x n, 1 + up . n), normalised; up x n = (n.z, 0, -n.x).
  const double w = 1.0 + n[1];
  const double len = std::sqrt(n[2] * n[2] + n[0] * n[0] + w * w);
  return {n[2] / len, 0.0, -n[0] / len, w / len};
}

namespace {

struct CellBox {
  int64_t col0, col1, row0, row1;
  int64_t cells() const { return (col1 - col0 + 1) * (row1 - row0 + 1); }
};

// Cells under the disc's bounding box (half-extents rx, rz in local units),
// clipped to the grid.
CellBox DiscBox(const Surface& surface, double x, double z, double rx, double rz) {
  const GridFrame& f = surface.spec().frame;
  const auto cell_range = [](double lo, double hi, int64_t cells) {
    // Clamped as doubles first: a far disc's cell coordinate need not fit an int64.
    const double last = double(cells - 1);
    return std::pair<int64_t, int64_t>{int64_t(std::clamp(std::floor(lo), 0.0, last)),
                                       int64_t(std::clamp(std::floor(hi), 0.0, last))};
  };
  const auto [col0, col1] =
      cell_range((x - rx - f.origin_x) / f.spacing_x, (x + rx - f.origin_x) / f.spacing_x, surface.cols() - 1);
  const auto [row0, row1] =
      cell_range((f.origin_z - (z + rz)) / f.spacing_z, (f.origin_z - (z - rz)) / f.spacing_z, surface.rows() - 1);
  return {col0, col1, row0, row1};
}

// The disc's bounding box within the terrain's bounds (and their tolerance).
bool DiscInBounds(const Surface& surface, double x, double z, double rx, double rz) {
  const GridFrame& f = surface.spec().frame;
  const Bounds b = surface.bounds();
  const double slack_x = Surface::kBoundsEpsilonCells * f.spacing_x, slack_z = Surface::kBoundsEpsilonCells * f.spacing_z;
  return x - rx >= b.min_x - slack_x && x + rx <= b.max_x + slack_x && z - rz >= b.min_z - slack_z &&
         z + rz <= b.max_z + slack_z;
}

}  // namespace

int64_t DiscCells(const Surface& surface, double x, double z, double radius, MetricScale scale) {
  if (!(radius > 0) || !std::isfinite(radius) || !std::isfinite(x) || !std::isfinite(z)) return 0;
  const double rx = radius / scale.x, rz = radius / scale.z;
  return DiscInBounds(surface, x, z, rx, rz) ? DiscBox(surface, x, z, rx, rz).cells() : 0;
}

bool GroundUnderDisc(const Surface& surface, double x, double z, double radius, double* min_height,
                     double* max_height, PlacementStatus* status, MetricScale scale) {
  const GridFrame& f = surface.spec().frame;
  // The disc is round in metres; in local units its half-extents are these.
  const double rx = radius / scale.x, rz = radius / scale.z;
  if (!DiscInBounds(surface, x, z, rx, rz)) {
    *status = PlacementStatus::kOutOfBounds;
    return false;
  }
  const auto [col0, col1, row0, row1] = DiscBox(surface, x, z, rx, rz);
  if ((col1 - col0 + 1) * (row1 - row0 + 1) > kMaxDiscCells) {
    *status = PlacementStatus::kDiscTooLarge;
    return false;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int64_t row = row0; row <= row1; ++row) {
    for (int64_t col = col0; col <= col1; ++col) {
      CellFacePair faces;
      if (!GetCellFaces(surface, row, col, &faces)) {
        // A cell of a missing tile is a hole if the disc reaches its rectangle.
        const double x0 = f.origin_x + double(col) * f.spacing_x, z1 = f.origin_z - double(row) * f.spacing_z;
        const double gap_x = std::max({0.0, x0 - x, x - (x0 + f.spacing_x)}) * scale.x;
        const double gap_z = std::max({0.0, (z1 - f.spacing_z) - z, z - z1}) * scale.z;
        if (std::hypot(gap_x, gap_z) <= radius) {
          *status = PlacementStatus::kNoData;
          return false;
        }
        continue;
      }
      // All disc geometry in metres relative to the cell's A corner.
      for (CellFace* face : {&faces.first, &faces.second}) {
        for (Vec3& v : face->v) {
          v.x *= scale.x;
          v.z *= scale.z;
        }
      }
      for (const CellFace* face : {&faces.first, &faces.second}) {
        const Point centre{(x - faces.anchor_x) * scale.x, (z - faces.anchor_z) * scale.z};
        const bool touches = VisitCandidates(*face, centre, radius, face->has_data, [&](double y) {
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        });
        if (touches && !face->has_data) {
          *status = PlacementStatus::kNoData;
          return false;
        }
      }
    }
  }
  *min_height = lo;
  *max_height = hi;
  *status = PlacementStatus::kOk;
  return true;
}

Placement Place(const Surface& surface, const PlacementRequest& r) {
  Placement p;
  if (!std::isfinite(r.x) || !std::isfinite(r.z) || !std::isfinite(r.offset) || !std::isfinite(r.radius) ||
      r.radius < 0 || std::isnan(r.max_slope_deg)) {
    p.status = PlacementStatus::kInvalid;
    return p;
  }
  const SurfaceQuery q = surface.SurfaceAt(r.x, r.z, r.scale);
  switch (q.status) {
    case QueryStatus::kOk: break;
    case QueryStatus::kOutOfBounds: p.status = PlacementStatus::kOutOfBounds; return p;
    case QueryStatus::kNoData: p.status = PlacementStatus::kNoData; return p;
    // Finite but too far to locate on the grid: certainly not on the terrain.
    case QueryStatus::kInvalid: p.status = PlacementStatus::kOutOfBounds; return p;
    // A lazy tile that could not be loaded: the handler's TileFailureScope answers 503.
    case QueryStatus::kUnavailable: p.status = PlacementStatus::kNoData; return p;
  }
  double ground = q.height;
  p.ground_min = p.ground_max = q.height;
  if (r.radius > 0) {
    if (!GroundUnderDisc(surface, r.x, r.z, r.radius, &p.ground_min, &p.ground_max, &p.status, r.scale)) return p;
    // The centre is under the disc too. (A disc too small to touch a face
    // where the centre's cell was found, on the edge tolerance or a grid
    // line, would otherwise have no extremes at all.)
    p.ground_min = std::min(p.ground_min, q.height);
    p.ground_max = std::max(p.ground_max, q.height);
    ground = p.ground_max;
  }
  p.normal = q.normal;
  p.slope_deg = q.slope_deg;
  if (q.slope_deg > r.max_slope_deg) {
    p.status = PlacementStatus::kTooSteep;
    return p;
  }
  p.position = {r.x, ground + r.offset, r.z};
  p.rotation = r.align_to_normal ? RotationFromUp(q.normal) : std::array<double, 4>{0, 0, 0, 1};
  p.status = PlacementStatus::kOk;
  return p;
}

}  // namespace terrain
