// The batch route without the network: Service::Handle on POST
// /v1/terrains/demo/heights over the sample terrain (data/demo), with the
// bodies bench/http/batch-load sends ({"points": [[x, z], ...]} with three
// decimals, or binary float64 pairs), and the JSON parser on its own. So
// the server's CPU a point is measured apart from the HTTP library, the
// kernel's TCP work and the client, which share the 2 cores in
// bench/http/run.sh. items/s counts points; ns/point = 1e9 / items_per_second.
//
//   build/bin/api_bench [--benchmark_filter=...]   (run from anywhere)
#include <benchmark/benchmark.h>

#if TERRAIN_BENCH_REFERENCES
#include <fmt/compile.h>
#include <fmt/format.h>
#include <simdjson.h>
#endif

#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <map>
#include <memory>
#include <utility>
#include <random>
#include <string>
#include <vector>

#include "api/json_number.h"
#include "api/points_parser.h"
#include "api/service.h"
#include "io/terrain_loader.h"

namespace {

using terrain::Point2;
using terrain::api::ApiRequest;
using terrain::api::ApiResponse;
using terrain::api::Service;

// The demo terrain's local bounds (bench/http/run.sh's OURS_BOUNDS).
constexpr double kMinX = -14304, kMaxX = 14304, kMinZ = -14800, kMaxZ = 14800;

std::vector<Point2> RandomPoints(size_t n, bool rounded = true) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(kMinX, kMaxX), uz(kMinZ, kMaxZ);
  std::vector<Point2> points(n);
  for (Point2& p : points) {
    p.x = ux(rng);
    p.z = uz(rng);
    if (rounded) {
      // To the three decimals the JSON body carries, so both forms ask the same.
      p.x = std::round(p.x * 1000) / 1000;
      p.z = std::round(p.z * 1000) / 1000;
    }
  }
  return points;
}

// batch-load's JSON body for the same points.
std::string JsonBody(const std::vector<Point2>& points) {
  std::string body = "{\"points\":[";
  char buf[64];
  for (size_t i = 0; i < points.size(); ++i) {
    const int n = std::snprintf(buf, sizeof buf, "%s[%.3f,%.3f]", i ? "," : "", points[i].x, points[i].z);
    body.append(buf, size_t(n));
  }
  body += "]}";
  return body;
}

std::string BinaryBody(const std::vector<Point2>& points) {
  return std::string(reinterpret_cast<const char*>(points.data()), points.size() * sizeof(Point2));
}

// Bodies made once per size and form: Google Benchmark calls a benchmark
// several times, and snprintf of a million points would crowd a profile.
const std::string& Body(size_t n, bool binary) {
  static std::map<std::pair<size_t, bool>, std::string> bodies;
  std::string& body = bodies[{n, binary}];
  if (body.empty()) body = binary ? BinaryBody(RandomPoints(n)) : JsonBody(RandomPoints(n));
  return body;
}

// The demo terrain, loaded once for every benchmark.
const std::vector<std::shared_ptr<const terrain::Terrain>>& DemoTerrains() {
  static const auto terrains = [] {
    auto loaded = terrain::LoadTerrains(TERRAIN_SOURCE_DIR "/data/demo/terrain.json");
    if (!loaded.ok()) {
      std::fprintf(stderr, "api_bench: cannot load the demo terrain: %s\n", loaded.status().message().c_str());
      std::exit(1);
    }
    return std::move(loaded).value();
  }();
  return terrains;
}

Service& DemoService() {
  static Service service(DemoTerrains(), {});
  return service;
}

void HandleBatch(benchmark::State& state, bool binary) {
  const size_t n = size_t(state.range(0));
  const std::string& body = Body(n, binary);
  Service& service = DemoService();
  ApiRequest request;
  request.method = "POST";
  request.path = "/v1/terrains/demo/heights";
  request.content_type = binary ? "application/octet-stream" : "application/json";
  request.body = body;
  size_t answer_bytes = 0;
  for (auto _ : state) {
    ApiResponse response = service.Handle(request);
    if (response.status != 200) {
      state.SkipWithError(("status " + std::to_string(response.status) + ": " + response.body.substr(0, 200)).c_str());
      return;
    }
    answer_bytes = response.body.size();
    benchmark::DoNotOptimize(response.body.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
  state.counters["body_bytes_per_point"] = double(body.size()) / double(n);
  state.counters["answer_bytes_per_point"] = double(answer_bytes) / double(n);
}

void BM_HandleJson(benchmark::State& state) { HandleBatch(state, false); }
void BM_HandleBinary(benchmark::State& state) { HandleBatch(state, true); }

// The parser alone, on the same JSON bodies, in range(1) parts (1: on the
// calling thread; the server uses one a core for a lone body from 256 KiB).
void BM_ParsePointsJson(benchmark::State& state) {
  const size_t n = size_t(state.range(0));
  const unsigned parts = unsigned(state.range(1));
  const std::string& body = Body(n, false);
  std::vector<Point2> out;
  for (auto _ : state) {
    auto error = terrain::api::ParsePointsJson(body, n, out, nullptr, parts);
    if (error) {
      state.SkipWithError(error->message.c_str());
      return;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}

// The parser alone on other layouts of the same 100k points, one thread:
// how much of BM_ParsePointsJson's speed a client gets that writes its
// bodies differently. range(0) picks the layout of kLayouts.
struct BodyLayout {
  const char* name;
  const char* head;  // before the first pair
  const char* pair;  // printf format of one pair, x then z
  const char* separator;
  const char* tail;
  bool computed = false;  // unrounded doubles in their shortest form (pair: "%s"), as a tool computing positions sends
};
constexpr BodyLayout kLayouts[] = {
    {"compact %.3f (batch-load)", "{\"points\":[", "[%.3f,%.3f]", ",", "]}"},
    {"Python json.dumps, [x, z], [x, z]", "{\"points\": [", "[%.3f, %.3f]", ", ", "]}"},
    {"compact %.6e", "{\"points\":[", "[%.6e,%.6e]", ",", "]}"},
    {"pretty, \\n  [ x , z ]", "{\n \"points\" : [\n  ", "[ %.3f , %.3f ]", ",\n  ", "\n ]\n}"},
    {"compact %.17g", "{\"points\":[", "[%.17g,%.17g]", ",", "]}"},
    {"Python json.dumps of computed doubles", "{\"points\": [", "[%s, %s]", ", ", "]}", true},
};

std::string LayoutBody(const std::vector<Point2>& points, const BodyLayout& layout) {
  std::string body = layout.head;
  char buf[96];
  for (size_t i = 0; i < points.size(); ++i) {
    if (i) body += layout.separator;
    int n = 0;
    if (layout.computed) {
      char x[32] = {}, z[32] = {};  // shortest round-trip digits, as Python's repr writes them
      std::to_chars(x, x + sizeof x - 1, points[i].x);
      std::to_chars(z, z + sizeof z - 1, points[i].z);
      n = std::snprintf(buf, sizeof buf, layout.pair, x, z);
    } else {
      n = std::snprintf(buf, sizeof buf, layout.pair, points[i].x, points[i].z);
    }
    body.append(buf, size_t(n));
  }
  body += layout.tail;
  return body;
}

void BM_ParsePointsJsonLayouts(benchmark::State& state) {
  constexpr size_t kPoints = 100000;
  const BodyLayout& layout = kLayouts[state.range(0)];
  // The same draw of points in every layout; %.17g and %.6e write other
  // digits of them than the three decimals, and the last layout the
  // unrounded doubles.
  const std::string body = LayoutBody(RandomPoints(kPoints, !layout.computed), layout);
  std::vector<Point2> out;
  for (auto _ : state) {
    auto error = terrain::api::ParsePointsJson(body, kPoints, out, nullptr, 1);
    if (error) {
      state.SkipWithError(error->message.c_str());
      return;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(layout.name);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kPoints));
  state.counters["body_bytes_per_point"] = double(body.size()) / double(kPoints);
}

// The shortest round-trip formatting of the answers alone, on heights of
// the demo terrain: the server's writer (WriteShortestDouble), and
// std::to_chars, which writes the same characters, for reference.
std::vector<double> DemoHeights(size_t n) {
  const std::vector<Point2> points = RandomPoints(n);
  std::vector<double> heights(n);
  DemoTerrains()[0]->surface.Heights(points, heights);
  return heights;
}

void BM_FormatHeights(benchmark::State& state) {
  const std::vector<double> heights = DemoHeights(size_t(state.range(0)));
  std::string out;
  for (auto _ : state) {
    out.clear();
    terrain::api::AppendJsonNumbersOrNull(out, heights);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * state.range(0));
}

void BM_FormatHeightsToChars(benchmark::State& state) {
  const std::vector<double> heights = DemoHeights(size_t(state.range(0)));
  std::string out(heights.size() * 25, '\0');
  for (auto _ : state) {
    char* p = out.data();
    for (size_t i = 0; i < heights.size(); ++i) {
      if (i) *p++ = ',';
      p = std::to_chars(p, p + 24, heights[i]).ptr;
    }
    benchmark::DoNotOptimize(p);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * state.range(0));
}

#if TERRAIN_BENCH_REFERENCES
// Reference points, built only where the libraries are installed (they are
// not dependencies of the server): simdjson's On Demand parser on the same
// bodies, and {fmt}'s Dragonbox formatting of the same heights.
void BM_ParsePointsSimdjson(benchmark::State& state) {
  const size_t n = size_t(state.range(0));
  const simdjson::padded_string padded(Body(n, false));
  simdjson::ondemand::parser parser;
  std::vector<Point2> out;
  out.reserve(n);
  for (auto _ : state) {
    out.clear();
    simdjson::ondemand::document doc = parser.iterate(padded);
    for (auto field : doc.get_object()) {
      if (std::string_view(field.unescaped_key()) != "points") {
        state.SkipWithError("unexpected key");
        return;
      }
      for (auto point : field.value().get_array()) {
        auto pair = point.get_array();
        auto it = pair.begin();
        const double x = *it;
        ++it;
        const double z = *it;
        out.push_back({x, z});
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}

void BM_FormatHeightsFmt(benchmark::State& state) {
  const std::vector<double> heights = DemoHeights(size_t(state.range(0)));
  std::string out;
  out.reserve(heights.size() * 25);
  for (auto _ : state) {
    out.clear();
    for (size_t i = 0; i < heights.size(); ++i) {
      if (i) out += ',';
      fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}"), heights[i]);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * state.range(0));
}
BENCHMARK(BM_ParsePointsSimdjson)->Arg(1000)->Arg(100000)->Arg(1000000)->UseRealTime();
BENCHMARK(BM_FormatHeightsFmt)->Arg(100000)->UseRealTime();
#endif

BENCHMARK(BM_FormatHeights)->Arg(100000)->UseRealTime();
BENCHMARK(BM_FormatHeightsToChars)->Arg(100000)->UseRealTime();
BENCHMARK(BM_HandleJson)->Arg(1000)->Arg(100000)->Arg(1000000)->UseRealTime();
BENCHMARK(BM_HandleBinary)->Arg(1000)->Arg(100000)->Arg(1000000)->UseRealTime();
BENCHMARK(BM_ParsePointsJson)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1}})
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {2}})
    ->UseRealTime();
BENCHMARK(BM_ParsePointsJsonLayouts)->DenseRange(0, std::size(kLayouts) - 1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
