// Ray casts against the triangle mesh of a Surface.
//
// A ray is origin + t * direction for t >= 0 in local space (x east, y up,
// z north); distances are world units along the ray, so the direction need
// not be unit length. The first intersection with the rendered triangles is
// found by walking only the cells the ray's ground track crosses (a 2-D DDA
// over the grid, Amanatides & Woo), after clipping the ray to the terrain's
// rectangle and to its height range: a ray across a huge world costs the
// cells it crosses. Triangles are two-sided, so a ray from below the ground
// hits where it comes out. Faces touching a no-data sample are holes.
//
// Thread safety: pure functions of a const Surface.
#pragma once

#include <array>
#include <limits>

#include "core/geo_frame.h"
#include "core/surface.h"

namespace terrain {

struct Ray {
  std::array<double, 3> origin{};
  std::array<double, 3> direction{};
  double max_distance = std::numeric_limits<double>::infinity();  // world units, > 0
};

struct RayHit {
  QueryStatus status = QueryStatus::kOk;  // kInvalid for NaN/inf input, a zero direction or max_distance <= 0
  bool hit = false;
  std::array<double, 3> position{};  // origin + t * direction
  double distance = 0;               // t * |direction|, world units
  std::array<double, 3> normal{};    // of the face hit, unit, ny > 0
};

// `geo`, the terrain's frame if it has one: normals are then in metres at
// the hit (on a geographic grid, degrees are not metres), as SurfaceAt's are.
RayHit CastRay(const Surface& surface, const Ray& ray, const GeoFrame* geo = nullptr);

// At most how many cells CastRay walks for `ray` (its ground track's cells
// within the terrain's rectangle and height range; 0 for a ray that cannot
// hit), for callers that bound the work of many rays together.
double RayCells(const Surface& surface, const Ray& ray);

// Most cells the rays of one request may walk together (checked with
// RayCells): some 3 s of one core.
constexpr double kMaxRequestRayCells = 64.0 * (1 << 20);

}  // namespace terrain
