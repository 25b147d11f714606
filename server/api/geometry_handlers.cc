#include "api/geometry_handlers.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/json_number.h"
#include "api/parallel.h"
#include "core/geo_profile.h"
#include "core/placement.h"
#include "core/profile.h"
#include "core/raycast.h"
#include "core/tile_cache.h"

namespace terrain::api {
namespace {

using nlohmann::json;

// Validation errors carry the JSON path of the offending value.
struct BodyError {
  ApiError error;
};

[[noreturn]] void Invalid(const std::string& message) { throw BodyError{{ErrorCode::kInvalidParameter, message}}; }
[[noreturn]] void Missing(const std::string& message) { throw BodyError{{ErrorCode::kMissingParameter, message}}; }

std::optional<ApiError> CheckJsonType(std::string_view content_type) {
  if (IsJsonMediaType(content_type)) return std::nullopt;
  return ApiError{ErrorCode::kUnsupportedMediaType,
                  "this route takes application/json, got " + JsonQuote(content_type) +
                      " (with curl, add -H 'Content-Type: application/json')"};
}

// Arrays and objects nested deeper than this are refused: nlohmann's parser
// and destructor are iterative, but dump() (an echoed id) recurses, and a
// 200 KB body of brackets overflowed the stack.
constexpr int kMaxJsonDepth = 128;

// The deepest nesting of arrays and objects in `text`, outside strings.
int NestingDepth(std::string_view text) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

// Parses the body as one JSON object (the body size is capped upstream, and
// its nesting here).
json ParseObject(std::string_view body) {
  json doc;
  try {
    doc = json::parse(body.begin(), body.end());
  } catch (const json::parse_error& e) {
    throw BodyError{{ErrorCode::kInvalidJson, std::string("malformed JSON: ") + e.what()}};
  }
  if (NestingDepth(body) > kMaxJsonDepth) {
    Invalid("the body nests arrays and objects more than " + std::to_string(kMaxJsonDepth) + " levels deep");
  }
  if (!doc.is_object()) Invalid("the body must be a JSON object");
  return doc;
}

// Where a value sits in the body, for error messages: "the body",
// "the body.spacing", "objects[3]", "objects[3].radius", "rays[2].origin[1]",
// "path[4][0]". Cheap to pass by value, and spelled out only when an error is
// raised: a batch of a million objects builds no strings on its way to an
// answer.
struct Where {
  const char* array = nullptr;  // the top-level array holding the value; nullptr: the body itself
  size_t index = 0;             // which element of `array`
  const char* key = nullptr;    // a field of that element (or of the body)
  int component = -1;           // an element of the field (or of the element, when key is null)

  Where Field(const char* k) const { return {array, index, k}; }
  Where Component(int c) const { return {array, index, key, c}; }

  std::string Text() const {
    std::string s = array ? array : "the body";
    if (array) s.append("[").append(std::to_string(index)).append("]");
    if (key) s.append(".").append(key);
    if (component >= 0) s.append("[").append(std::to_string(component)).append("]");
    return s;
  }
};

constexpr Where kTheBody{};

[[noreturn]] void Invalid(const Where& where, std::string_view rest) { Invalid(where.Text() + std::string(rest)); }
[[noreturn]] void Missing(const Where& where, std::string_view rest) { Missing(where.Text() + std::string(rest)); }

void RejectUnknownFields(const json& object, std::initializer_list<std::string_view> known, Where where) {
  for (const auto& [key, value] : object.items()) {
    bool ok = false;
    for (std::string_view k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      Invalid("unknown field " + JsonQuote(key) + " in " + where.Text() + "; expected " + list);
    }
  }
}

double Number(const json& v, Where where) {
  if (!v.is_number()) Invalid(where, " must be a number, got " + std::string(v.type_name()));
  const double d = v.get<double>();
  if (!std::isfinite(d)) Invalid(where, " must be a finite number");
  return d;
}

std::optional<double> OptionalNumber(const json& object, const char* key, Where where) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  return Number(*it, where.Field(key));
}

// body[key], which must be an array.
const json& BodyArray(const json& body, const char* key) {
  const auto it = body.find(key);
  if (it == body.end()) Missing(std::string("the body needs a \"") + key + "\" array");
  if (!it->is_array()) Invalid(std::string(key) + " must be an array, got " + std::string(it->type_name()));
  return *it;
}

std::array<double, 3> Vec3Field(const json& object, const char* key, Where where) {
  const auto it = object.find(key);
  if (it == object.end()) Missing(where, std::string(" needs \"") + key + "\": [x, y, z]");
  const Where field = where.Field(key);
  if (!it->is_array() || it->size() != 3) Invalid(field, " must be [x, y, z]");
  return {Number((*it)[0], field.Component(0)), Number((*it)[1], field.Component(1)),
          Number((*it)[2], field.Component(2))};
}

Point2 PathPoint(const json& v, Where where) {
  if (!v.is_array() || v.size() != 2) Invalid(where, " must be [x, z]");
  return {Number(v[0], where.Component(0)), Number(v[1], where.Component(1))};
}

void CheckCount(size_t n, const ServiceConfig& config, const char* what) {
  if (n > config.max_points) {
    throw BodyError{{ErrorCode::kTooManyPoints, std::to_string(n) + " " + what + " is more than the " +
                                                    std::to_string(config.max_points) +
                                                    " allowed in one request (--max-points); split the batch"}};
  }
}

void AppendVec(std::string& out, const double* v, size_t n) {
  out += '[';
  for (size_t i = 0; i < n; ++i) {
    if (i) out += ',';
    AppendJsonNumberOrNull(out, v[i]);
  }
  out += ']';
}

// Runs a handler body, turning validation errors into responses.
template <typename Fn>
ApiResponse Guard(const ApiRequest& request, Fn&& fn) {
  if (auto error = CheckJsonType(request.content_type)) return ErrorResponse(*error);
  try {
    // A lazy tile that could not be loaded anywhere along the way (place,
    // profile, raycast) makes the whole answer 503, as a batch of heights.
    TileFailureScope tiles;
    ApiResponse r = fn(ParseObject(request.body));
    if (tiles.failed()) return ErrorResponse(TileUnavailableError(tiles));
    return r;
  } catch (const BodyError& e) {
    return ErrorResponse(e.error);
  } catch (const json::exception& e) {
    return ErrorResponse({ErrorCode::kInvalidParameter, std::string("invalid request body: ") + e.what()});
  }
}

ApiResponse Json(std::string body, size_t points) {
  ApiResponse r;
  r.body = std::move(body);
  r.points = points;
  return r;
}

void ReadSpacingOrSamples(const json& body, const ServiceConfig& config, double* spacing_out, int64_t* samples_out) {
  const auto spacing = OptionalNumber(body, "spacing", kTheBody);
  const auto samples = body.find("samples");
  const bool has_samples = samples != body.end() && !samples->is_null();
  if (spacing && has_samples) Invalid("give \"spacing\" or \"samples\", not both");
  if (!spacing && !has_samples) Missing("give either \"spacing\" or \"samples\" (a count)");
  if (spacing) {
    if (!(*spacing > 0)) Invalid("spacing must be > 0");
    *spacing_out = *spacing;
  } else {
    if (!samples->is_number_integer() || samples->get<int64_t>() < 2) Invalid("samples must be a whole number >= 2");
    *samples_out = samples->get<int64_t>();
    CheckCount(size_t(*samples_out), config, "samples");
  }
}

[[noreturn]] void ProfileFailed(const Status& status) {
  const bool too_many = status.code() == StatusCode::kResourceExhausted;
  throw BodyError{{too_many ? ErrorCode::kTooManyPoints : ErrorCode::kInvalidParameter, status.message()}};
}

// One sample of a profile answer, from either kind of profile.
struct ProfilePoint {
  double x, z, distance, height;
  ProfileSampleKind kind;
  bool has_lat_lon;
  double lat, lon;
};

// {"samples": [{"x", "z", ("lat", "lon",) "distance", "height", "kind"}, ...]}
template <typename Sample, typename ToPoint>
std::string ProfileAnswer(const std::vector<Sample>& samples, ToPoint&& to_point) {
  static constexpr const char* kKinds[] = {"sample", "vertex", "cell_edge"};
  std::string out;
  out.reserve(32 + samples.size() * 150);
  out += "{\"samples\":[";
  for (size_t i = 0; i < samples.size(); ++i) {
    const ProfilePoint p = to_point(samples[i]);
    if (i) out += ',';
    out += "{\"x\":";
    AppendJsonNumberOrNull(out, p.x);  // null where a lat/lon has no local position
    out += ",\"z\":";
    AppendJsonNumberOrNull(out, p.z);
    if (p.has_lat_lon) {
      out += ",\"lat\":";
      AppendJsonNumber(out, p.lat);
      out += ",\"lon\":";
      AppendJsonNumber(out, p.lon);
    }
    out += ",\"distance\":";
    AppendJsonNumber(out, p.distance);
    out += ",\"height\":";
    AppendJsonNumberOrNull(out, p.height);
    out += ",\"kind\":\"";
    out += kKinds[int(p.kind)];
    out += "\"}";
  }
  out += "]}";
  return out;
}

// A path of {"lat", "lon"} points: sampled along geodesics, spacing in metres.
ApiResponse GeodesicProfileAnswer(const Terrain& terrain, const json& body, const json& path_json,
                                  const ServiceConfig& config) {
  if (!terrain.frame) Invalid("terrain " + JsonQuote(terrain.name) + " is not geo-referenced; give path as [[x, z], ...]");
  std::vector<LatLon> path(path_json.size());
  for (size_t i = 0; i < path.size(); ++i) {
    const json& v = path_json[i];
    const Where where{"path", i};
    if (!v.is_object()) Invalid(where, " must be {\"lat\": .., \"lon\": ..} like the first point");
    RejectUnknownFields(v, {"lat", "lon"}, where);
    const auto lat = OptionalNumber(v, "lat", where), lon = OptionalNumber(v, "lon", where);
    if (!lat || !lon) Missing(where, " needs \"lat\" and \"lon\"");
    path[i] = {*lat, *lon};
  }
  if (const auto e = body.find("exact"); e != body.end() && e->is_boolean() && e->get<bool>()) {
    Invalid("exact profiles follow straight lines in local space; a lat/lon path follows geodesics, so give it "
            "as [[x, z], ...] for exact: true");
  }
  GeoProfileRequest r;
  r.path = path;
  r.max_samples = config.max_points;
  ReadSpacingOrSamples(body, config, &r.spacing_m, &r.samples);
  auto result = GeodesicProfile(terrain.surface, *terrain.frame, r);
  if (!result.ok()) ProfileFailed(result.status());
  std::string out = ProfileAnswer(*result, [](const GeoProfileSample& s) {
    return ProfilePoint{s.x, s.z, s.distance_m, s.height, s.kind, true, s.lat_deg, s.lon_deg};
  });
  return Json(std::move(out), result->size());
}

// The body of a batch route: {"<key>": [...]} and nothing else, with at most
// --max-points elements.
const json& BatchArray(const json& body, const char* key, const ServiceConfig& config) {
  RejectUnknownFields(body, {key}, kTheBody);
  const json& array = BodyArray(body, key);
  CheckCount(array.size(), config, key);
  return array;
}

// x and z, or lat and lon on a geo-referenced terrain; then the map scale
// there.
void ReadPlacementPosition(const json& o, Where where, const Terrain& terrain, PlacementRequest& r) {
  const auto x = OptionalNumber(o, "x", where), z = OptionalNumber(o, "z", where);
  const auto lat = OptionalNumber(o, "lat", where), lon = OptionalNumber(o, "lon", where);
  if ((x || z) && (lat || lon)) Invalid(where, " gives x/z and lat/lon; give one pair");
  if (lat || lon) {
    if (!lat || !lon) Missing(where, " needs both \"lat\" and \"lon\"");
    if (!terrain.frame) Invalid("terrain " + JsonQuote(terrain.name) + " is not geo-referenced; give x and z");
    if (!terrain.frame->ToLocal(*lat, *lon, &r.x, &r.z)) r.x = r.z = 1e300;  // far off: out of bounds
  } else {
    if (!x || !z) {
      Missing(where, std::string(" needs \"x\" and \"z\"") + (terrain.frame ? " (or \"lat\" and \"lon\")" : ""));
    }
    r.x = *x;
    r.z = *z;
  }
  if (terrain.frame) r.scale = terrain.frame->ScaleAt(r.x, r.z);
}

// "align": "up" (the default) or "normal".
bool ReadAlignToNormal(const json& o, Where where) {
  const auto a = o.find("align");
  if (a == o.end() || a->is_null()) return false;
  if (!a->is_string() || (*a != "up" && *a != "normal")) {
    const std::string got = a->is_string() ? JsonQuote(a->get<std::string>()) : std::string("a ") + a->type_name();
    Invalid(where.Field("align"), " must be \"up\" or \"normal\", got " + got);
  }
  return *a == "normal";
}

PlacementRequest ParsePlacement(const json& o, Where where, const Terrain& terrain) {
  if (!o.is_object()) Invalid(where, " must be an object like {\"x\": .., \"z\": ..}");
  RejectUnknownFields(o, {"id", "x", "z", "lat", "lon", "offset", "align", "radius", "max_slope_deg"}, where);
  PlacementRequest r;
  ReadPlacementPosition(o, where, terrain, r);
  r.offset = OptionalNumber(o, "offset", where).value_or(0.0);
  r.radius = OptionalNumber(o, "radius", where).value_or(0.0);
  if (r.radius < 0) Invalid(where.Field("radius"), " must be >= 0");
  r.max_slope_deg = OptionalNumber(o, "max_slope_deg", where).value_or(90.0);
  if (r.max_slope_deg < 0 || r.max_slope_deg > 90) Invalid(where.Field("max_slope_deg"), " must be from 0 to 90");
  r.align_to_normal = ReadAlignToNormal(o, where);
  return r;
}

std::vector<PlacementRequest> ParsePlacements(const json& objects, const Terrain& terrain) {
  std::vector<PlacementRequest> requests(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) requests[i] = ParsePlacement(objects[i], Where{"objects", i}, terrain);
  return requests;
}

[[noreturn]] void DiscTooLarge(size_t i) {
  Invalid(Where{"objects", i}.Field("radius"),
          " covers more than " + std::to_string(kMaxDiscCells) + " cells; use a smaller radius");
}

// Discs are checked one by one (kDiscTooLarge, where Place reaches the
// disc); many large ones together would still hold the cores for minutes, so
// their total is checked here, before any placement runs.
void CheckDiscBudget(const Surface& surface, const std::vector<PlacementRequest>& requests) {
  int64_t disc_cells = 0;
  for (const PlacementRequest& r : requests) {
    const int64_t cells = DiscCells(surface, r.x, r.z, r.radius, r.scale);
    // Refused on its own (400) when Place reaches its disc: an object whose
    // centre has no data answers no_data first, whatever its radius.
    disc_cells += cells > kMaxDiscCells ? 0 : cells;
  }
  if (disc_cells > kMaxRequestDiscCells) {
    throw BodyError{{ErrorCode::kTooManyPoints,
                     "the discs of this request cover " + std::to_string(disc_cells) + " cells in all, more than the " +
                         std::to_string(kMaxRequestDiscCells) +
                         " one request may; send the objects with large radii in smaller requests"}};
  }
}

// {"id": <echoed>, "ok": false, "reason": ".."} or {"id", "ok": true,
// "position", ("lat", "lon",) "normal", "slope_deg", "rotation"
// (, "ground_min", "ground_max" for a disc)}.
void AppendPlacement(std::string& out, const Placement& p, const json& object, const GeoFrame* frame,
                     bool has_radius) {
  out += "{\"id\":";
  const auto id = object.find("id");
  out += id == object.end() ? "null" : id->dump(-1, ' ', false, json::error_handler_t::replace);
  if (p.status != PlacementStatus::kOk) {
    out += ",\"ok\":false,\"reason\":\"";
    out += PlacementStatusName(p.status);
    out += "\"}";
    return;
  }
  out += ",\"ok\":true,\"position\":";
  AppendVec(out, p.position.data(), 3);
  double lat, lon;
  if (frame && frame->ToGeo(p.position[0], p.position[2], &lat, &lon)) {
    out += ",\"lat\":";
    AppendJsonNumber(out, lat);
    out += ",\"lon\":";
    AppendJsonNumber(out, lon);
  }
  out += ",\"normal\":";
  AppendVec(out, p.normal.data(), 3);
  out += ",\"slope_deg\":";
  AppendJsonNumber(out, p.slope_deg);
  out += ",\"rotation\":";
  AppendVec(out, p.rotation.data(), 4);
  if (has_radius) {
    out += ",\"ground_min\":";
    AppendJsonNumber(out, p.ground_min);
    out += ",\"ground_max\":";
    AppendJsonNumber(out, p.ground_max);
  }
  out += '}';
}

// {"placements": [...]}, one for each object, in order.
std::string PlacementsAnswer(const json& objects, const std::vector<PlacementRequest>& requests,
                             const std::vector<Placement>& placements, const GeoFrame* frame) {
  std::string out;
  out.reserve(64 + objects.size() * 200);
  out += "{\"placements\":[";
  for (size_t i = 0; i < placements.size(); ++i) {
    if (placements[i].status == PlacementStatus::kDiscTooLarge) DiscTooLarge(i);  // the first one, by index
    if (i) out += ',';
    AppendPlacement(out, placements[i], objects[i], frame, requests[i].radius > 0);
  }
  out += "]}";
  return out;
}

Ray ParseRay(const json& o, Where where) {
  if (!o.is_object()) Invalid(where, " must be an object like {\"origin\": [x, y, z], \"direction\": [dx, dy, dz]}");
  RejectUnknownFields(o, {"origin", "direction", "max_distance"}, where);
  Ray ray;
  ray.origin = Vec3Field(o, "origin", where);
  ray.direction = Vec3Field(o, "direction", where);
  const auto& d = ray.direction;
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) Invalid(where.Field("direction"), " must not be zero");
  if (const auto m = OptionalNumber(o, "max_distance", where)) {
    if (!(*m > 0)) Invalid(where.Field("max_distance"), " must be > 0");
    ray.max_distance = *m;
  }
  return ray;
}

std::vector<Ray> ParseRays(const json& rays_json) {
  std::vector<Ray> rays(rays_json.size());
  for (size_t i = 0; i < rays.size(); ++i) rays[i] = ParseRay(rays_json[i], Where{"rays", i});
  return rays;
}

// One ray walks at most the grid's rows + columns; a million of them on a
// large terrain would hold the cores for minutes.
void CheckRayBudget(const Surface& surface, const std::vector<Ray>& rays) {
  double ray_cells = 0;
  for (const Ray& ray : rays) ray_cells += RayCells(surface, ray);
  if (ray_cells > kMaxRequestRayCells) {
    char walked[32];
    std::snprintf(walked, sizeof walked, "%.0f", ray_cells);
    throw BodyError{{ErrorCode::kTooManyPoints,
                     std::string("the rays of this request may cross ") + walked + " cells in all, more than the " +
                         std::to_string(int64_t(kMaxRequestRayCells)) +
                         " one request may; send fewer rays a request, or give them a max_distance"}};
  }
}

// {"hit": false} or {"hit": true, "position", "distance", "normal"}.
void AppendRayHit(std::string& out, const RayHit& h) {
  if (!h.hit) {
    out += "{\"hit\":false}";
    return;
  }
  out += "{\"hit\":true,\"position\":";
  AppendVec(out, h.position.data(), 3);
  out += ",\"distance\":";
  AppendJsonNumber(out, h.distance);
  out += ",\"normal\":";
  AppendVec(out, h.normal.data(), 3);
  out += '}';
}

// {"hits": [...]}, one for each ray, in order.
std::string HitsAnswer(const std::vector<RayHit>& hits) {
  std::string out;
  out.reserve(32 + hits.size() * 140);
  out += "{\"hits\":[";
  for (size_t i = 0; i < hits.size(); ++i) {
    if (i) out += ',';
    AppendRayHit(out, hits[i]);
  }
  out += "]}";
  return out;
}

}  // namespace

ApiResponse HandlePlace(const Terrain& terrain, const ApiRequest& request, const ServiceConfig& config) {
  return Guard(request, [&](const json& body) {
    const json& objects = BatchArray(body, "objects", config);
    const std::vector<PlacementRequest> requests = ParsePlacements(objects, terrain);
    CheckDiscBudget(terrain.surface, requests);
    std::vector<Placement> placements(requests.size());
    ParallelFor(requests.size(), [&](size_t i) { placements[i] = Place(terrain.surface, requests[i]); });
    return Json(PlacementsAnswer(objects, requests, placements, terrain.frame.get()), requests.size());
  });
}

ApiResponse HandleProfile(const Terrain& terrain, const ApiRequest& request, const ServiceConfig& config) {
  return Guard(request, [&](const json& body) {
    RejectUnknownFields(body, {"path", "spacing", "samples", "exact"}, kTheBody);
    const json& path_json = BodyArray(body, "path");
    if (path_json.size() < 2) Invalid("path needs at least 2 points");
    CheckCount(path_json.size(), config, "path points");
    if (path_json[0].is_object()) return GeodesicProfileAnswer(terrain, body, path_json, config);
    std::vector<Point2> path(path_json.size());
    for (size_t i = 0; i < path.size(); ++i) path[i] = PathPoint(path_json[i], Where{"path", i});
    ProfileRequest r;
    r.path = path;
    r.max_samples = config.max_points;
    ReadSpacingOrSamples(body, config, &r.spacing, &r.samples);
    if (const auto e = body.find("exact"); e != body.end() && !e->is_null()) {
      if (!e->is_boolean()) Invalid("exact must be true or false");
      r.exact = e->get<bool>();
    }
    auto result = Profile(terrain.surface, r);
    if (!result.ok()) ProfileFailed(result.status());
    std::string out = ProfileAnswer(*result, [](const ProfileSample& s) {
      return ProfilePoint{s.x, s.z, s.distance, s.height, s.kind, false, 0, 0};
    });
    return Json(std::move(out), result->size());
  });
}

ApiResponse HandleRaycast(const Terrain& terrain, const ApiRequest& request, const ServiceConfig& config) {
  return Guard(request, [&](const json& body) {
    const std::vector<Ray> rays = ParseRays(BatchArray(body, "rays", config));
    CheckRayBudget(terrain.surface, rays);
    std::vector<RayHit> hits(rays.size());
    ParallelFor(rays.size(), [&](size_t i) { hits[i] = CastRay(terrain.surface, rays[i], terrain.frame.get()); });
    return Json(HitsAnswer(hits), rays.size());
  });
}

}  // namespace terrain::api
