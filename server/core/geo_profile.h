// Profiles along a lat/lon path: each leg is a geodesic on the WGS84
// ellipsoid (GeographicLib's GeodesicLine), sampled at a fixed spacing in
// metres or as a number of evenly spaced samples, every path vertex
// included, distances in metres along the geodesics.
//
// Thread safety: pure functions of const inputs.
#pragma once

#include <span>
#include <vector>

#include "core/geo_frame.h"
#include "core/profile.h"
#include "core/status.h"
#include "core/surface.h"

namespace terrain {

struct LatLon {
  double lat_deg;
  double lon_deg;
};

struct GeoProfileRequest {
  std::span<const LatLon> path;  // >= 2 vertices
  double spacing_m = 0;          // > 0, or
  int64_t samples = 0;           // > 1
  size_t max_samples = 1'000'000;
};

struct GeoProfileSample {
  double lat_deg, lon_deg;
  double x, z;        // local; NaN where the frame cannot project the point
  double distance_m;  // along the geodesics from the first vertex
  double height;      // NaN where there is none
  ProfileSampleKind kind;
};

// Fails like Profile() (InvalidArgument for a bad request, ResourceExhausted
// past max_samples), and with InvalidArgument for a lat outside [-90, 90].
Result<std::vector<GeoProfileSample>> GeodesicProfile(const Surface& surface, const GeoFrame& frame,
                                                      const GeoProfileRequest& request);

}  // namespace terrain
