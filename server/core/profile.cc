#include "core/profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace terrain {
namespace {

struct Sample {
  double distance;
  double x, z;
  ProfileSampleKind kind;
};

// The part [*u_lo, *u_hi] of the segment from (c0, d0) by (dc, dd) in cell
// space that lies on the grid, 0 <= c <= max_c and 0 <= d <= max_d within
// Height's tolerance (cell edges exist only there). False when no part does.
bool ClipToGrid(double c0, double d0, double dc, double dd, double max_c, double max_d, double* u_lo, double* u_hi) {
  constexpr double kSlack = Surface::kBoundsEpsilonCells;
  *u_lo = 0;
  *u_hi = 1;
  auto clip = [&](double p0, double dp, double max) {
    if (dp == 0) return p0 >= -kSlack && p0 <= max + kSlack;
    double enter = (-kSlack - p0) / dp, leave = (max + kSlack - p0) / dp;
    if (enter > leave) std::swap(enter, leave);
    *u_lo = std::max(*u_lo, enter);
    *u_hi = std::min(*u_hi, leave);
    return *u_lo <= *u_hi;
  };
  return clip(c0, dc, max_c) && clip(d0, dd, max_d);
}

// Parameters u in (0, 1) where the segment from (c0, d0) by (dc, dd) in cell
// space crosses an integer value of a*c + b*d (a, b in {-1, 0, 1}), looked
// for on its part [u_lo, u_hi] on the grid of max_c x max_d cells. False,
// emitting nothing, when there would be more than `limit`.
template <typename Emit>
bool Crossings(double c0, double d0, double dc, double dd, double a, double b, double u_lo, double u_hi,
               double max_c, double max_d, size_t limit, Emit&& emit) {
  const double v0 = a * c0 + b * d0, dv = a * dc + b * dd;
  if (dv == 0) return true;
  // The values on the clipped part, widened a little (recomputed from a far
  // origin they carry its rounding), then held to those the grid has: so
  // every count below is of small integers, exact in doubles.
  const double v_lo = a * (c0 + u_lo * dc) + b * (d0 + u_lo * dd), v_hi = a * (c0 + u_hi * dc) + b * (d0 + u_hi * dd);
  constexpr double kWiden = 1e-6;
  const double grid_lo = std::min(0.0, a * max_c) + std::min(0.0, b * max_d);
  const double grid_hi = std::max(0.0, a * max_c) + std::max(0.0, b * max_d);
  const double lo = std::max(grid_lo, std::ceil(std::min(v_lo, v_hi) - kWiden));
  const double hi = std::min(grid_hi, std::floor(std::max(v_lo, v_hi) + kWiden));
  if (hi < lo) return true;  // no line on this part
  if (!(hi - lo + 1 <= double(limit))) return false;
  // Strictly inside the segment: its endpoints are vertices.
  for (double k = lo; k <= hi; k += 1) {
    const double u = (k - v0) / dv;
    if (u > 0 && u < 1) emit(u);
  }
  return true;
}

// A sample count that may exceed any integer type, printed without a
// float-to-integer conversion.
std::string FormatCount(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", n);
  return buf;
}

}  // namespace

Result<ProfileSpacing> PlanProfileSpacing(double total, bool by_spacing, double spacing, int64_t samples,
                                          size_t vertices, size_t max_samples) {
  ProfileSpacing plan;
  plan.step = by_spacing ? spacing : total / double(samples - 1);
  plan.count = plan.step > 0 ? std::floor(total / plan.step) + 1 : 1;
  if (plan.count > double(max_samples) || double(vertices) > double(max_samples)) {
    // The spaced samples or the vertices alone: a vertex on a spaced sample merges with it.
    return ResourceExhausted("the profile would have at least " + FormatCount(std::max(plan.count, double(vertices))) +
                             " samples, more than the limit of " + std::to_string(max_samples) +
                             "; use a larger spacing or fewer samples");
  }
  return plan;
}

Result<std::vector<ProfileSample>> Profile(const Surface& surface, const ProfileRequest& r) {
  if (r.path.size() < 2) return InvalidArgument("a profile path needs at least 2 points");
  for (const Point2& p : r.path) {
    if (!std::isfinite(p.x) || !std::isfinite(p.z)) return InvalidArgument("path coordinates must be finite numbers");
  }
  const bool by_spacing = r.spacing > 0 && std::isfinite(r.spacing);
  const bool by_count = r.samples > 1;
  if (by_spacing == by_count) {
    return InvalidArgument("give either spacing (a finite number > 0) or samples (a whole number >= 2)");
  }
  std::vector<double> starts(r.path.size());  // distance at each vertex
  for (size_t i = 1; i < r.path.size(); ++i) {
    starts[i] = starts[i - 1] + std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].z - r.path[i - 1].z);
  }
  const double total = starts.back();
  if (!std::isfinite(total)) return InvalidArgument("the path is too long to measure");
  // The exact limit applies to the merged answer below.
  const Result<ProfileSpacing> plan =
      PlanProfileSpacing(total, by_spacing, r.spacing, r.samples, r.path.size(), r.max_samples);
  if (!plan.ok()) return plan.status();
  const double step = plan->step, spaced = plan->count;

  std::vector<Sample> samples;
  samples.reserve(size_t(spaced) + r.path.size());
  const GridFrame& f = surface.spec().frame;
  size_t segment = 0;
  auto at_distance = [&](double s, ProfileSampleKind kind) {
    while (segment + 2 < r.path.size() && s > starts[segment + 1]) ++segment;
    const double len = starts[segment + 1] - starts[segment];
    const double u = len > 0 ? std::clamp((s - starts[segment]) / len, 0.0, 1.0) : 0.0;
    const Point2 a = r.path[segment], b = r.path[segment + 1];
    samples.push_back({s, a.x + u * (b.x - a.x), a.z + u * (b.z - a.z), kind});
  };
  for (int64_t k = 0; double(k) < spaced; ++k) {
    const double s = by_count && k == r.samples - 1 ? total : double(k) * step;
    if (s <= total) at_distance(s, ProfileSampleKind::kSpaced);
  }
  for (size_t i = 0; i < r.path.size(); ++i) samples.push_back({starts[i], r.path[i].x, r.path[i].z, ProfileSampleKind::kVertex});

  if (r.exact) {
    for (size_t i = 0; i + 1 < r.path.size(); ++i) {
      const Point2 a = r.path[i], b = r.path[i + 1];
      const double c0 = (a.x - f.origin_x) / f.spacing_x, d0 = (f.origin_z - a.z) / f.spacing_z;
      const double dc = (b.x - a.x) / f.spacing_x, dd = -(b.z - a.z) / f.spacing_z;
      const double len = starts[i + 1] - starts[i];
      auto emit = [&](double u) {
        samples.push_back({starts[i] + u * len, a.x + u * (b.x - a.x), a.z + u * (b.z - a.z), ProfileSampleKind::kCellEdge});
      };
      double u_lo, u_hi;
      if (!ClipToGrid(c0, d0, dc, dd, double(surface.cols() - 1), double(surface.rows() - 1), &u_lo, &u_hi)) continue;
      // Each family may add what the limit leaves, so a request past it
      // fails before it fills memory.
      auto crossings = [&](double a, double b) {
        const size_t left = r.max_samples > samples.size() ? r.max_samples - samples.size() : 0;
        return Crossings(c0, d0, dc, dd, a, b, u_lo, u_hi, double(surface.cols() - 1), double(surface.rows() - 1),
                         left, emit);
      };
      // Column lines, row lines, then the diagonals: B-C lies on
      // c + d = col + row + 1, A-D on c - d = col - row; a diagonal crossing
      // is kept only in a cell split that way.
      bool bounded = crossings(1, 0) && crossings(0, 1);
      const size_t first_diagonal = samples.size();
      bounded = bounded && crossings(1, 1) && crossings(1, -1);
      if (!bounded) {
        return ResourceExhausted("the exact profile crosses more than " + std::to_string(r.max_samples) +
                               " cell edges; shorten the path");
      }
      size_t keep = first_diagonal;
      for (size_t j = first_diagonal; j < samples.size(); ++j) {
        const double c = (samples[j].x - f.origin_x) / f.spacing_x, d = (f.origin_z - samples[j].z) / f.spacing_z;
        const int64_t col = int64_t(std::floor(c)), row = int64_t(std::floor(d));
        if (col < 0 || row < 0 || col >= surface.cols() - 1 || row >= surface.rows() - 1) continue;
        const double s = c - double(col), t = d - double(row);
        const bool on_bc = std::fabs(s + t - 1.0) < 1e-9, on_ad = std::fabs(s - t) < 1e-9;
        const bool bc = surface.CellUsesBCDiagonal(row, col);
        if ((bc && on_bc) || (!bc && on_ad)) samples[keep++] = samples[j];
      }
      samples.resize(keep);
    }
  }

  std::stable_sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.distance < b.distance; });
  std::vector<ProfileSample> out;
  out.reserve(samples.size());
  for (const Sample& s : samples) {
    // Coincident within rounding of distances and coordinates this large
    // (not of the whole path's length: a short first segment of a long path
    // is not rounding; a crossing's position carries its coordinates').
    const double scale = std::max({1.0, s.distance, std::fabs(s.x), std::fabs(s.z)});
    if (!out.empty() && std::fabs(out.back().distance - s.distance) <= 1e-12 * scale) {
      // Merge coincident samples; a vertex outranks the others.
      if (s.kind == ProfileSampleKind::kVertex) {
        out.back().kind = s.kind;
        out.back().x = s.x;
        out.back().z = s.z;
      }
      continue;
    }
    out.push_back({s.x, s.z, s.distance, 0, s.kind});
  }
  if (out.size() > r.max_samples) {
    return ResourceExhausted("the profile has " + std::to_string(out.size()) + " samples, more than the limit of " +
                             std::to_string(r.max_samples) + "; use a larger spacing or fewer samples");
  }
  // Batches of the batch kernel (the vector one where it runs), not a query
  // a sample; chunks on the stack, so no buffer the size of the answer.
  constexpr size_t kChunk = 512;
  Point2 points[kChunk];
  double heights[kChunk];
  for (size_t base = 0; base < out.size(); base += kChunk) {
    const size_t n = std::min(kChunk, out.size() - base);
    for (size_t i = 0; i < n; ++i) points[i] = {out[base + i].x, out[base + i].z};
    surface.Heights({points, n}, {heights, n});
    for (size_t i = 0; i < n; ++i) out[base + i].height = heights[i];
  }
  return out;
}

}  // namespace terrain
