#include "api/service.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <malloc.h>
#include <span>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "api/compat_handlers.h"
#include "api/geometry_handlers.h"
#include "api/json_number.h"
#include "api/openapi.h"
#include "api/parallel.h"
#include "api/points_parser.h"
#include "api/preview_handlers.h"
#include "api/static_files.h"
#include "core/geo_frame.h"

namespace terrain::api {
namespace {

enum Route : size_t {
  kHealthz, kReadyz, kMetrics, kOpenApi, kTerrains, kTerrain, kHeight, kHeights, kPlace, kProfile, kRaycast,
  kOpenTopoDataGet, kOpenTopoDataPost, kOpenElevationGet, kOpenElevationPost, kAdminReload,
  kMesh, kHillshade, kViewerIndex, kViewerScript, kViewerStyle, kRouteCount
};

// Every (method, path) the service answers. Routes sharing a path are
// adjacent, so the one matched by path can be swapped for its sibling with
// the request's method.
constexpr RouteSpec kRoutes[kRouteCount] = {
    {"GET", "/healthz"},
    {"GET", "/readyz"},
    {"GET", "/metrics"},
    {"GET", "/openapi.json"},
    {"GET", "/v1/terrains"},
    {"GET", "/v1/terrains/{name}"},
    {"GET", "/v1/terrains/{name}/height"},
    {"POST", "/v1/terrains/{name}/heights"},
    {"POST", "/v1/terrains/{name}/place"},
    {"POST", "/v1/terrains/{name}/profile"},
    {"POST", "/v1/terrains/{name}/raycast"},
    {"GET", "/v1/{terrain}"},
    {"POST", "/v1/{terrain}"},
    {"GET", "/api/v1/lookup"},
    {"POST", "/api/v1/lookup"},
    {"POST", "/admin/reload"},
    {"GET", "/v1/terrains/{name}/mesh"},
    {"GET", "/v1/terrains/{name}/hillshade.png"},
    {"GET", "/"},
    {"GET", "/viewer/viewer.js"},
    {"GET", "/viewer/viewer.css"},
};

constexpr size_t kNoRoute = kRouteCount;

// Matches a decoded path to the first route of that path; `name` gets the
// {name} (or {terrain}) segment.
size_t MatchPath(std::string_view path, std::string_view* name) {
  for (size_t r : {kHealthz, kReadyz, kMetrics, kOpenApi, kTerrains, kOpenElevationGet, kAdminReload, kViewerIndex,
                   kViewerScript, kViewerStyle}) {
    if (path == kRoutes[r].path) return r;
  }
  constexpr std::string_view kV1 = "/v1/";
  if (!path.starts_with(kV1)) return kNoRoute;
  const std::string_view after_v1 = path.substr(kV1.size());
  if (after_v1.find('/') == std::string_view::npos) {
    // /v1/{terrain}: the Open Topo Data form (/v1/terrains is the listing).
    *name = after_v1;
    return name->empty() ? kNoRoute : kOpenTopoDataGet;
  }
  constexpr std::string_view kPrefix = "/v1/terrains/";
  if (!path.starts_with(kPrefix)) return kNoRoute;
  std::string_view rest = path.substr(kPrefix.size());
  const size_t slash = rest.find('/');
  *name = rest.substr(0, slash);
  if (name->empty()) return kNoRoute;
  if (slash == std::string_view::npos) return kTerrain;
  const std::string_view action = rest.substr(slash + 1);
  if (action == "height") return kHeight;
  if (action == "heights") return kHeights;
  if (action == "place") return kPlace;
  if (action == "profile") return kProfile;
  if (action == "raycast") return kRaycast;
  if (action == "mesh") return kMesh;
  if (action == "hillshade.png") return kHillshade;
  return kNoRoute;
}

// The route for this path and method: kNoRoute for an unknown path; for a
// known path with another method, the path's first route and *allowed false.
size_t MatchRoute(std::string_view path, std::string_view method, std::string_view* name, bool* allowed) {
  const size_t first = MatchPath(path, name);
  *allowed = false;
  if (first == kNoRoute) return kNoRoute;
  for (size_t r = first; r < kRouteCount && kRoutes[r].path == kRoutes[first].path; ++r) {
    if (kRoutes[r].method == method) {
      *allowed = true;
      return r;
    }
  }
  return first;
}

// The Allow header for a path: every method its routes take.
std::string AllowedMethods(size_t first) {
  std::string allow;
  for (size_t r = first; r < kRouteCount && kRoutes[r].path == kRoutes[first].path; ++r) {
    if (!allow.empty()) allow += ", ";
    allow += kRoutes[r].method;
    if (kRoutes[r].method == "GET") allow += ", HEAD";
  }
  return allow;
}

ApiResponse JsonResponse(std::string body, size_t points = 0) {
  ApiResponse r;
  r.body = std::move(body);
  r.points = points;
  return r;
}

nlohmann::json FiniteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string MetadataJson(const Terrain& t) {
  const Surface& s = t.surface;
  const SurfaceSpec& spec = s.spec();
  const Bounds b = s.bounds();
  nlohmann::json meta = {
      {"name", t.name},
      {"rows", s.rows()},
      {"cols", s.cols()},
      {"triangulation", TriangulationName(spec.triangulation)},
      {"bounds", {{"min_x", b.min_x}, {"max_x", b.max_x}, {"min_z", b.min_z}, {"max_z", b.max_z}}},
      {"height", {{"min", FiniteOrNull(s.min_height())}, {"max", FiniteOrNull(s.max_height())}}},
      {"sample_type", SampleTypeName(s.sample_type())},
  };
  if (spec.frame.spacing_x == spec.frame.spacing_z) {
    meta["cell_spacing"] = spec.frame.spacing_x;
  } else {
    meta["cell_spacing"] = {spec.frame.spacing_x, spec.frame.spacing_z};
  }
  nlohmann::json tiles = {{"rows", spec.layout.tile_rows}, {"cols", spec.layout.tile_cols},
                          {"size", std::max(spec.layout.tile_width, spec.layout.tile_height)}};
  if (spec.layout.tile_width != spec.layout.tile_height) {
    tiles["width"] = spec.layout.tile_width;
    tiles["height"] = spec.layout.tile_height;
  }
  meta["tiles"] = tiles;
  if (t.geo) {
    static constexpr const char* kGeoTypes[] = {"enu", "utm", "geographic"};
    nlohmann::json geo = {{"type", kGeoTypes[int(t.geo->type)]}};
    switch (t.geo->type) {
      case GeoSpec::Type::kEnu:
        geo["lat"] = t.geo->lat_deg;
        geo["lon"] = t.geo->lon_deg;
        geo["height"] = t.geo->height_m;
        break;
      case GeoSpec::Type::kUtm:
        geo["zone"] = t.geo->zone;
        geo["north"] = t.geo->north;
        break;
      case GeoSpec::Type::kGeographic: break;
    }
    if (t.frame) {
      // The terrain's rectangle in lat/lon: for enu and utm frames its edges
      // are curves in lat/lon, so the extremes are taken along the perimeter.
      double min_lat = 90, max_lat = -90, min_lon = 180, max_lon = -180;
      constexpr int kSteps = 64;
      bool any = false;
      for (int i = 0; i <= kSteps; ++i) {
        const double u = double(i) / kSteps;
        const double xs[4] = {b.min_x + u * (b.max_x - b.min_x), b.min_x + u * (b.max_x - b.min_x), b.min_x, b.max_x};
        const double zs[4] = {b.min_z, b.max_z, b.min_z + u * (b.max_z - b.min_z), b.min_z + u * (b.max_z - b.min_z)};
        for (int k = 0; k < 4; ++k) {
          double lat, lon;
          if (!t.frame->ToGeo(xs[k], zs[k], &lat, &lon)) continue;
          any = true;
          min_lat = std::min(min_lat, lat);
          max_lat = std::max(max_lat, lat);
          min_lon = std::min(min_lon, lon);
          max_lon = std::max(max_lon, lon);
        }
      }
      if (any) geo["bounds"] = {{"min_lat", min_lat}, {"max_lat", max_lat}, {"min_lon", min_lon}, {"max_lon", max_lon}};
    }
    meta["geo"] = geo;
  }
  return meta.dump();
}

// The one reading of x/z (and lat/lon) query parameters for point routes.
struct PointParams {
  std::optional<double> x, z, lat, lon;
};

std::optional<ApiError> ReadPointParams(const QueryParams* query, PointParams* out) {
  if (query == nullptr) return std::nullopt;
  for (const auto& [key, value] : *query) {
    std::optional<double>* slot = key == "x"     ? &out->x
                                  : key == "z"   ? &out->z
                                  : key == "lat" ? &out->lat
                                  : key == "lon" ? &out->lon
                                                 : nullptr;
    if (slot == nullptr) {
      return ApiError{ErrorCode::kInvalidParameter,
                      "unknown query parameter " + JsonQuote(key) + "; this route takes x and z (or lat and lon)"};
    }
    if (slot->has_value()) {
      return ApiError{ErrorCode::kInvalidParameter, key + " is given more than once"};
    }
    const std::optional<double> v = ParseJsonNumber(value);
    if (!v || !std::isfinite(*v)) {
      return ApiError{ErrorCode::kInvalidParameter,
                      key + " must be a finite number written as in JSON (e.g. -12.5 or 1e3), got " + JsonQuote(value)};
    }
    *slot = *v;
  }
  return std::nullopt;
}

// Thread-local scratch reused across requests, so a batch allocates nothing
// once a worker has warmed up; released when a huge request has grown it.
struct Scratch {
  std::vector<Point2> points;
  std::vector<double> heights;
  void Trim() {
    constexpr size_t kKeep = 1 << 20;
    if (points.capacity() > kKeep) std::vector<Point2>().swap(points);
    if (heights.capacity() > kKeep) std::vector<double>().swap(heights);
  }
};
thread_local Scratch tls_scratch;

}  // namespace

namespace {
std::atomic<uint64_t> next_service_id{1};
}  // namespace

Service::Service(std::vector<std::shared_ptr<const Terrain>> terrains, ServiceConfig config)
    : config_(std::move(config)),
      instance_id_(next_service_id.fetch_add(1)),
      catalog_(BuildCatalog(terrains)),
      metrics_([] {
        std::vector<std::string> labels;
        for (const RouteSpec& r : kRoutes) labels.emplace_back(r.path);
        return labels;
      }()) {}

std::shared_ptr<const Service::Catalog> Service::BuildCatalog(
    const std::vector<std::shared_ptr<const Terrain>>& terrains) {
  auto c = std::make_shared<Catalog>();
  c->listing_json = "{\"terrains\":[";
  for (const auto& t : terrains) {
    Entry e{t, MetadataJson(*t)};
    if (!c->terrains.empty()) c->listing_json += ',';
    c->listing_json += e.metadata_json;
    if (t->frame) c->geo_terrains.push_back(t.get());
    c->terrains.emplace(t->name, std::move(e));
  }
  c->listing_json += "]}";
  return c;
}

const Service::Catalog& Service::Snapshot() const {
  struct Cached {
    uint64_t service = 0, generation = 0;
    std::shared_ptr<const Catalog> catalog;
  };
  thread_local Cached cached;
  const uint64_t generation = generation_.load(std::memory_order_acquire);
  if (cached.service != instance_id_ || cached.generation != generation || !cached.catalog) {
    // Released after the lock: the last reference to an old catalog frees
    // its terrains, which must not stall every other thread's Snapshot.
    const std::shared_ptr<const Catalog> previous = std::move(cached.catalog);
    std::lock_guard<std::mutex> lock(catalog_mutex_);
    cached.catalog = catalog_;
    cached.generation = generation_.load(std::memory_order_relaxed);
    cached.service = instance_id_;
  }
  return *cached.catalog;
}

void Service::SetLoader(TerrainLoader loader) {
  std::lock_guard<std::mutex> lock(reload_mutex_);
  loader_ = std::move(loader);
}

Status Service::Reload() {
  std::lock_guard<std::mutex> reload_lock(reload_mutex_);
  if (!loader_) return FailedPrecondition("this server has no loader to reload terrains with");
  auto loaded = loader_();
  if (!loaded.ok()) return loaded.status();
  std::vector<std::string> names;
  for (const auto& t : *loaded) {
    for (const auto& n : names) {
      if (n == t->name) return InvalidArgument("two terrains are named '" + n + "'");
    }
    names.push_back(t->name);
  }
  std::shared_ptr<const Catalog> fresh = BuildCatalog(*loaded);
  {
    std::lock_guard<std::mutex> lock(catalog_mutex_);
    catalog_.swap(fresh);  // the old catalog, now in `fresh`, is released after the lock (see Snapshot)
    generation_.fetch_add(1, std::memory_order_release);
  }
  return Status::Ok();
}

std::span<const RouteSpec> Service::Routes() { return kRoutes; }

const Service::Entry* Service::Catalog::Find(std::string_view name) const {
  const auto it = terrains.find(name);
  return it == terrains.end() ? nullptr : &it->second;
}

ApiResponse Service::Handle(const ApiRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  std::string_view name;
  const std::string_view method = request.method == "HEAD" ? std::string_view("GET") : request.method;
  bool allowed = false;
  const size_t route = MatchRoute(request.path, method, &name, &allowed);
  ApiResponse response;
  try {
    if (route == kNoRoute) {
      response = ErrorResponse({ErrorCode::kNotFound, "no route " + std::string(request.method) + " " +
                                                          std::string(request.path) + "; see /openapi.json"});
    } else if (!allowed) {
      response.allow = AllowedMethods(route);
      const std::string allow = response.allow;
      response = ErrorResponse({ErrorCode::kMethodNotAllowed, std::string(kRoutes[route].path) + " takes " + allow +
                                                                  ", not " + std::string(request.method)});
      response.allow = allow;
    } else {
      // A lazy tile that failed to load makes any route's answer 503 (the
      // batch and compat routes say so themselves, in their own scopes; this
      // one covers the rest, such as mesh and hillshade).
      TileFailureScope tiles;
      response = Dispatch(Snapshot(), route, name, request);
      if (tiles.failed() && response.status < 500) {
        response = ErrorResponse(TileUnavailableError(tiles));
      }
    }
  } catch (const std::bad_alloc&) {
    response = ErrorResponse({ErrorCode::kInternal, "the server ran out of memory for this request; send fewer points"});
  } catch (const std::exception& e) {
    response = ErrorResponse({ErrorCode::kInternal, std::string("internal error: ") + e.what()});
  }
  const auto micros = uint64_t(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count());
  metrics_.Record(route, response.status, response.points, micros);
  Log(request.method, request.path, response.status, response.points, micros);
  return response;
}

void Service::RecordLibraryAnswer(std::string_view method, std::string_view path, int status) {
  std::string_view name;
  bool allowed;
  metrics_.Record(MatchRoute(path, method, &name, &allowed), status, 0, 0);
  Log(method, path, status, 0, 0);
}

void Service::Log(std::string_view method, std::string_view path, int status, size_t points, uint64_t micros) {
  if (config_.access_log == nullptr) return;
  // METHOD PATH STATUS points=N us=MICROSECONDS, one line: the method and
  // path escaped and capped (64 and 512 bytes), the numbers always whole.
  char line[768];
  size_t length = 0;
  AppendLogText(method.substr(0, 64), line, 64 * 4, &length);
  line[length++] = ' ';
  AppendLogText(path.substr(0, 512), line, 700, &length);  // the tail below takes at most 66 bytes
  const int tail = std::snprintf(line + length, sizeof line - length, " %d points=%zu us=%llu\n", status, points,
                                 static_cast<unsigned long long>(micros));
  length += size_t(std::clamp(tail, 0, int(sizeof line - length) - 1));
  // One fwrite per line: stdio's own lock keeps lines whole across threads.
  std::fwrite(line, 1, length, config_.access_log);
}

ApiResponse Service::Dispatch(const Catalog& catalog, size_t route, std::string_view name,
                              const ApiRequest& request) {
  switch (route) {
    case kHealthz: return JsonResponse("{\"status\":\"ok\"}");
    case kReadyz:
      // Terrains are loaded before the server listens (and a reload swaps a
      // complete new set in), so listening means ready.
      return JsonResponse("{\"status\":\"ready\",\"terrains\":" + std::to_string(catalog.terrains.size()) + "}");
    case kMetrics: return HandleMetrics(catalog);
    case kOpenApi: return JsonResponse(std::string(OpenApiDocument()));
    case kTerrains: return JsonResponse(catalog.listing_json);
    case kAdminReload: return HandleReload(request);
    case kViewerIndex: return HandleStaticFile("index.html");
    case kViewerScript: return HandleStaticFile("viewer.js");
    case kViewerStyle: return HandleStaticFile("viewer.css");
    case kOpenElevationGet:
    case kOpenElevationPost: return HandleOpenElevation(catalog.geo_terrains, request, config_);
    case kOpenTopoDataGet:
    case kOpenTopoDataPost: {
      const Entry* entry = catalog.Find(name);
      return HandleOpenTopoData(entry ? entry->terrain.get() : nullptr, name, request, config_);
    }
    default: break;
  }
  const Entry* entry = catalog.Find(name);
  if (entry == nullptr) {
    std::string known;
    for (const auto& [n, e] : catalog.terrains) {
      if (!known.empty()) known += ", ";
      known += n;
    }
    return ErrorResponse({ErrorCode::kUnknownTerrain,
                          "no terrain named " + JsonQuote(name) + "; this server has: " + known});
  }
  switch (route) {
    case kTerrain: return JsonResponse(entry->metadata_json);
    case kHeight: return HandleHeight(*entry, request);
    case kHeights: return HandleHeights(*entry, request);
    case kPlace: return HandlePlace(*entry->terrain, request, config_);
    case kProfile: return HandleProfile(*entry->terrain, request, config_);
    case kRaycast: return HandleRaycast(*entry->terrain, request, config_);
    case kMesh: return HandleMesh(*entry->terrain, request, config_);
    case kHillshade: return HandleHillshade(*entry->terrain, request, config_);
    default: return ErrorResponse({ErrorCode::kNotFound, "no such route"});
  }
}

ApiResponse Service::HandleReload(const ApiRequest& request) {
  if (!config_.admin_token.empty()) {
    if (request.authorization != "Bearer " + config_.admin_token) {
      return ErrorResponse({ErrorCode::kUnauthorized,
                            "POST /admin/reload needs the header 'Authorization: Bearer TOKEN' with the server's "
                            "--admin-token"});
    }
  } else if (!request.from_loopback) {
    return ErrorResponse({ErrorCode::kForbidden,
                          "POST /admin/reload is taken only from loopback; start the server with --admin-token to "
                          "allow it from elsewhere"});
  }
  const Status status = Reload();
  if (!status.ok()) {
    return ErrorResponse({ErrorCode::kReloadFailed, "reload failed, the previous terrains keep serving: " +
                                                        status.message()});
  }
  return JsonResponse("{\"status\":\"reloaded\",\"terrains\":" + std::to_string(Snapshot().terrains.size()) + "}");
}

ApiResponse Service::HandleMetrics(const Catalog& catalog) const {
  std::string extra =
      "# HELP terrain_tile_bytes_resident Bytes of tile samples held in memory, by terrain.\n"
      "# TYPE terrain_tile_bytes_resident gauge\n";
  for (const auto& [name, e] : catalog.terrains) {
    extra += "terrain_tile_bytes_resident{terrain=\"" + name + "\"} " +
             std::to_string(e.terrain->surface.sample_bytes()) + "\n";
  }
  // One TileCache serves every lazy terrain of the process (--cache-mb > 0);
  // with --cache-mb 0 every tile is loaded at start: all zeros.
  TileCache::Stats st;
  for (const auto& [name, e] : catalog.terrains) {
    if (const LazyTiles* lazy = e.terrain->surface.lazy_tiles()) {
      lazy->cache().Reclaim();  // frees tiles evicted while readers were active, if they have left
      st = lazy->cache().stats();
      break;
    }
  }
  auto metric = [&](const char* name, const char* type, const char* help, const std::string& value) {
    extra += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n" + name + " " +
             value + "\n";
  };
  metric("terrain_tile_cache_hits_total", "counter",
         "Tile lookups served from memory (counted once per tile switch within a query, not per point).",
         std::to_string(st.hits));
  metric("terrain_tile_cache_misses_total", "counter", "Tile lookups that had to load the tile (attempts).",
         std::to_string(st.misses));
  metric("terrain_tile_cache_evictions_total", "counter", "Tiles evicted to stay within the budget.",
         std::to_string(st.evictions));
  metric("terrain_tile_cache_load_failures_total", "counter", "Tile loads that failed (answered 503).",
         std::to_string(st.load_failures));
  metric("terrain_tile_cache_bytes_resident", "gauge", "Bytes of tiles held by the cache.",
         std::to_string(st.bytes_resident));
  metric("terrain_tile_cache_bytes_retired", "gauge", "Bytes of evicted tiles not yet freed (readers active).",
         std::to_string(st.bytes_retired));
  metric("terrain_tile_cache_budget_bytes", "gauge", "The tile cache budget (--cache-mb; 0 = every tile loaded).",
         std::to_string(st.budget_bytes));
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#if __GLIBC_PREREQ(2, 33)  // nested: elsewhere the macro is not defined, and would not parse
  // Live heap bytes, beside RSS: glibc keeps freed memory cached in its
  // arenas, so RSS alone cannot tell a leak from a warm allocator. (Under a
  // sanitizer, which brings its own allocator, mallinfo2 answers 0.)
  const struct mallinfo2 heap = mallinfo2();
  metric("terrain_heap_bytes_in_use", "gauge",
         "Bytes malloc has handed out and not had back (glibc mallinfo2: arenas plus mapped blocks).",
         std::to_string(heap.uordblks + heap.hblkhd));
#endif
#endif
  char seconds[64];
  std::snprintf(seconds, sizeof seconds, "%.9g", st.load_seconds_sum);
  extra += "# HELP terrain_tile_load_seconds Time spent loading tiles on a miss.\n"
           "# TYPE terrain_tile_load_seconds summary\n"
           "terrain_tile_load_seconds_sum " + std::string(seconds) + "\n"
           "terrain_tile_load_seconds_count " + std::to_string(st.misses) + "\n";
  if (transport_metrics_) extra += transport_metrics_();
  ApiResponse r;
  r.content_type = "text/plain; version=0.0.4; charset=utf-8";
  r.body = metrics_.Render(extra);
  return r;
}

ApiResponse Service::HandleHeight(const Entry& entry, const ApiRequest& request) {
  PointParams p;
  if (auto error = ReadPointParams(request.query, &p)) return ErrorResponse(*error);
  const Terrain& terrain = *entry.terrain;
  const bool by_lat_lon = p.lat || p.lon;
  if (by_lat_lon && (p.x || p.z)) {
    return ErrorResponse({ErrorCode::kInvalidParameter, "give x and z, or lat and lon, not both"});
  }
  if (by_lat_lon) {
    if (!terrain.frame) {
      return ErrorResponse({ErrorCode::kInvalidParameter, "terrain " + JsonQuote(terrain.name) +
                                                              " is not geo-referenced (its manifest has no geo); "
                                                              "query it with x and z"});
    }
    if (!p.lat || !p.lon) {
      return ErrorResponse({ErrorCode::kMissingParameter, std::string(!p.lat ? "lat" : "lon") +
                                                              " is missing; use ?lat=LAT&lon=LON in degrees"});
    }
    if (std::fabs(*p.lat) > 90 || std::fabs(*p.lon) > 180) {
      return ErrorResponse({ErrorCode::kInvalidParameter, "lat must be in [-90, 90] and lon in [-180, 180] degrees"});
    }
    double x, z;
    if (!terrain.frame->ToLocal(*p.lat, *p.lon, &x, &z)) {
      return ErrorResponse({ErrorCode::kOutOfBounds, "this lat/lon is too far from terrain " + JsonQuote(terrain.name) +
                                                         " to be projected onto it"});
    }
    p.x = x;
    p.z = z;
  } else if (!p.x || !p.z) {
    return ErrorResponse({ErrorCode::kMissingParameter,
                          std::string(!p.x ? "x" : "z") + " is missing; use ?x=X&z=Z with local coordinates" +
                              (terrain.frame ? " (or ?lat=..&lon=..)" : "")});
  }
  const Surface& surface = entry.terrain->surface;
  TileFailureScope tiles;
  const HeightQuery q = surface.Height(*p.x, *p.z);
  switch (q.status) {
    case QueryStatus::kOk: break;
    case QueryStatus::kUnavailable:
      return ErrorResponse(TileUnavailableError(tiles));
    case QueryStatus::kOutOfBounds: {
      const Bounds b = surface.bounds();
      std::string m = "(" + JsonNumberText(*p.x) + ", " + JsonNumberText(*p.z) + ") is outside terrain " +
                      JsonQuote(entry.terrain->name) + ", which covers x " + JsonNumberText(b.min_x) + " to " +
                      JsonNumberText(b.max_x) + " and z " + JsonNumberText(b.min_z) + " to " + JsonNumberText(b.max_z);
      return ErrorResponse({ErrorCode::kOutOfBounds, std::move(m)});
    }
    case QueryStatus::kNoData:
      return ErrorResponse({ErrorCode::kNoData, "the terrain has no data at this point (a hole or a no-data sample)"});
    case QueryStatus::kInvalid:
      return ErrorResponse({ErrorCode::kInvalidParameter, "x and z are too large to locate on the grid"});
  }
  std::string body;
  body.reserve(96);
  body += "{\"x\":";
  AppendJsonNumber(body, *p.x);
  body += ",\"z\":";
  AppendJsonNumber(body, *p.z);
  body += ",\"height\":";
  AppendJsonNumber(body, q.height);
  double lat, lon;
  if (by_lat_lon) {
    lat = *p.lat;
    lon = *p.lon;
  }
  if (by_lat_lon || (terrain.frame && terrain.frame->ToGeo(*p.x, *p.z, &lat, &lon))) {
    body += ",\"lat\":";
    AppendJsonNumber(body, lat);
    body += ",\"lon\":";
    AppendJsonNumber(body, lon);
  }
  body += '}';
  return JsonResponse(std::move(body), 1);
}

namespace {

// From this many heights a JSON answer is written in one part a core:
// printing a 17-digit height costs more than computing it (docs/performance.md),
// and below this a thread costs more than it saves.
constexpr size_t kParallelFormatMinHeights = 32768;
// From this many bytes (some 12 000 points) a JSON body of a batch that has
// the server to itself is parsed in one part a core (bench/api_bench: 1.4x at
// 10 000 points, 1.85x from 100 000 on 2 cores; at 1000 a thread costs more).
constexpr size_t kParallelParseMinBytes = 256 << 10;

// Appends the heights, comma-separated, as AppendJsonNumbersOrNull does;
// large answers of a batch that has the server to itself are written in
// parts on all cores and joined in order. (Measured with bench/http/compare.sh:
// 1.12-1.15x the points/s of one client at 100k-1M points, but 0.92-0.96x
// for two clients at once when every batch was split.)
void AppendHeights(std::string& body, std::span<const double> heights, bool alone) {
  const unsigned parts = alone ? PartsFor(heights.size(), kParallelFormatMinHeights) : 1;
  if (parts == 1) {
    AppendJsonNumbersOrNull(body, heights);
    return;
  }
  const size_t per = (heights.size() + parts - 1) / parts;
  std::vector<std::string> rest(parts - 1);  // parts 1.. apart, then appended
  ParallelParts(parts, [&](unsigned part) {
    const size_t begin = std::min(heights.size(), size_t(part) * per);
    const std::span<const double> range = heights.subspan(begin, std::min(per, heights.size() - begin));
    if (part == 0) {
      AppendJsonNumbersOrNull(body, range);
    } else {
      rest[part - 1].reserve(range.size() * 25);
      AppendJsonNumbersOrNull(rest[part - 1], range);
    }
  });
  for (const std::string& text : rest) {
    if (text.empty()) continue;
    body += ',';
    body += text;
  }
}

}  // namespace

bool Service::HasTheCoresToItself(const ApiRequest& request) const {
  // Splitting while other requests run took 3-8 % of the throughput of two
  // clients (bench/http/compare.sh): the parts then wait for busy cores.
  return batches_in_flight_.load(std::memory_order_relaxed) == 1 &&
         (request.requests_in_progress == nullptr || request.requests_in_progress->load(std::memory_order_relaxed) <= 1);
}

ApiResponse Service::HandleHeights(const Entry& entry, const ApiRequest& request) {
  const std::string_view media = MediaType(request.content_type);
  const bool binary = EqualsIgnoreCase(media, "application/octet-stream");
  if (!binary && !media.empty() && !EqualsIgnoreCase(media, "application/json")) {
    return ErrorResponse({ErrorCode::kUnsupportedMediaType,
                          "this route takes application/json or application/octet-stream, got " +
                              JsonQuote(request.content_type) + " (with curl, add -H 'Content-Type: application/json')"});
  }
  const Surface& surface = entry.terrain->surface;
  struct InFlight {
    std::atomic<int>& count;
    explicit InFlight(std::atomic<int>& c) : count(c) { count.fetch_add(1, std::memory_order_relaxed); }
    ~InFlight() { count.fetch_sub(1, std::memory_order_relaxed); }
  } in_flight{batches_in_flight_};
  Scratch& scratch = tls_scratch;
  struct TrimOnExit {
    Scratch& s;
    ~TrimOnExit() { s.Trim(); }
  } trim{scratch};

  if (binary) {
    std::span<const Point2> points;
    if (auto error = ViewPointsBinary(request.body, config_.max_points, scratch.points, &points)) {
      return ErrorResponse(*error);
    }
    ApiResponse r;
    r.content_type = "application/octet-stream";
    r.body.resize(points.size() * sizeof(double));
    // std::string's buffer is aligned for doubles (new / the small buffer).
    // A point on a lazy tile that could not be loaded fails the whole batch
    // (503): a NaN there would read as "no data", which is not true.
    TileFailureScope tiles;
    surface.Heights(points, {reinterpret_cast<double*>(r.body.data()), points.size()});
    if (tiles.failed()) return ErrorResponse(TileUnavailableError(tiles));
    r.points = points.size();
    return r;
  }

  ParsedPoints info;
  const unsigned parse_parts = HasTheCoresToItself(request) ? PartsFor(request.body.size(), kParallelParseMinBytes) : 1;
  if (auto error = ParsePointsJson(request.body, config_.max_points, scratch.points, &info, parse_parts)) {
    return ErrorResponse(*error);
  }
  if (info.lat_lon) {
    const GeoFrame* frame = entry.terrain->frame.get();
    if (frame == nullptr) {
      return ErrorResponse({ErrorCode::kInvalidParameter, "terrain " + JsonQuote(entry.terrain->name) +
                                                              " is not geo-referenced; send [x, z] pairs"});
    }
    // In place: {lon, lat} becomes {x, z}; a point that cannot be projected
    // gets NaN, so it answers null like any point without a height.
    for (Point2& p : scratch.points) {
      double x, z;
      if (frame->ToLocal(p.z, p.x, &x, &z)) {
        p = {x, z};
      } else {
        p = {std::nan(""), std::nan("")};
      }
    }
  }
  const size_t n = scratch.points.size();
  scratch.heights.resize(n);
  TileFailureScope tiles;  // as in the binary form: any unavailable tile -> 503 for the batch
  surface.Heights(scratch.points, scratch.heights);
  if (tiles.failed()) return ErrorResponse(TileUnavailableError(tiles));
  std::string body;
  // 24 characters is the longest shortest-round-trip double, plus a comma.
  body.reserve(n * 25 + 16);
  body += "{\"heights\":[";
  AppendHeights(body, scratch.heights, HasTheCoresToItself(request));
  body += "]}";
  return JsonResponse(std::move(body), n);
}

}  // namespace terrain::api
