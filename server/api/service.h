// Service: the API of ../shared/spec/API.md sections 3-4 over plain
// request/response structs: route matching, 404/405, parsing and validation,
// the core's queries, serialization, metrics and the access log.
//
// Handlers parse -> call the core -> serialize; errors become responses only
// through errors.h's table. Thread safety: Handle() may be called from any
// number of threads at once; the terrains are immutable and the metrics are
// atomics, so the read path takes no lock (the access log's stdio write is
// the one exception, and it can be switched off).
#pragma once

#include <atomic>
#include <cstdio>
#include <functional>
#include <mutex>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "api/api_types.h"
#include "api/errors.h"
#include "api/metrics.h"
#include "core/terrain.h"

namespace terrain::api {

struct ServiceConfig {
  size_t max_points = 1'000'000;            // --max-points: per request
  size_t max_body_bytes = 64u << 20;        // --max-body-mb, in bytes
  std::FILE* access_log = nullptr;          // one line per request; nullptr = off
  // --admin-token: when set, POST /admin/reload needs "Authorization: Bearer
  // TOKEN" from any address; when empty it is taken from loopback only.
  std::string admin_token;
};

// Loads the configured terrains afresh, for a reload.
using TerrainLoader = std::function<Result<std::vector<std::shared_ptr<const Terrain>>>()>;

// A route the service answers: its method and path template.
struct RouteSpec {
  std::string_view method;
  std::string_view path;  // as in the OpenAPI document, e.g. /v1/terrains/{name}/height
};

class Service {
 public:
  Service(std::vector<std::shared_ptr<const Terrain>> terrains, ServiceConfig config);

  // Answers one request. Never throws; bad input is a 4xx answer, never 500.
  ApiResponse Handle(const ApiRequest& request);

  // Re-reads the terrains with the loader and swaps them in atomically:
  // requests in flight finish on the old set, new requests see the new one.
  // On failure the old set keeps serving and the Status says why. Safe from
  // any thread; reloads are serialised.
  Status Reload();
  void SetLoader(TerrainLoader loader);

  // Counts (and logs) an answer the HTTP library produced on its own before
  // any route ran, such as 413 from the body limit.
  void RecordLibraryAnswer(std::string_view method, std::string_view path, int status);

  // Adds the transport's counters (connections) to /metrics. Call before
  // serving: it is read without a lock.
  void SetTransportMetrics(std::function<std::string()> render) { transport_metrics_ = std::move(render); }

  // Every route Handle() answers, for the OpenAPI check and the docs.
  static std::span<const RouteSpec> Routes();

  const ServiceConfig& config() const { return config_; }
  const Metrics& metrics() const { return metrics_; }

 private:
  struct Entry {
    std::shared_ptr<const Terrain> terrain;
    std::string metadata_json;  // built once: terrains are immutable
  };
  // One immutable set of terrains; a reload builds a new one.
  struct Catalog {
    std::map<std::string, Entry, std::less<>> terrains;
    std::string listing_json;
    std::vector<const Terrain*> geo_terrains;  // geo-referenced, in command-line order
    const Entry* Find(std::string_view name) const;
  };
  static std::shared_ptr<const Catalog> BuildCatalog(const std::vector<std::shared_ptr<const Terrain>>& terrains);
  // The current catalog, for this request. Lock-free on the read path: each
  // thread keeps its own reference and refreshes it (under the mutex) only
  // when a reload has bumped the generation.
  const Catalog& Snapshot() const;

  ApiResponse Dispatch(const Catalog& catalog, size_t route, std::string_view name, const ApiRequest& request);
  ApiResponse HandleHeight(const Entry& entry, const ApiRequest& request);
  ApiResponse HandleHeights(const Entry& entry, const ApiRequest& request);
  // True while `request` is the only batch being handled and the transport
  // serves no other request: then its parsing and printing use every core.
  bool HasTheCoresToItself(const ApiRequest& request) const;
  ApiResponse HandleMetrics(const Catalog& catalog) const;
  ApiResponse HandleReload(const ApiRequest& request);
  void Log(std::string_view method, std::string_view path, int status, size_t points, uint64_t micros);

  ServiceConfig config_;
  const uint64_t instance_id_;  // tells thread-local snapshots of different Services apart
  mutable std::mutex catalog_mutex_;
  std::shared_ptr<const Catalog> catalog_;  // guarded by catalog_mutex_
  std::atomic<uint64_t> generation_{0};
  std::mutex reload_mutex_;
  TerrainLoader loader_;  // guarded by reload_mutex_
  Metrics metrics_;
  std::function<std::string()> transport_metrics_;
  // Batch height requests being handled now (see HasTheCoresToItself).
  std::atomic<int> batches_in_flight_{0};
};

}  // namespace terrain::api
