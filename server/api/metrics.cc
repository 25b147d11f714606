#include "api/metrics.h"

#include <cstdio>

namespace terrain::api {

Metrics::Metrics(std::vector<std::string> routes)
    : routes_(std::move(routes)), counters_(kShards * (routes_.size() + 1)), per_shard_(routes_.size() + 1) {}

namespace {
// This thread's shard: threads are dealt shards round-robin as they first record.
size_t ThreadShard(size_t shards) {
  static std::atomic<size_t> next{0};
  thread_local const size_t shard = next.fetch_add(1, std::memory_order_relaxed);
  return shard % shards;
}
}  // namespace

Metrics::Totals Metrics::Sum(size_t route) const {
  Totals t;
  for (size_t shard = 0; shard < kShards; ++shard) {
    const RouteCounters& c = counters_[shard * per_shard_ + route];
    for (size_t i = 0; i < kStatusSlots; ++i) t.by_status[i] += c.by_status[i].load(std::memory_order_relaxed);
    for (size_t i = 0; i < t.latency_buckets.size(); ++i) {
      t.latency_buckets[i] += c.latency_buckets[i].load(std::memory_order_relaxed);
    }
    t.latency_micros_sum += c.latency_micros_sum.load(std::memory_order_relaxed);
    t.points += c.points.load(std::memory_order_relaxed);
  }
  return t;
}

void Metrics::Record(size_t route, int status, uint64_t points, uint64_t micros) {
  RouteCounters& c =
      counters_[ThreadShard(kShards) * per_shard_ + (route < routes_.size() ? route : routes_.size())];
  size_t slot = kStatuses.size();
  for (size_t i = 0; i < kStatuses.size(); ++i) {
    if (kStatuses[i] == status) { slot = i; break; }
  }
  // Relaxed: counters are independent tallies, read only for reporting.
  c.by_status[slot].fetch_add(1, std::memory_order_relaxed);
  const double seconds = double(micros) * 1e-6;
  size_t bucket = kBucketsSeconds.size();
  for (size_t i = 0; i < kBucketsSeconds.size(); ++i) {
    if (seconds <= kBucketsSeconds[i]) { bucket = i; break; }
  }
  c.latency_buckets[bucket].fetch_add(1, std::memory_order_relaxed);
  c.latency_micros_sum.fetch_add(micros, std::memory_order_relaxed);
  c.points.fetch_add(points, std::memory_order_relaxed);
}

uint64_t Metrics::total_requests() const {
  uint64_t total = 0;
  for (const auto& c : counters_) {
    for (const auto& n : c.by_status) total += n.load(std::memory_order_relaxed);
  }
  return total;
}

std::string Metrics::Render(std::string_view extra) const {
  std::string out;
  char line[512];
  auto label = [&](size_t r) -> const std::string& {
    static const std::string kUnmatched = "unmatched";
    return r < routes_.size() ? routes_[r] : kUnmatched;
  };

  out += "# HELP terrain_http_requests_total HTTP requests answered, by route template and status.\n";
  out += "# TYPE terrain_http_requests_total counter\n";
  // Routes that share a template (GET and POST of one path) are one series:
  // Prometheus refuses a scrape that repeats a label set.
  std::vector<const std::string*> names;
  std::vector<Totals> totals;
  for (size_t r = 0; r < per_shard_; ++r) {
    const Totals t = Sum(r);
    size_t i = 0;
    while (i < names.size() && *names[i] != label(r)) ++i;
    if (i == names.size()) {
      names.push_back(&label(r));
      totals.push_back(t);
      continue;
    }
    Totals& into = totals[i];
    for (size_t k = 0; k < kStatusSlots; ++k) into.by_status[k] += t.by_status[k];
    for (size_t k = 0; k < into.latency_buckets.size(); ++k) into.latency_buckets[k] += t.latency_buckets[k];
    into.latency_micros_sum += t.latency_micros_sum;
    into.points += t.points;
  }
  auto label_of = [&](size_t r) { return names[r]->c_str(); };
  for (size_t r = 0; r < totals.size(); ++r) {
    for (size_t s = 0; s < kStatusSlots; ++s) {
      const uint64_t n = totals[r].by_status[s];
      if (n == 0) continue;
      const std::string status = s < kStatuses.size() ? std::to_string(kStatuses[s]) : "other";
      std::snprintf(line, sizeof line, "terrain_http_requests_total{route=\"%s\",status=\"%s\"} %llu\n",
                    label_of(r), status.c_str(), static_cast<unsigned long long>(n));
      out += line;
    }
  }

  out += "# HELP terrain_http_request_duration_seconds Time from routing to the answer being built.\n";
  out += "# TYPE terrain_http_request_duration_seconds histogram\n";
  for (size_t r = 0; r < totals.size(); ++r) {
    const Totals& c = totals[r];
    uint64_t cumulative = 0;
    for (size_t b = 0; b <= kBucketsSeconds.size(); ++b) cumulative += c.latency_buckets[b];
    if (cumulative == 0) continue;
    uint64_t running = 0;
    for (size_t b = 0; b <= kBucketsSeconds.size(); ++b) {
      running += c.latency_buckets[b];
      char le[32];
      if (b < kBucketsSeconds.size()) {
        std::snprintf(le, sizeof le, "%g", kBucketsSeconds[b]);
      } else {
        std::snprintf(le, sizeof le, "+Inf");
      }
      std::snprintf(line, sizeof line, "terrain_http_request_duration_seconds_bucket{route=\"%s\",le=\"%s\"} %llu\n",
                    label_of(r), le, static_cast<unsigned long long>(running));
      out += line;
    }
    std::snprintf(line, sizeof line,
                  "terrain_http_request_duration_seconds_sum{route=\"%s\"} %.6f\n"
                  "terrain_http_request_duration_seconds_count{route=\"%s\"} %llu\n",
                  label_of(r), double(c.latency_micros_sum) * 1e-6,
                  label_of(r), static_cast<unsigned long long>(running));
    out += line;
  }

  out += "# HELP terrain_points_served_total Points answered (heights computed), by route.\n";
  out += "# TYPE terrain_points_served_total counter\n";
  for (size_t r = 0; r < totals.size(); ++r) {
    const uint64_t n = totals[r].points;
    if (n == 0) continue;
    std::snprintf(line, sizeof line, "terrain_points_served_total{route=\"%s\"} %llu\n", label_of(r),
                  static_cast<unsigned long long>(n));
    out += line;
  }
  out += extra;
  return out;
}

}  // namespace terrain::api
