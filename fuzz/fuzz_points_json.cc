// ParsePointsJson, the one-pass batch body parser, checked against
// nlohmann::json as the reference: a body it accepts must be JSON, with the
// same points (coordinates equal to nlohmann's, which are correctly rounded);
// and parsed in 2-4 parts on threads, it must give the same points or error.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "api/points_parser.h"
#include "fuzz_util.h"

namespace {

bool Same(double got, const nlohmann::json& want) {
  if (!want.is_number()) return false;
  // == so that -0 (our parser) and 0 (nlohmann's integer 0 for "-0") agree.
  return got == want.get<double>();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  std::vector<terrain::Point2> points;
  terrain::api::ParsedPoints info;
  const auto error = terrain::api::ParsePointsJson(body, 64, points, &info);
  {
    // In parts, on threads, as the server parses a large body: the same
    // points, or the same error word for word.
    std::vector<terrain::Point2> in_parts;
    terrain::api::ParsedPoints parts_info;
    const unsigned parts = 2 + unsigned(size % 3);
    const auto parts_error = terrain::api::ParsePointsJson(body, 64, in_parts, &parts_info, parts);
    FUZZ_CHECK(bool(error) == bool(parts_error), "in %u parts: %s", parts, parts_error ? "an error" : "accepted");
    if (error) {
      FUZZ_CHECK(error->code == parts_error->code && error->message == parts_error->message,
                 "in %u parts: '%s' instead of '%s'", parts, parts_error->message.c_str(), error->message.c_str());
    } else {
      FUZZ_CHECK(in_parts.size() == points.size() && parts_info.lat_lon == info.lat_lon &&
                     (points.empty() || std::memcmp(in_parts.data(), points.data(), points.size() * sizeof points[0]) == 0),
                 "in %u parts: other points", parts);
    }
  }
  if (error) return 0;
  FUZZ_CHECK(points.size() <= 64, "more points than max_points");
  // Accepted: it must be the JSON object {"points": [...]} with these points.
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(body);
  } catch (const nlohmann::json::out_of_range& e) {
    // nlohmann refuses numbers past a double (406 "number overflow"); ours
    // makes them infinity, as points_parser.h documents (or drops them, for a
    // repeated "lat"/"lon" key, where the last one wins). No reference then.
    FUZZ_CHECK(e.id == 406, "nlohmann: %s", e.what());
    return 0;
  } catch (const nlohmann::json::exception& e) {
    FUZZ_CHECK(false, "accepted a body that is not JSON (%s): %.*s", e.what(), int(size), body.data());
  }
  FUZZ_CHECK(doc.is_object() && doc.contains("points") && doc["points"].is_array(), "accepted a non-points body");
  const nlohmann::json& list = doc["points"];
  FUZZ_CHECK(list.size() == points.size(), "%zu points parsed, the JSON has %zu", points.size(), list.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json& p = list[i];
    if (info.lat_lon) {
      FUZZ_CHECK(p.is_object() && p.contains("lat") && p.contains("lon"), "point %zu is not {lat, lon}", i);
      FUZZ_CHECK(Same(points[i].z, p["lat"]) && Same(points[i].x, p["lon"]), "point %zu differs", i);
    } else {
      FUZZ_CHECK(p.is_array() && p.size() == 2, "point %zu is not [x, z]", i);
      FUZZ_CHECK(Same(points[i].x, p[0]) && Same(points[i].z, p[1]), "point %zu: (%.17g, %.17g) vs %s", i,
                 points[i].x, points[i].z, p.dump().c_str());
    }
  }
  // And through the service (both terrains), which must answer it.
  terrain::fuzz::Post("/v1/terrains/small/heights", body);
  terrain::fuzz::Post("/v1/terrains/geo/heights", body);
  return 0;
}
