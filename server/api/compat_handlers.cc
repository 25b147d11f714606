#include "api/compat_handlers.h"

#include <cmath>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "api/errors.h"
#include "api/json_number.h"
#include "core/geo_frame.h"
#include "core/interpolation.h"
#include "core/tile_cache.h"

namespace terrain::api {
namespace {

using nlohmann::json;
using LatLonList = std::vector<std::pair<double, double>>;

// A failure in the answering service's own error shape.
struct CompatError {
  std::string message;
};

ApiResponse JsonAnswer(int status, std::string body, size_t points = 0) {
  ApiResponse r;
  r.status = status;
  r.body = std::move(body);
  r.points = points;
  return r;
}

// "lat,lon|lat,lon" (numbers as JSON writes them) or "enc:POLYLINE".
LatLonList ParseLocations(std::string_view text, size_t max_points) {
  LatLonList out;
  if (text.starts_with("enc:")) {
    if (!DecodePolyline(text.substr(4), &out)) throw CompatError{"Invalid polyline in locations."};
  } else {
    size_t start = 0;
    while (start <= text.size()) {
      const size_t bar = std::min(text.find('|', start), text.size());
      const std::string_view item = text.substr(start, bar - start);
      const size_t comma = item.find(',');
      const auto lat = comma == std::string_view::npos ? std::nullopt : ParseJsonNumber(item.substr(0, comma));
      const auto lon = comma == std::string_view::npos ? std::nullopt : ParseJsonNumber(item.substr(comma + 1));
      if (!lat || !lon) {
        throw CompatError{"Unable to parse location '" + std::string(item) +
                          "'. Locations are lat,lon pairs separated by |, e.g. 36.58,-84.13|36.6,-84.2."};
      }
      out.emplace_back(*lat, *lon);
      if (out.size() > max_points) break;
      start = bar + 1;
    }
  }
  if (out.empty()) throw CompatError{"No locations provided."};
  if (out.size() > max_points) {
    throw CompatError{"Too many locations provided (more than " + std::to_string(max_points) +
                      "); the limit is the server's --max-points."};
  }
  for (const auto& [lat, lon] : out) {
    if (!std::isfinite(lat) || !std::isfinite(lon) || std::fabs(lat) > 90 || std::fabs(lon) > 180) {
      throw CompatError{"Locations need a latitude in [-90, 90] and a longitude in [-180, 180]."};
    }
  }
  return out;
}

Interpolation ParseInterpolation(std::string_view v) {
  if (v.empty() || v == "triangle") return Interpolation::kTriangle;
  if (v == "nearest") return Interpolation::kNearest;
  if (v == "bilinear") return Interpolation::kBilinear;
  throw CompatError{"Invalid interpolation '" + std::string(v) +
                    "'; this server takes triangle (the default: the rendered mesh), nearest or bilinear."};
}

double HeightAt(const Terrain& t, double lat, double lon, Interpolation method) {
  double x, z;
  if (!t.frame || !t.frame->ToLocal(lat, lon, &x, &z)) return std::nan("");
  const HeightQuery q = InterpolatedHeight(t.surface, x, z, method);
  return q.status == QueryStatus::kOk ? q.height : std::nan("");
}

json ParseBody(const ApiRequest& request) {
  if (!IsJsonMediaType(request.content_type)) throw CompatError{"The request body must be application/json."};
  json body = json::parse(request.body.begin(), request.body.end(), nullptr, /*allow_exceptions=*/false);
  if (body.is_discarded() || !body.is_object()) throw CompatError{"The request body must be a JSON object."};
  return body;
}

// The query string's one value of `key`, or "" when absent.
std::string QueryValue(const ApiRequest& request, const char* key) {
  if (request.query == nullptr) return "";
  const auto it = request.query->find(key);
  return it == request.query->end() ? "" : it->second;
}

void RejectUnknownQuery(const ApiRequest& request, std::initializer_list<std::string_view> known) {
  if (request.query == nullptr) return;
  for (const auto& [key, value] : *request.query) {
    bool ok = false;
    for (std::string_view k : known) ok = ok || key == k;
    if (!ok) throw CompatError{"Unknown parameter '" + key + "'."};
  }
}

}  // namespace

bool DecodePolyline(std::string_view s, LatLonList* out) {
  int64_t lat = 0, lon = 0;
  size_t i = 0;
  auto next = [&](int64_t* value) {
    int64_t result = 0;
    int shift = 0;
    while (true) {
      if (i >= s.size() || shift > 60) return false;
      const int b = s[i++] - 63;
      if (b < 0 || b > 63) return false;
      result |= int64_t(b & 0x1f) << shift;
      shift += 5;
      if (b < 0x20) break;
    }
    *value += (result & 1) ? ~(result >> 1) : (result >> 1);
    return true;
  };
  while (i < s.size()) {
    if (!next(&lat) || !next(&lon)) return false;
    out->emplace_back(double(lat) / 1e5, double(lon) / 1e5);  // correctly rounded, unlike * 1e-5
  }
  return !out->empty();
}

ApiResponse HandleOpenTopoData(const Terrain* terrain, std::string_view name, const ApiRequest& request,
                               const ServiceConfig& config) {
  try {
    if (terrain == nullptr) throw CompatError{"Dataset '" + std::string(name) + "' is not served here; see /v1/terrains."};
    if (!terrain->frame) {
      throw CompatError{"Dataset '" + terrain->name + "' is not geo-referenced, so it has no lat/lon; use "
                        "/v1/terrains/" + terrain->name + "/height?x=..&z=.. instead."};
    }
    std::string locations, interpolation, nodata_value;
    if (request.method == "POST") {
      const json body = ParseBody(request);
      for (const auto& [key, value] : body.items()) {
        if (key == "locations") {
          if (value.is_string()) {
            locations = value.get<std::string>();
          } else if (value.is_array()) {
            // A list of "lat,lon" strings is joined into the string form.
            for (const json& v : value) {
              if (!v.is_string()) throw CompatError{"locations must be a string or a list of \"lat,lon\" strings."};
              if (!locations.empty()) locations += '|';
              locations += v.get<std::string>();
            }
          } else {
            throw CompatError{"locations must be a string like \"36.58,-84.13|36.6,-84.2\"."};
          }
        } else if (key == "interpolation" && value.is_string()) {
          interpolation = value.get<std::string>();
        } else if (key == "nodata_value" && (value.is_null() || value.is_number() || value.is_string())) {
          nodata_value = value.is_number() ? value.dump() : value.is_string() ? value.get<std::string>() : "null";
        } else {
          throw CompatError{"Unknown or invalid field '" + key + "'."};
        }
      }
    } else {
      RejectUnknownQuery(request, {"locations", "interpolation", "nodata_value"});
      locations = QueryValue(request, "locations");
      interpolation = QueryValue(request, "interpolation");
      nodata_value = QueryValue(request, "nodata_value");
    }
    const Interpolation method = ParseInterpolation(interpolation);
    // What a point without a height answers: null (the default), or a number.
    std::string missing = "null";
    if (!nodata_value.empty() && nodata_value != "null") {
      const auto v = ParseJsonNumber(nodata_value);
      if (!v || !std::isfinite(*v)) throw CompatError{"nodata_value must be null or a number."};
      missing.clear();
      AppendJsonNumber(missing, *v);
    }
    const LatLonList points = ParseLocations(locations, config.max_points);
    TileFailureScope tiles;  // a lazy tile that failed to load: 503 for the request, not a null
    std::string out;
    out.reserve(32 + points.size() * (100 + terrain->name.size()));
    out += "{\"results\":[";
    const std::string dataset = JsonQuote(terrain->name);
    for (size_t i = 0; i < points.size(); ++i) {
      const auto [lat, lon] = points[i];
      const double h = HeightAt(*terrain, lat, lon, method);
      if (i) out += ',';
      out += "{\"dataset\":" + dataset + ",\"elevation\":";
      if (std::isfinite(h)) {
        AppendJsonNumber(out, h);
      } else {
        out += missing;
      }
      out += ",\"location\":{\"lat\":";
      AppendJsonNumber(out, lat);
      out += ",\"lng\":";
      AppendJsonNumber(out, lon);
      out += "}}";
    }
    out += "],\"status\":\"OK\"}";
    if (tiles.failed()) {
      const ApiError e = TileUnavailableError(tiles);
      return JsonAnswer(HttpStatusFor(e.code), "{\"error\":" + JsonQuote(e.message) + ",\"status\":\"SERVER_ERROR\"}");
    }
    return JsonAnswer(200, std::move(out), points.size());
  } catch (const CompatError& e) {
    return JsonAnswer(HttpStatusFor(ErrorCode::kInvalidParameter),
                      "{\"error\":" + JsonQuote(e.message) + ",\"status\":\"INVALID_REQUEST\"}");
  }
}

ApiResponse HandleOpenElevation(const std::vector<const Terrain*>& geo_terrains, const ApiRequest& request,
                                const ServiceConfig& config) {
  try {
    LatLonList points;
    if (request.method == "POST") {
      const json body = ParseBody(request);
      const auto it = body.find("locations");
      if (it == body.end() || !it->is_array()) {
        throw CompatError{"The body needs \"locations\": [{\"latitude\": .., \"longitude\": ..}, ...]."};
      }
      if (it->size() > config.max_points) {
        throw CompatError{"Too many locations (more than " + std::to_string(config.max_points) + ")."};
      }
      for (const json& v : *it) {
        const auto lat = v.is_object() ? v.find("latitude") : v.end();
        const auto lon = v.is_object() ? v.find("longitude") : v.end();
        if (!v.is_object() || lat == v.end() || lon == v.end() || !lat->is_number() || !lon->is_number()) {
          throw CompatError{"Each location must be {\"latitude\": number, \"longitude\": number}."};
        }
        points.emplace_back(lat->get<double>(), lon->get<double>());
        if (std::fabs(points.back().first) > 90 || std::fabs(points.back().second) > 180) {
          throw CompatError{"Latitudes must be in [-90, 90] and longitudes in [-180, 180]."};
        }
      }
    } else {
      RejectUnknownQuery(request, {"locations"});
      points = ParseLocations(QueryValue(request, "locations"), config.max_points);
    }
    if (geo_terrains.empty()) throw CompatError{"This server has no geo-referenced terrain to look up."};
    TileFailureScope tiles;
    std::string out;
    out.reserve(32 + points.size() * 80);
    out += "{\"results\":[";
    for (size_t i = 0; i < points.size(); ++i) {
      const auto [lat, lon] = points[i];
      // The first terrain that covers the point answers it (API.md 5): its
      // height, or null in one of its holes, not a later terrain's height.
      double h = std::nan("");
      for (const Terrain* t : geo_terrains) {
        double x, z;
        if (!t->frame->ToLocal(lat, lon, &x, &z)) continue;
        const HeightQuery q = t->surface.Height(x, z);
        if (q.status == QueryStatus::kOutOfBounds || q.status == QueryStatus::kInvalid) continue;
        if (q.status == QueryStatus::kOk) h = q.height;
        break;
      }
      if (i) out += ',';
      out += "{\"latitude\":";
      AppendJsonNumber(out, lat);
      out += ",\"longitude\":";
      AppendJsonNumber(out, lon);
      out += ",\"elevation\":";
      AppendJsonNumberOrNull(out, h);
      out += '}';
    }
    out += "]}";
    if (tiles.failed()) {
      const ApiError e = TileUnavailableError(tiles);
      return JsonAnswer(HttpStatusFor(e.code), "{\"error\":" + JsonQuote(e.message) + "}");
    }
    return JsonAnswer(200, std::move(out), points.size());
  } catch (const CompatError& e) {
    return JsonAnswer(HttpStatusFor(ErrorCode::kInvalidParameter), "{\"error\":" + JsonQuote(e.message) + "}");
  }
}

}  // namespace terrain::api
