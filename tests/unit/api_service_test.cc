// The Service over plain request structs: routing, 404/405, every handler's
// answers and errors, metrics, and the OpenAPI document matching the routes.
#include <cmath>
#include <cstring>
#include <memory>
#include <atomic>
#include <set>
#include <thread>
#include <string>
#include <vector>

#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/errors.h"
#include "api/openapi.h"
#include "api/service.h"

namespace terrain::api {
namespace {

// A 3 x 3 u16 terrain, spacing 10, centred: x and z in [-10, 10].
//   row 0 (z = +10):  0  10  20
//   row 1 (z =   0): 30  40  50
//   row 2 (z = -10): 60  70  80      (heights = value * 0.5, normalize off)
std::shared_ptr<const Terrain> SmallTerrain(const std::string& name) {
  SurfaceSpec spec;
  spec.frame = {-(0.5 * 20.0), 0.5 * 20.0, 10.0, 10.0};
  spec.layout = {1, 1, 3, 3};
  spec.encoding.scale = 0.5;
  spec.encoding.normalize = false;
  std::vector<uint16_t> samples = {0, 10, 20, 30, 40, 50, 60, 70, 80};
  std::vector<std::optional<Tile>> tiles;
  tiles.emplace_back(Tile::FromVector(SampleType::kU16, 3, 3, samples, "small.raw"));
  auto surface = Surface::Create(spec, std::move(tiles));
  EXPECT_TRUE(surface.ok()) << surface.status().message();
  return std::make_shared<const Terrain>(Terrain{name, "small/terrain.json", std::move(surface).value(), {}, {}});
}

class ServiceTest : public ::testing::Test {
 protected:
  ServiceTest() : service_({SmallTerrain("small")}, Config()) {}
  static ServiceConfig Config() {
    ServiceConfig c;
    c.max_points = 4;
    return c;
  }

  ApiResponse Get(const std::string& path, QueryParams query = {}) {
    query_ = std::move(query);
    ApiRequest r;
    r.method = "GET";
    r.path = path;
    r.query = &query_;
    return service_.Handle(r);
  }
  ApiResponse Post(const std::string& path, const std::string& body, const std::string& type = "application/json") {
    body_ = body;
    type_ = type;
    ApiRequest r;
    r.method = "POST";
    r.path = path;
    r.content_type = type_;
    r.body = body_;
    return service_.Handle(r);
  }
  static std::string Code(const ApiResponse& r) {
    return nlohmann::json::parse(r.body).at("error").at("code").get<std::string>();
  }

  Service service_;
  QueryParams query_;
  std::string body_, type_;
};

TEST_F(ServiceTest, HeightIsTheSeedsTriangleInterpolation) {
  // (x, z) = (-5, 5): cell (0, 0), s = 0.5, t = 0.5, on the B-C diagonal, so
  // the upper triangle ABC: A + s(B - A) + t(C - A) = 0 + 0.5*5 + 0.5*15 = 10.
  auto r = Get("/v1/terrains/small/height", {{"x", "-5"}, {"z", "5"}});
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.body, R"({"x":-5,"z":5,"height":10})");
  // (x, z) = (7.5, -2.5): cell (1, 1), s = 0.75, t = 0.25, s + t = 1: ABC with
  // A = 20, B = 25, C = 35: 20 + 0.75*5 + 0.25*15 = 27.5.
  r = Get("/v1/terrains/small/height", {{"x", "7.5"}, {"z", "-2.5"}});
  EXPECT_EQ(nlohmann::json::parse(r.body).at("height").get<double>(), 27.5);
  // The far south-east corner has a height (closed bounds): D = 40.
  r = Get("/v1/terrains/small/height", {{"x", "10"}, {"z", "-10"}});
  EXPECT_EQ(nlohmann::json::parse(r.body).at("height").get<double>(), 40.0);
}

TEST_F(ServiceTest, HeightErrorsFollowTheSpecTable) {
  struct Case {
    QueryParams query;
    int status;
    const char* code;
  } cases[] = {
      {{{"x", "11"}, {"z", "0"}}, 404, "out_of_bounds"},
      {{{"x", "abc"}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", "0x10"}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", "1,5"}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", "nan"}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", "inf"}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", "1e400"}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", ""}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", "1"}, {"z", "0"}, {"y", "0"}}, 400, "invalid_parameter"},
      {{{"x", "1"}, {"x", "2"}, {"z", "0"}}, 400, "invalid_parameter"},
      {{{"x", "1"}}, 400, "missing_parameter"},
      {{}, 400, "missing_parameter"},
      {{{"x", "1e300"}, {"z", "0"}}, 400, "invalid_parameter"},
  };
  for (const Case& c : cases) {
    const auto r = Get("/v1/terrains/small/height", c.query);
    EXPECT_EQ(r.status, c.status) << r.body;
    EXPECT_EQ(Code(r), c.code) << r.body;
  }
}

TEST_F(ServiceTest, UnknownTerrainRouteAndMethod) {
  auto r = Get("/v1/terrains/nope/height", {{"x", "0"}, {"z", "0"}});
  EXPECT_EQ(r.status, 404);
  EXPECT_EQ(Code(r), "unknown_terrain");
  r = Get("/v1/terrains/small/contours");
  EXPECT_EQ(r.status, 404);
  EXPECT_EQ(Code(r), "not_found");
  r = Get("/v1/terrains/small/place");
  EXPECT_EQ(r.status, 405);
  r = Get("/nope");
  EXPECT_EQ(Code(r), "not_found");
  r = Post("/v1/terrains/small/height", "");
  EXPECT_EQ(r.status, 405);
  EXPECT_EQ(Code(r), "method_not_allowed");
  EXPECT_EQ(r.allow, "GET, HEAD");
  r = Get("/v1/terrains/small/heights");
  EXPECT_EQ(r.status, 405);
  EXPECT_EQ(r.allow, "POST");
}

TEST_F(ServiceTest, BatchJsonAnswersNullForPointsWithoutHeight) {
  const auto r = Post("/v1/terrains/small/heights", R"({"points": [[-5, 5], [11, 0], [1e308, 0], [10, -10]]})");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.body, R"({"heights":[10,null,null,40]})");
  EXPECT_EQ(r.points, 4u);
}

// Answers of 32768 heights and more are written in one part a core and
// joined, and bodies from 256 KiB (all of these) are parsed so: every
// size around the part edges, with points without a height (null) among them,
// must read back as the core's heights in order.
TEST(ServiceLargeBatch, JsonAnswerInPartsIsTheCoresHeightsInOrder) {
  ServiceConfig config;
  config.max_points = 200000;
  const std::shared_ptr<const Terrain> terrain = SmallTerrain("small");
  Service service({terrain}, config);
  const Surface& surface = terrain->surface;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-10.5, 10.5);  // a little out of bounds too
  for (size_t n : {size_t(32767), size_t(32768), size_t(32769), size_t(100003)}) {
    std::vector<Point2> points(n);
    std::string body = "{\"points\":[";
    for (size_t i = 0; i < n; ++i) {
      points[i] = {coord(rng), coord(rng)};
      if (i) body += ',';
      // The text sent is what is asked: the point is what its text parses to.
      const std::string x = std::to_string(points[i].x), z = std::to_string(points[i].z);
      body += '[';
      body += x;
      body += ',';
      body += z;
      body += ']';
      points[i] = {std::stod(x), std::stod(z)};
    }
    body += "]}";
    ApiRequest request;
    request.method = "POST";
    request.path = "/v1/terrains/small/heights";
    request.content_type = "application/json";
    request.body = body;
    const ApiResponse r = service.Handle(request);
    ASSERT_EQ(r.status, 200) << r.body.substr(0, 200);
    const nlohmann::json answer = nlohmann::json::parse(r.body);
    const auto& heights = answer.at("heights");
    ASSERT_EQ(heights.size(), n);
    size_t nulls = 0;
    for (size_t i = 0; i < n; ++i) {
      const HeightQuery q = surface.Height(points[i].x, points[i].z);
      if (q.status != QueryStatus::kOk) {
        ASSERT_TRUE(heights[i].is_null()) << n << " points, point " << i;
        ++nulls;
      } else {
        ASSERT_EQ(heights[i].get<double>(), q.height) << n << " points, point " << i;
      }
    }
    EXPECT_GT(nulls, 0u);
  }
}

TEST_F(ServiceTest, BatchLimitsAndMediaTypes) {
  auto r = Post("/v1/terrains/small/heights", R"({"points": [[0,0],[0,0],[0,0],[0,0],[0,0]]})");
  EXPECT_EQ(r.status, 413);
  EXPECT_EQ(Code(r), "too_many_points");
  r = Post("/v1/terrains/small/heights", R"({"points": [[0,0]]})", "text/plain");
  EXPECT_EQ(r.status, 415);
  EXPECT_EQ(Code(r), "unsupported_media_type");
  r = Post("/v1/terrains/small/heights", R"({"points": [[0,0]]})", "");  // no type: JSON
  EXPECT_EQ(r.status, 200);
  r = Post("/v1/terrains/small/heights", R"({"points": [[0,0]]})", "Application/JSON; charset=utf-8");
  EXPECT_EQ(r.status, 200);
  r = Post("/v1/terrains/small/heights", R"({"points": [[0,0]})");
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(Code(r), "invalid_json");
}

TEST_F(ServiceTest, BatchBinaryAnswersFloat64WithNaN) {
  const double in[] = {-5, 5, 11, 0, std::nan(""), 0};
  const auto r = Post("/v1/terrains/small/heights", std::string(reinterpret_cast<const char*>(in), sizeof in),
                      "application/octet-stream");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "application/octet-stream");
  ASSERT_EQ(r.body.size(), 3 * sizeof(double));
  double out[3];
  std::memcpy(out, r.body.data(), sizeof out);
  EXPECT_EQ(out[0], 10.0);
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_TRUE(std::isnan(out[2]));
  const auto bad = Post("/v1/terrains/small/heights", std::string(20, '\0'), "application/octet-stream");
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(Code(bad), "invalid_parameter");
}

TEST_F(ServiceTest, MetadataAndListing) {
  auto r = Get("/v1/terrains/small");
  ASSERT_EQ(r.status, 200);
  const auto meta = nlohmann::json::parse(r.body);
  EXPECT_EQ(meta["name"], "small");
  EXPECT_EQ(meta["rows"], 3);
  EXPECT_EQ(meta["cols"], 3);
  EXPECT_EQ(meta["cell_spacing"], 10.0);
  EXPECT_EQ(meta["triangulation"], "bc");
  EXPECT_EQ(meta["bounds"]["min_x"], -10.0);
  EXPECT_EQ(meta["bounds"]["max_z"], 10.0);
  EXPECT_EQ(meta["height"]["min"], 0.0);
  EXPECT_EQ(meta["height"]["max"], 40.0);
  EXPECT_EQ(meta["tiles"]["size"], 3);
  r = Get("/v1/terrains");
  const auto list = nlohmann::json::parse(r.body);
  ASSERT_EQ(list["terrains"].size(), 1u);
  EXPECT_EQ(list["terrains"][0], meta);
}

TEST_F(ServiceTest, MetricsCountRequestsByRouteAndStatus) {
  Get("/v1/terrains/small/height", {{"x", "0"}, {"z", "0"}});
  Get("/v1/terrains/small/height", {{"x", "0"}, {"z", "0"}});
  Get("/v1/terrains/small/height", {{"x", "99"}, {"z", "0"}});
  const auto r = Get("/metrics");
  ASSERT_EQ(r.status, 200);
  EXPECT_NE(r.body.find("terrain_http_requests_total{route=\"/v1/terrains/{name}/height\",status=\"200\"} 2\n"),
            std::string::npos)
      << r.body;
  EXPECT_NE(r.body.find("terrain_http_requests_total{route=\"/v1/terrains/{name}/height\",status=\"404\"} 1\n"),
            std::string::npos);
  EXPECT_NE(r.body.find("terrain_points_served_total{route=\"/v1/terrains/{name}/height\"} 2\n"), std::string::npos);
  EXPECT_NE(r.body.find("terrain_tile_bytes_resident{terrain=\"small\"} 18\n"), std::string::npos);
}

TEST_F(ServiceTest, EveryErrorBodyIsTheSpecsObject) {
  for (const auto& r : {Get("/nope"), Get("/v1/terrains/x"), Post("/healthz", ""), Post("/v1/terrains/small/heights", "{")}) {
    const auto j = nlohmann::json::parse(r.body);
    ASSERT_TRUE(j.contains("error")) << r.body;
    EXPECT_FALSE(j["error"]["code"].get<std::string>().empty());
    EXPECT_FALSE(j["error"]["message"].get<std::string>().empty());
    EXPECT_EQ(r.content_type, "application/json; charset=utf-8");
  }
}

TEST(OpenApi, DocumentsExactlyTheRoutesTheServiceAnswers) {
  const auto doc = nlohmann::json::parse(OpenApiDocument());
  EXPECT_TRUE(doc["openapi"].get<std::string>().starts_with("3."));
  std::set<std::pair<std::string, std::string>> documented, served;
  for (const auto& [path, ops] : doc["paths"].items()) {
    for (const auto& [method, op] : ops.items()) {
      std::string upper = method;
      for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
      documented.insert({upper, path});
    }
  }
  for (const RouteSpec& r : Service::Routes()) served.insert({std::string(r.method), std::string(r.path)});
  EXPECT_EQ(documented, served);
}

}  // namespace
}  // namespace terrain::api

namespace terrain::api {
namespace {

// A terrain whose every vertex has height `h` (so a query tells which set answered).
std::shared_ptr<const Terrain> FlatTerrain(const std::string& name, uint16_t h) {
  SurfaceSpec spec;
  spec.frame = {-1.0, 1.0, 1.0, 1.0};
  spec.layout = {1, 1, 3, 3};
  spec.encoding.normalize = false;
  std::vector<std::optional<Tile>> tiles;
  tiles.emplace_back(Tile::FromVector(SampleType::kU16, 3, 3, std::vector<uint16_t>(9, h), name));
  return std::make_shared<const Terrain>(
      Terrain{name, name + "/terrain.json", std::move(*Surface::Create(spec, std::move(tiles))), {}, {}});
}

double HeightOf(Service& service, const std::string& name) {
  QueryParams q = {{"x", "0"}, {"z", "0"}};
  ApiRequest r;
  r.method = "GET";
  const std::string path = "/v1/terrains/" + name + "/height";
  r.path = path;
  r.query = &q;
  const ApiResponse a = service.Handle(r);
  if (a.status != 200) return -1;
  return nlohmann::json::parse(a.body)["height"].get<double>();
}

ApiResponse PostReload(Service& service, bool loopback, std::string_view auth = {}) {
  ApiRequest r;
  r.method = "POST";
  r.path = "/admin/reload";
  r.from_loopback = loopback;
  r.authorization = auth;
  return service.Handle(r);
}

TEST(Reload, SwapsTheTerrainsAndKeepsTheOldOnFailure) {
  Service service({FlatTerrain("a", 1)}, ServiceConfig{});
  int calls = 0;
  service.SetLoader([&]() -> Result<std::vector<std::shared_ptr<const Terrain>>> {
    ++calls;
    if (calls == 2) return InvalidArgument("b/terrain.json: unknown key 'x'");
    return std::vector<std::shared_ptr<const Terrain>>{FlatTerrain("a", 2), FlatTerrain("b", 3)};
  });
  EXPECT_EQ(HeightOf(service, "a"), 1);
  EXPECT_EQ(HeightOf(service, "b"), -1);
  ASSERT_TRUE(service.Reload().ok());
  EXPECT_EQ(HeightOf(service, "a"), 2);
  EXPECT_EQ(HeightOf(service, "b"), 3);
  const Status failed = service.Reload();
  EXPECT_FALSE(failed.ok());
  EXPECT_NE(failed.message().find("unknown key"), std::string::npos);
  EXPECT_EQ(HeightOf(service, "a"), 2);  // the previous set keeps serving
  EXPECT_EQ(HeightOf(service, "b"), 3);
}

TEST(Reload, AdminRouteIsLoopbackOnlyOrNeedsTheToken) {
  Service open({FlatTerrain("a", 1)}, ServiceConfig{});
  open.SetLoader([] { return Result<std::vector<std::shared_ptr<const Terrain>>>(
                          std::vector<std::shared_ptr<const Terrain>>{FlatTerrain("a", 5)}); });
  EXPECT_EQ(PostReload(open, /*loopback=*/false).status, 403);
  EXPECT_EQ(HeightOf(open, "a"), 1);
  const ApiResponse ok = PostReload(open, /*loopback=*/true);
  EXPECT_EQ(ok.status, 200) << ok.body;
  EXPECT_EQ(HeightOf(open, "a"), 5);

  ServiceConfig with_token;
  with_token.admin_token = "s3cret";
  Service guarded({FlatTerrain("a", 1)}, with_token);
  guarded.SetLoader([] { return Result<std::vector<std::shared_ptr<const Terrain>>>(
                             std::vector<std::shared_ptr<const Terrain>>{FlatTerrain("a", 7)}); });
  EXPECT_EQ(PostReload(guarded, true).status, 401);  // the token is needed even from loopback
  EXPECT_EQ(PostReload(guarded, false, "Bearer wrong").status, 401);
  EXPECT_EQ(PostReload(guarded, false, "Bearer s3cret").status, 200);
  EXPECT_EQ(HeightOf(guarded, "a"), 7);
}

TEST(Reload, FailedLoadAnswersReloadFailed) {
  Service service({FlatTerrain("a", 1)}, ServiceConfig{});
  service.SetLoader([] { return Result<std::vector<std::shared_ptr<const Terrain>>>(NotFound("x.png: no such file")); });
  const ApiResponse r = PostReload(service, true);
  EXPECT_EQ(r.status, 500);
  EXPECT_EQ(nlohmann::json::parse(r.body)["error"]["code"], "reload_failed");
  EXPECT_NE(r.body.find("x.png: no such file"), std::string::npos);
}

// Readers on many threads while the set is swapped again and again: every
// answer is one of the sets' heights, never a crash or a torn read.
TEST(Reload, ReadersDuringReloadsSeeOneWholeSet) {
  Service service({FlatTerrain("a", 0)}, ServiceConfig{});
  std::atomic<int> next{1};
  service.SetLoader([&] {
    return Result<std::vector<std::shared_ptr<const Terrain>>>(
        std::vector<std::shared_ptr<const Terrain>>{FlatTerrain("a", uint16_t(next.fetch_add(1)))});
  });
  std::atomic<bool> stop{false};
  std::atomic<int> bad{0};
  std::vector<std::thread> readers;
  for (int t = 0; t < 4; ++t) {
    readers.emplace_back([&] {
      double last = 0;
      while (!stop.load()) {
        const double h = HeightOf(service, "a");
        if (h < last || h < 0) bad.fetch_add(1);  // heights only grow with each reload
        last = h;
      }
    });
  }
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(service.Reload().ok());
  stop = true;
  for (auto& t : readers) t.join();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(HeightOf(service, "a"), 200);
}

// Log lines (the access log's method and path, the server's messages about
// files and manifests): control bytes, DEL and '\' become \xNN, and a cap
// stops before an escape that would not fit whole.
TEST(LogText, EscapesWhatCouldForgeALineAndNeverSplitsAnEscape) {
  EXPECT_EQ(PrintableText("plain /v1/terrains/demo"), "plain /v1/terrains/demo");
  EXPECT_EQ(PrintableText(std::string("a\nforged\x1b[31m\\\x7f\0z", 17)), "a\\x0aforged\\x1b[31m\\x5c\\x7f\\x00z");
  EXPECT_EQ(PrintableText("h\xc3\xb6he"), "h\xc3\xb6he");  // UTF-8 stays readable
  // "ab\ncd\n" escaped is "ab\x0acd\x0a"; a cut may fall only between whole
  // characters or escapes, and takes as many as fit.
  const std::string whole = "ab\\x0acd\\x0a";
  constexpr size_t kBoundaries[] = {0, 1, 2, 6, 7, 8, 12};
  for (size_t capacity = 0; capacity <= 13; ++capacity) {
    char out[16];
    size_t length = 0;
    AppendLogText("ab\ncd\n", out, capacity, &length);
    size_t want = 0;
    for (const size_t b : kBoundaries) want = b <= capacity ? b : want;
    EXPECT_EQ(std::string(out, length), whole.substr(0, want)) << "capacity " << capacity;
  }
  // Appending continues where the text so far ends.
  char out[32];
  size_t length = 3;
  std::memcpy(out, "GET", 3);
  AppendLogText(" /x\t", out, sizeof out, &length);
  EXPECT_EQ(std::string(out, length), "GET /x\\x09");
}

}  // namespace
}  // namespace terrain::api
