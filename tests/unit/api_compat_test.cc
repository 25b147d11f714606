// The compatibility routes (Open Topo Data, Open-Elevation) over plain
// request structs: their answer and error shapes, polyline decoding,
// interpolation choices and the first-covering-terrain rule.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/compat_handlers.h"
#include "api/service.h"
#include "core/geo_frame.h"

namespace terrain::api {
namespace {

using nlohmann::json;

// A geographic 3 x 3 terrain: lon -84.0 .. -83.9, lat 36.1 .. 36.0 (0.05 degree cells),
// heights value * 1 (i16): row 0 (lat 36.1): 100 110 120; row 1: 130 140 150; row 2: 160 170 180.
std::shared_ptr<const Terrain> GeoTerrain(const std::string& name, std::vector<int16_t> samples,
                                          Triangulation triangulation = Triangulation::kBC) {
  SurfaceSpec spec;
  spec.frame = {-84.0, 36.1, 0.05, 0.05};
  spec.layout = {1, 1, 3, 3};
  spec.encoding.normalize = false;
  spec.triangulation = triangulation;
  std::vector<std::optional<Tile>> tiles;
  tiles.emplace_back(Tile::FromVector(SampleType::kI16, 3, 3, samples, name));
  auto surface = Surface::Create(spec, std::move(tiles));
  EXPECT_TRUE(surface.ok());
  GeoSpec geo;
  geo.type = GeoSpec::Type::kGeographic;
  auto frame = GeoFrame::Create(geo);
  return std::make_shared<const Terrain>(
      Terrain{name, name + "/terrain.json", std::move(surface).value(), geo, std::move(frame).value()});
}

// The exact plane above: sample i is base + 10 * i.
std::shared_ptr<const Terrain> GeoTerrain(const std::string& name, int16_t base) {
  std::vector<int16_t> samples;
  for (int i = 0; i < 9; ++i) samples.push_back(int16_t(base + 10 * i));
  return GeoTerrain(name, std::move(samples));
}

// Not a plane: the "first" plane with only the centre sample raised from 140
// to 200, which is the D corner of cell (0, 0) (A = 100, B = 110, C = 130,
// D = 200). On a plane every interpolation agrees; here triangle, bilinear and
// nearest all differ inside that cell, and so do the bc and ad triangulations.
std::vector<int16_t> BumpSamples() { return {100, 110, 120, 130, 200, 150, 160, 170, 180}; }

class CompatTest : public ::testing::Test {
 protected:
  // "bump" and "bump_ad" come after the planes, so the first-covering-terrain
  // rule (Open-Elevation) still picks "first".
  CompatTest()
      : service_({GeoTerrain("first", 100), GeoTerrain("second", 500), GeoTerrain("bump", BumpSamples()),
                  GeoTerrain("bump_ad", BumpSamples(), Triangulation::kAD)},
                 ServiceConfig{}) {}

  ApiResponse Get(const std::string& path, QueryParams query) {
    query_ = std::move(query);
    ApiRequest r;
    r.method = "GET";
    r.path = path;
    r.query = &query_;
    return service_.Handle(r);
  }
  ApiResponse Post(const std::string& path, const std::string& body) {
    body_ = body;
    ApiRequest r;
    r.method = "POST";
    r.path = path;
    r.content_type = "application/json";
    r.body = body_;
    return service_.Handle(r);
  }

  Service service_;
  QueryParams query_;
  std::string body_;
};

TEST(Polyline, DecodesGooglesDocumentedExample) {
  // developers.google.com/maps/documentation/utilities/polylinealgorithm:
  // (38.5, -120.2), (40.7, -120.95), (43.252, -126.453).
  std::vector<std::pair<double, double>> pts;
  ASSERT_TRUE(DecodePolyline("_p~iF~ps|U_ulLnnqC_mqNvxq`@", &pts));
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0], std::make_pair(38.5, -120.2));
  EXPECT_EQ(pts[1], std::make_pair(40.7, -120.95));
  EXPECT_EQ(pts[2], std::make_pair(43.252, -126.453));
  pts.clear();
  EXPECT_FALSE(DecodePolyline("_p~iF", &pts));  // a latitude without its longitude
  EXPECT_FALSE(DecodePolyline("", &pts));
}

TEST_F(CompatTest, OpenTopoDataAnswersInItsOwnShape) {
  // (36.05, -83.95) is the centre vertex: 140.
  const auto r = Get("/v1/first", {{"locations", "36.05,-83.95|10,10"}});
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = json::parse(r.body);
  EXPECT_EQ(j["status"], "OK");
  ASSERT_EQ(j["results"].size(), 2u);
  EXPECT_EQ(j["results"][0]["dataset"], "first");
  EXPECT_NEAR(j["results"][0]["elevation"].get<double>(), 140.0, 1e-9);
  EXPECT_EQ(j["results"][0]["location"]["lat"], 36.05);
  EXPECT_EQ(j["results"][0]["location"]["lng"], -83.95);
  EXPECT_TRUE(j["results"][1]["elevation"].is_null());
}

TEST_F(CompatTest, InterpolationChoosesTheMethod) {
  // On this plane bilinear and triangle agree everywhere; the bump test below
  // is the one that tells the methods apart.
  // (36.0875, -83.9875) is s = t = 0.25 in cell (0, 0): nearest is A = 100;
  // bilinear 0.5625*100 + 0.1875*110 + 0.1875*130 + 0.0625*140 = 110.
  auto r = Get("/v1/first", {{"locations", "36.0875,-83.9875"}, {"interpolation", "nearest"}});
  EXPECT_NEAR(json::parse(r.body)["results"][0]["elevation"].get<double>(), 100.0, 1e-9) << r.body;
  r = Get("/v1/first", {{"locations", "36.0875,-83.9875"}, {"interpolation", "bilinear"}});
  EXPECT_NEAR(json::parse(r.body)["results"][0]["elevation"].get<double>(), 110.0, 1e-9) << r.body;
  r = Get("/v1/first", {{"locations", "36.0875,-83.9875"}, {"interpolation", "cubic"}});
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(json::parse(r.body)["status"], "INVALID_REQUEST");
}

// The methods on the non-planar "bump" cell (0, 0): A = 100 (north-west),
// B = 110 (north-east), C = 130 (south-west), D = 200 (south-east). In the
// geographic frame x = lon, z = lat, so s = (lon + 84) / 0.05 and
// t = (36.1 - lat) / 0.05. Worked by hand (API.md 2, interpolation.h):
//   P = (36.06875, -83.9625): s = 0.75, t = 0.625 (s + t > 1, s >= t)
//     triangle, bc (DCB): D + (1-s)(C-D) + (1-t)(B-D) = 200 - 17.5 - 33.75 = 148.75
//     triangle, ad (ABD): A + s(B-A) + t(D-B) = 100 + 7.5 + 56.25 = 163.75
//     bilinear: .09375*100 + .28125*110 + .15625*130 + .46875*200 = 154.375
//     nearest (s, t > 0.5): D = 200
//   Q = (36.0875, -83.9875): s = t = 0.25 (s + t <= 1, s >= t)
//     triangle, bc (ABC): A + s(B-A) + t(C-A) = 100 + 2.5 + 7.5 = 110
//     triangle, ad (ABD): A + s(B-A) + t(D-B) = 100 + 2.5 + 22.5 = 125
//     bilinear: .5625*100 + .1875*110 + .1875*130 + .0625*200 = 113.75
//     nearest: A = 100
// (The plane through A, B, C would give 126.25 at P: the bump is seen.)
TEST_F(CompatTest, InterpolationMethodsDifferOffThePlaneAndTheDefaultIsTheManifestsTriangles) {
  struct Case {
    const char* terrain;
    const char* point;
    const char* method;  // "" = the route's default
    double expected;
  };
  const Case cases[] = {
      {"bump", "36.06875,-83.9625", "", 148.75},
      {"bump", "36.06875,-83.9625", "triangle", 148.75},
      {"bump", "36.06875,-83.9625", "bilinear", 154.375},
      {"bump", "36.06875,-83.9625", "nearest", 200.0},
      {"bump_ad", "36.06875,-83.9625", "", 163.75},
      {"bump_ad", "36.06875,-83.9625", "triangle", 163.75},
      {"bump_ad", "36.06875,-83.9625", "bilinear", 154.375},
      {"bump_ad", "36.06875,-83.9625", "nearest", 200.0},
      {"bump", "36.0875,-83.9875", "", 110.0},
      {"bump", "36.0875,-83.9875", "bilinear", 113.75},
      {"bump", "36.0875,-83.9875", "nearest", 100.0},
      {"bump_ad", "36.0875,-83.9875", "", 125.0},
      {"bump_ad", "36.0875,-83.9875", "bilinear", 113.75},
      {"bump_ad", "36.0875,-83.9875", "nearest", 100.0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.terrain) + " at " + c.point + " method '" + c.method + "'");
    QueryParams q{{"locations", c.point}};
    if (*c.method) q.emplace("interpolation", c.method);
    const auto r = Get(std::string("/v1/") + c.terrain, q);
    ASSERT_EQ(r.status, 200) << r.body;
    const json j = json::parse(r.body);
    ASSERT_TRUE(j["results"][0]["elevation"].is_number()) << r.body;
    // Coordinates in decimal degrees are off the exact (s, t) by ~1e-13 cells.
    EXPECT_NEAR(j["results"][0]["elevation"].get<double>(), c.expected, 1e-9) << r.body;
    // POST takes the same field and gives the same answer.
    std::string body = std::string(R"({"locations": ")") + c.point + "\"";
    if (*c.method) body += std::string(R"(, "interpolation": ")") + c.method + "\"";
    body += "}";
    const auto p = Post(std::string("/v1/") + c.terrain, body);
    ASSERT_EQ(p.status, 200) << p.body;
    EXPECT_NEAR(json::parse(p.body)["results"][0]["elevation"].get<double>(), c.expected, 1e-9) << p.body;
  }
}

TEST_F(CompatTest, OpenTopoDataErrorsAreInvalidRequest) {
  for (const auto& [path, query] : std::vector<std::pair<std::string, QueryParams>>{
           {"/v1/nope", {{"locations", "36,-84"}}},
           {"/v1/first", {}},
           {"/v1/first", {{"locations", "36;-84"}}},
           {"/v1/first", {{"locations", "95,-84"}}},
           {"/v1/first", {{"locations", "enc:_p~iF"}}},
           {"/v1/first", {{"locations", "36,-84"}, {"samples", "5"}}},
           {"/v1/first", {{"locations", "36,-84"}, {"nodata_value", "abc"}}},
       }) {
    const auto r = Get(path, query);
    EXPECT_EQ(r.status, 400) << path << " " << r.body;
    const json j = json::parse(r.body);
    EXPECT_EQ(j["status"], "INVALID_REQUEST") << r.body;
    EXPECT_FALSE(j["error"].get<std::string>().empty());
  }
}

TEST_F(CompatTest, NodataValueReplacesNull) {
  const auto r = Get("/v1/first", {{"locations", "10,10"}, {"nodata_value", "-9999"}});
  EXPECT_EQ(json::parse(r.body)["results"][0]["elevation"], -9999);
}

TEST_F(CompatTest, OpenTopoDataPostTakesTheSameFields) {
  const auto r = Post("/v1/first", R"({"locations": "36.05,-83.95", "interpolation": "triangle"})");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_NEAR(json::parse(r.body)["results"][0]["elevation"].get<double>(), 140.0, 1e-9);
}

TEST_F(CompatTest, OpenElevationTakesTheFirstTerrainWithAHeight) {
  // Both terrains cover the point; the first in command-line order answers.
  auto r = Get("/api/v1/lookup", {{"locations", "36.05,-83.95|0,0"}});
  ASSERT_EQ(r.status, 200) << r.body;
  json j = json::parse(r.body);
  EXPECT_NEAR(j["results"][0]["elevation"].get<double>(), 140.0, 1e-9);
  EXPECT_EQ(j["results"][0]["latitude"], 36.05);
  EXPECT_EQ(j["results"][0]["longitude"], -83.95);
  EXPECT_TRUE(j["results"][1]["elevation"].is_null());
  r = Post("/api/v1/lookup", R"({"locations": [{"latitude": 36.05, "longitude": -83.95}]})");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_NEAR(json::parse(r.body)["results"][0]["elevation"].get<double>(), 140.0, 1e-9);
  r = Post("/api/v1/lookup", R"({"locations": [{"lat": 36.05}]})");
  EXPECT_EQ(r.status, 400);
  EXPECT_TRUE(json::parse(r.body).contains("error"));
}

}  // namespace
}  // namespace terrain::api
