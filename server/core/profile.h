// Profiles: heights along a polyline in local space.
//
// Samples are taken along each straight segment at a fixed spacing (or as a
// number of evenly spaced samples over the whole path), distances measured
// along the path, and every path vertex is a sample too. With `exact`, the
// points where the path crosses a cell edge or a cell's diagonal are added:
// the surface is piecewise planar, so its profile is piecewise linear with
// breaks exactly there, and those samples give the exact profile. Samples are
// in order of distance; coincident samples are merged.
//
// Thread safety: pure functions of a const Surface.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "core/status.h"
#include "core/surface.h"

namespace terrain {

struct ProfileRequest {
  std::span<const Point2> path;  // >= 2 vertices, finite
  double spacing = 0;            // > 0: one sample every `spacing` world units along the path
  int64_t samples = 0;           // or > 1: this many evenly spaced samples (first and last vertex included)
  bool exact = false;            // add cell-edge and diagonal crossings
  size_t max_samples = 1'000'000;
};

enum class ProfileSampleKind : uint8_t { kSpaced, kVertex, kCellEdge };

struct ProfileSample {
  double x, z;
  double distance;  // along the path from its first vertex, world units
  double height;    // NaN where there is none
  ProfileSampleKind kind;
};

// Fails with InvalidArgument for a path of fewer than 2 points, a non-finite
// coordinate, or neither or both of spacing/samples; with ResourceExhausted
// for more samples than max_samples (the message says how many).
Result<std::vector<ProfileSample>> Profile(const Surface& surface, const ProfileRequest& request);

// Evenly spaced samples over a path `total` long, shared by the local and the
// geodesic profile: one every `step`; `count` of them, as a double (a huge
// path over a tiny spacing passes any integer type).
struct ProfileSpacing {
  double step = 0;
  double count = 1;
};

// The spacing asked (`spacing` when `by_spacing`, else `samples` over the
// whole path), or ResourceExhausted when the spaced samples alone, or the
// path's `vertices` alone, pass `max_samples`: a bound checked before any
// work (vertices may merge with samples; the callers check the merged answer).
Result<ProfileSpacing> PlanProfileSpacing(double total, bool by_spacing, double spacing, int64_t samples,
                                          size_t vertices, size_t max_samples);

// The checks of a request shared by the local and the geodesic profile, in
// this order, each failing with InvalidArgument: a path of at least 2
// points; every point `valid` (else the message `invalid_point`); exactly one
// of `spacing` (finite, > 0) and `samples` (> 1) given (else the message
// `spacing_or_samples`). True when the samples are by spacing, false when
// they are a count.
template <typename Point, typename IsValidPoint>
Result<bool> ValidateProfileRequest(std::span<const Point> path, IsValidPoint valid, const char* invalid_point,
                                    double spacing, int64_t samples, const char* spacing_or_samples) {
  if (path.size() < 2) return InvalidArgument("a profile path needs at least 2 points");
  for (const Point& p : path) {
    if (!valid(p)) return InvalidArgument(invalid_point);
  }
  const bool by_spacing = spacing > 0 && std::isfinite(spacing);
  const bool by_count = samples > 1;
  if (by_spacing == by_count) return InvalidArgument(spacing_or_samples);
  return by_spacing;
}

}  // namespace terrain
