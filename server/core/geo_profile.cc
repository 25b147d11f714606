#include "core/geo_profile.h"

#include <cmath>
#include <limits>
#include <string>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>

namespace terrain {

Result<std::vector<GeoProfileSample>> GeodesicProfile(const Surface& surface, const GeoFrame& frame,
                                                      const GeoProfileRequest& r) {
  const Result<bool> valid = ValidateProfileRequest(
      r.path,
      [](const LatLon& p) {
        return std::isfinite(p.lat_deg) && std::isfinite(p.lon_deg) && !(std::fabs(p.lat_deg) > 90);
      },
      "path points need a lat in [-90, 90] and a finite lon", r.spacing_m, r.samples,
      "give either spacing (metres, > 0) or samples (a whole number >= 2)");
  if (!valid.ok()) return valid.status();
  const bool by_spacing = *valid, by_count = !by_spacing;
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  std::vector<GeographicLib::GeodesicLine> legs;
  std::vector<double> starts(r.path.size(), 0.0);
  legs.reserve(r.path.size() - 1);
  for (size_t i = 0; i + 1 < r.path.size(); ++i) {
    legs.push_back(wgs84.InverseLine(r.path[i].lat_deg, r.path[i].lon_deg, r.path[i + 1].lat_deg, r.path[i + 1].lon_deg));
    starts[i + 1] = starts[i] + legs.back().Distance();
  }
  const double total = starts.back();
  const Result<ProfileSpacing> plan =
      PlanProfileSpacing(total, by_spacing, r.spacing_m, r.samples, r.path.size(), r.max_samples);
  if (!plan.ok()) return plan.status();
  const double step = plan->step, spaced = plan->count;

  std::vector<GeoProfileSample> out;
  out.reserve(size_t(spaced) + r.path.size());
  auto emit = [&](double lat, double lon, double distance, ProfileSampleKind kind) {
    if (!out.empty() && out.back().distance_m == distance) return;  // a zero-length leg
    double x = std::numeric_limits<double>::quiet_NaN(), z = x, h = x;
    if (frame.ToLocal(lat, lon, &x, &z)) h = surface.Height(x, z).height;
    out.push_back({lat, lon, x, z, distance, h, kind});
  };
  // Walk the legs in order, emitting each vertex and the spaced samples
  // strictly inside the leg, so the answer is ordered by distance.
  int64_t k = 0;
  auto spaced_at = [&](int64_t i) { return by_count && i == r.samples - 1 ? total : double(i) * step; };
  const double merge = 1e-9 * std::max(1.0, total);
  for (size_t i = 0; i < legs.size(); ++i) {
    emit(r.path[i].lat_deg, r.path[i].lon_deg, starts[i], ProfileSampleKind::kVertex);
    while (double(k) < spaced && spaced_at(k) <= starts[i] + merge) ++k;
    while (double(k) < spaced && spaced_at(k) < starts[i + 1] - merge) {
      double lat, lon;
      const double s = spaced_at(k);
      legs[i].Position(s - starts[i], lat, lon);
      emit(lat, lon, s, ProfileSampleKind::kSpaced);
      ++k;
    }
  }
  emit(r.path.back().lat_deg, r.path.back().lon_deg, total, ProfileSampleKind::kVertex);
  if (out.size() > r.max_samples) {
    return ResourceExhausted("the profile has " + std::to_string(out.size()) + " samples, more than the limit of " +
                             std::to_string(r.max_samples) + "; use a larger spacing or fewer samples");
  }
  return out;
}

}  // namespace terrain
