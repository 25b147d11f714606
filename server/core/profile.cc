#include "core/profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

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

// The distance along the path at each of its vertices (0 at the first; not
// finite for a path too long to measure).
std::vector<double> CumulativeDistances(std::span<const Point2> path) {
  std::vector<double> starts(path.size());
  for (size_t i = 1; i < path.size(); ++i) {
    starts[i] = starts[i - 1] + std::hypot(path[i].x - path[i - 1].x, path[i].z - path[i - 1].z);
  }
  return starts;
}

// Appends the evenly spaced samples `plan` gives over the path, whose vertex
// distances are `starts`: one every plan.step, the last of a count of
// `samples` (when `by_count`) exactly at the path's end.
void AppendSpacedSamples(std::span<const Point2> path, std::span<const double> starts, const ProfileSpacing& plan,
                         bool by_count, int64_t samples, std::vector<Sample>* out) {
  const double total = starts.back();
  size_t segment = 0;
  auto at_distance = [&](double s) {
    while (segment + 2 < path.size() && s > starts[segment + 1]) ++segment;
    const double len = starts[segment + 1] - starts[segment];
    const double u = len > 0 ? std::clamp((s - starts[segment]) / len, 0.0, 1.0) : 0.0;
    const Point2 a = path[segment], b = path[segment + 1];
    out->push_back({s, a.x + u * (b.x - a.x), a.z + u * (b.z - a.z), ProfileSampleKind::kSpaced});
  };
  for (int64_t k = 0; double(k) < plan.count; ++k) {
    const double s = by_count && k == samples - 1 ? total : double(k) * plan.step;
    if (s <= total) at_distance(s);
  }
}

// Of the diagonal crossings in samples[first..], keeps (in order) only those
// on the diagonal their cell is split by: B-C (s + t = 1) or A-D (s = t).
void KeepSplittingDiagonals(const Surface& surface, size_t first, std::vector<Sample>* samples) {
  const GridFrame& f = surface.spec().frame;
  constexpr double kOnDiagonal = Surface::kBoundsEpsilonCells;
  size_t keep = first;
  for (size_t j = first; j < samples->size(); ++j) {
    const Sample& sample = (*samples)[j];
    const double c = (sample.x - f.origin_x) / f.spacing_x, d = (f.origin_z - sample.z) / f.spacing_z;
    const int64_t col = int64_t(std::floor(c)), row = int64_t(std::floor(d));
    if (col < 0 || row < 0 || col >= surface.cols() - 1 || row >= surface.rows() - 1) continue;
    const double s = c - double(col), t = d - double(row);
    const bool on_bc = std::fabs(s + t - 1.0) <= kOnDiagonal, on_ad = std::fabs(s - t) <= kOnDiagonal;
    const bool bc = surface.CellUsesBCDiagonal(row, col);
    if ((bc && on_bc) || (!bc && on_ad)) (*samples)[keep++] = sample;
  }
  samples->resize(keep);
}

// Appends, for each segment, the points strictly inside it where it crosses a
// cell edge or the diagonal its cell is split by (of the segment's part on
// the grid). ResourceExhausted once the samples would pass `max_samples`.
Status AppendCellEdgeCrossings(const Surface& surface, std::span<const Point2> path, std::span<const double> starts,
                               size_t max_samples, std::vector<Sample>* samples) {
  const GridFrame& f = surface.spec().frame;
  const double max_c = double(surface.cols() - 1), max_d = double(surface.rows() - 1);
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Point2 a = path[i], b = path[i + 1];
    const double c0 = (a.x - f.origin_x) / f.spacing_x, d0 = (f.origin_z - a.z) / f.spacing_z;
    const double dc = (b.x - a.x) / f.spacing_x, dd = -(b.z - a.z) / f.spacing_z;
    const double len = starts[i + 1] - starts[i];
    auto emit = [&](double u) {
      samples->push_back(
          {starts[i] + u * len, a.x + u * (b.x - a.x), a.z + u * (b.z - a.z), ProfileSampleKind::kCellEdge});
    };
    double u_lo, u_hi;
    if (!ClipToGrid(c0, d0, dc, dd, max_c, max_d, &u_lo, &u_hi)) continue;
    // Each family may add what the limit leaves, so a request past it
    // fails before it fills memory.
    auto crossings = [&](double a, double b) {
      const size_t left = max_samples > samples->size() ? max_samples - samples->size() : 0;
      return Crossings(c0, d0, dc, dd, a, b, u_lo, u_hi, max_c, max_d, left, emit);
    };
    // Column lines, row lines, then the diagonals: B-C lies on
    // c + d = col + row + 1, A-D on c - d = col - row; a diagonal crossing
    // is kept only in a cell split that way.
    bool bounded = crossings(1, 0) && crossings(0, 1);
    const size_t first_diagonal = samples->size();
    bounded = bounded && crossings(1, 1) && crossings(1, -1);
    if (!bounded) {
      return ResourceExhausted("the exact profile crosses more than " + std::to_string(max_samples) +
                               " cell edges; shorten the path");
    }
    KeepSplittingDiagonals(surface, first_diagonal, samples);
  }
  return Status::Ok();
}

// The samples in order of distance, coincident ones merged into one (a
// vertex outranks the others); heights are left 0.
std::vector<ProfileSample> MergeCoincident(std::vector<Sample> samples) {
  std::stable_sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.distance < b.distance; });
  std::vector<ProfileSample> out;
  out.reserve(samples.size());
  for (const Sample& s : samples) {
    // Coincident within rounding of distances and coordinates this large
    // (not of the whole path's length: a short first segment of a long path
    // is not rounding; a crossing's position carries its coordinates').
    const double scale = std::max({1.0, s.distance, std::fabs(s.x), std::fabs(s.z)});
    if (!out.empty() && std::fabs(out.back().distance - s.distance) <= 1e-12 * scale) {
      if (s.kind == ProfileSampleKind::kVertex) {
        out.back().kind = s.kind;
        out.back().x = s.x;
        out.back().z = s.z;
      }
      continue;
    }
    out.push_back({s.x, s.z, s.distance, 0, s.kind});
  }
  return out;
}

// Fills in every sample's height: batches of the batch kernel (the vector one
// where it runs), not a query a sample; chunks on the stack, so no buffer the
// size of the answer.
void FillHeights(const Surface& surface, std::vector<ProfileSample>* out) {
  constexpr size_t kChunk = 512;
  Point2 points[kChunk];
  double heights[kChunk];
  for (size_t base = 0; base < out->size(); base += kChunk) {
    const size_t n = std::min(kChunk, out->size() - base);
    for (size_t i = 0; i < n; ++i) points[i] = {(*out)[base + i].x, (*out)[base + i].z};
    surface.Heights({points, n}, {heights, n});
    for (size_t i = 0; i < n; ++i) (*out)[base + i].height = heights[i];
  }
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
  const Result<bool> by_spacing = ValidateProfileRequest(
      r.path, [](const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.z); },
      "path coordinates must be finite numbers", r.spacing, r.samples,
      "give either spacing (a finite number > 0) or samples (a whole number >= 2)");
  if (!by_spacing.ok()) return by_spacing.status();
  const std::vector<double> starts = CumulativeDistances(r.path);
  const double total = starts.back();
  if (!std::isfinite(total)) return InvalidArgument("the path is too long to measure");
  // The exact limit applies to the merged answer below.
  const Result<ProfileSpacing> plan =
      PlanProfileSpacing(total, *by_spacing, r.spacing, r.samples, r.path.size(), r.max_samples);
  if (!plan.ok()) return plan.status();

  std::vector<Sample> candidates;  // every sample before merging
  candidates.reserve(size_t(plan->count) + r.path.size());
  AppendSpacedSamples(r.path, starts, *plan, !*by_spacing, r.samples, &candidates);
  for (size_t i = 0; i < r.path.size(); ++i) {
    candidates.push_back({starts[i], r.path[i].x, r.path[i].z, ProfileSampleKind::kVertex});
  }
  if (r.exact) {
    TERRAIN_RETURN_IF_ERROR(AppendCellEdgeCrossings(surface, r.path, starts, r.max_samples, &candidates));
  }

  std::vector<ProfileSample> out = MergeCoincident(std::move(candidates));
  if (out.size() > r.max_samples) {
    return ResourceExhausted("the profile has " + std::to_string(out.size()) + " samples, more than the limit of " +
                             std::to_string(r.max_samples) + "; use a larger spacing or fewer samples");
  }
  FillHeights(surface, &out);
  return out;
}

}  // namespace terrain
