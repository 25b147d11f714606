// Placement: putting objects on the ground, the seed's walking camera
// generalised (y = ground height + offset).
//
// With radius 0 the ground is the height at (x, z). With radius > 0 it is the
// highest ground under the disc of that radius, computed exactly: the surface
// is piecewise planar, so its maximum (and minimum) over the disc lies on a
// vertex inside the disc, where a triangle edge crosses the rim, or on the
// rim where a face's gradient points, inside that face; every triangle the
// disc touches is examined. The disc must lie wholly on the terrain
// (else out_of_bounds) and touch no hole (else no_data).
//
// Normal and slope are those of the face under the centre (surface.h says
// which face owns an edge or a diagonal). "normal" alignment is the shortest
// rotation taking +y onto that normal, as a unit quaternion (x, y, z, w).
//
// Thread safety: pure functions of a const Surface.
#pragma once

#include <array>

#include "core/surface.h"

namespace terrain {

struct PlacementRequest {
  double x = 0, z = 0;         // local space
  double offset = 0;           // added to the ground height
  double radius = 0;           // >= 0, world units
  bool align_to_normal = false;
  double max_slope_deg = 90;   // a steeper face under the centre is too_steep
  // Metres per local unit (geographic grids): radius, normal and slope are
  // then in metres. (1, 1) for grids in metres.
  MetricScale scale;
};

// kInvalid: NaN/inf input or a negative radius. kDiscTooLarge: the disc
// covers more than kMaxDiscCells cells (a request error, not a spot's).
enum class PlacementStatus : uint8_t { kOk, kOutOfBounds, kNoData, kTooSteep, kInvalid, kDiscTooLarge };
const char* PlacementStatusName(PlacementStatus s);  // "ok", "out_of_bounds", ..., "disc_too_large"

struct Placement {
  PlacementStatus status = PlacementStatus::kOk;
  std::array<double, 3> position{};
  std::array<double, 3> normal{};
  double slope_deg = 0;
  std::array<double, 4> rotation{0, 0, 0, 1};  // (qx, qy, qz, qw)
  double ground_min = 0, ground_max = 0;       // under the disc (radius > 0); the height otherwise
};

// Most cells a disc may cover; a larger radius is kDiscTooLarge, which
// bounds the work of one placement.
constexpr int64_t kMaxDiscCells = 1 << 20;
// Most cells the discs of one request may cover together (callers check it
// with DiscCells before placing): 16 of the largest discs, about half a
// second of one core; past it, a request of many large discs is split.
constexpr int64_t kMaxRequestDiscCells = int64_t(16) << 20;

// The cells under the bounding box of the disc of `radius` (in metres with
// `scale`) at (x, z), clipped to the grid: the work GroundUnderDisc does
// there. 0 for radius 0 and for input it would refuse as invalid.
int64_t DiscCells(const Surface& surface, double x, double z, double radius, MetricScale scale = {});

Placement Place(const Surface& surface, const PlacementRequest& request);

// The exact extremes of the surface over a disc. False (with `status`) when
// the disc leaves the terrain, touches a hole or covers too many cells.
// With `scale`, `radius` is in metres and the disc round in metres.
bool GroundUnderDisc(const Surface& surface, double x, double z, double radius, double* min_height,
                     double* max_height, PlacementStatus* status, MetricScale scale = {});

// The unit quaternion (x, y, z, w) of the shortest rotation taking +y onto
// the unit vector `n` (n.y > 0).
std::array<double, 4> RotationFromUp(const std::array<double, 3>& n);

}  // namespace terrain
