// terrain-client: the query commands (height, heights, place, profile, raycast, info, terrains).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "cli.h"

namespace tc {

namespace {

void WriteOut(const std::string& s) {
  if (!s.empty() && std::fwrite(s.data(), 1, s.size(), stdout) != s.size()) throw Failure("cannot write the output");
  if (std::fflush(stdout) != 0) throw Failure("cannot write the output");
}

void WriteBody(const std::string& body) {
  if (!body.empty() && body.back() == '\n') WriteOut(body);
  else WriteOut(body + "\n");
}

double Arg(const Options& o, size_t i, const char* name) {
  double v;
  if (!ParseNumber(o.args[i], v)) throw UsageError(std::string(name) + " must be a number, got \"" + o.args[i] + "\"");
  return v;
}

std::string ChunkDescription(size_t n) { return std::to_string(n) + (n == 1 ? " point" : " points"); }

constexpr size_t kJsonMaxPoints = 1000;  // x/z inputs up to this size go as JSON, larger as binary

}  // namespace

int RunHeight(const Options& o) {
  if (o.args.size() != 2) throw UsageError(o.lat_lon ? "height takes LAT LON" : "height takes X Z");
  const double a = Arg(o, 0, o.lat_lon ? "LAT" : "X"), b = Arg(o, 1, o.lat_lon ? "LON" : "Z");
  if (!o.format.empty() && o.format != "json" && o.format != "csv" && o.format != "text") {
    throw UsageError("--format for height is text, csv or json");
  }
  Http http(o);
  const std::string terrain = ResolveTerrain(http, o);
  std::string path = TerrainPath(terrain) + "/height?";
  path += o.lat_lon ? "lat=" : "x=";
  path += FormatNumber(a);
  path += o.lat_lon ? "&lon=" : "&z=";
  path += FormatNumber(b);
  Response r = http.Get(path);
  Expect200(r, http.url());
  if (o.format == "json") {
    WriteBody(r.body);
    return 0;
  }
  auto j = nlohmann::json::parse(r.body, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("height") || !j["height"].is_number()) {
    throw Failure("the server's answer has no height: " + r.body.substr(0, 200));
  }
  const double h = j["height"].get<double>();
  std::string out;
  if (o.format == "csv") {
    out = o.lat_lon ? "lat,lon,height\n" : "x,z,height\n";
    AppendNumber(out, a);
    out += ',';
    AppendNumber(out, b);
    out += ',';
  }
  AppendNumber(out, h);
  out += '\n';
  WriteOut(out);
  return 0;
}

std::vector<double> QueryHeights(Http& http, const std::string& terrain, const Points& pts, size_t chunk,
                                 bool verbose) {
  static_assert(std::endian::native == std::endian::little, "the binary protocol is little-endian");
  const size_t n = pts.size();
  const bool binary = !pts.geo && n > kJsonMaxPoints;
  const std::string path = TerrainPath(terrain) + "/heights";
  std::vector<double> heights;
  heights.reserve(n);
  size_t pos = 0;
  if (chunk == 0) chunk = 1;
  std::string body;
  while (pos < n) {
    const size_t m = std::min(chunk, n - pos);
    body.clear();
    const double* p = pts.pairs.data() + 2 * pos;
    if (binary) {
      body.resize(m * 16);
      std::memcpy(body.data(), p, m * 16);  // little-endian host (static_assert above): as is
    } else {
      body.reserve(m * (pts.geo ? 48 : 32) + 16);
      body += "{\"points\":[";
      for (size_t i = 0; i < m; ++i) {
        if (i) body += ',';
        if (pts.geo) {
          body += "{\"lat\":";
          AppendNumber(body, p[2 * i]);
          body += ",\"lon\":";
          AppendNumber(body, p[2 * i + 1]);
          body += '}';
        } else {
          body += '[';
          AppendNumber(body, p[2 * i]);
          body += ',';
          AppendNumber(body, p[2 * i + 1]);
          body += ']';
        }
      }
      body += "]}";
    }
    Response r = http.Post(path, body, binary ? "application/octet-stream" : "application/json");
    if (r.status == 413 && m > 1) {
      // Past --max-points or --max-body-mb: halve the chunk and send this part again.
      chunk = m / 2;
      if (verbose) {
        std::fprintf(stderr, "terrain-client: %s; retrying with chunks of %s\n", DescribeError(r, http.url()).c_str(),
                     ChunkDescription(chunk).c_str());
      }
      continue;
    }
    Expect200(r, http.url());
    if (binary) {
      if (r.body.size() != m * 8) {
        throw Failure("the server answered " + std::to_string(r.body.size()) + " bytes for " + ChunkDescription(m) +
                      " (expected " + std::to_string(m * 8) + ")");
      }
      const size_t old = heights.size();
      heights.resize(old + m);
      std::memcpy(heights.data() + old, r.body.data(), m * 8);
    } else {
      auto j = nlohmann::json::parse(r.body, nullptr, false);
      if (j.is_discarded() || !j.is_object() || !j.contains("heights") || !j["heights"].is_array() ||
          j["heights"].size() != m) {
        throw Failure("the server's answer is not {\"heights\": [...]} with " + ChunkDescription(m));
      }
      for (const auto& h : j["heights"]) heights.push_back(h.is_number() ? h.get<double>() : NAN);
    }
    pos += m;
  }
  return heights;
}

int RunHeights(const Options& o) {
  if (o.args.size() != 1) throw UsageError("heights takes one FILE (or - for standard input)");
  if (!o.format.empty() && o.format != "json" && o.format != "csv") throw UsageError("--format for heights is csv or json");
  const std::string& file = o.args[0];
  const std::string source = file == "-" ? "standard input" : file;
  Points pts = ParsePoints(ReadInput(file), source, o.lat_lon);
  Http http(o);
  const std::string terrain = ResolveTerrain(http, o);
  const std::vector<double> h = QueryHeights(http, terrain, pts, o.chunk, o.verbose);
  std::string out;
  if (o.format == "json") {
    out.reserve(h.size() * 20 + 16);
    out += "{\"heights\":[";
    for (size_t i = 0; i < h.size(); ++i) {
      if (i) out += ',';
      if (std::isfinite(h[i])) AppendNumber(out, h[i]);
      else out += "null";
    }
    out += "]}\n";
    WriteOut(out);
    return 0;
  }
  out.reserve(h.size() * 40 + 32);
  out += pts.geo ? "lat,lon,height\n" : "x,z,height\n";
  for (size_t i = 0; i < h.size(); ++i) {
    AppendNumber(out, pts.pairs[2 * i]);
    out += ',';
    AppendNumber(out, pts.pairs[2 * i + 1]);
    out += ',';
    if (std::isfinite(h[i])) AppendNumber(out, h[i]);
    out += '\n';
    if (out.size() > (1u << 22)) {
      WriteOut(out);
      out.clear();
    }
  }
  WriteOut(out);
  return 0;
}

int RunJsonRoute(const Options& o, const std::string& route) {
  if (o.args.size() != 1) throw UsageError(route + " takes one FILE (or - for standard input)");
  if (!o.format.empty() && o.format != "json") throw UsageError("--format for " + route + " is json");
  const std::string& file = o.args[0];
  const std::string source = file == "-" ? "standard input" : file;
  const std::string text = ReadInput(file);
  try {
    const auto parsed = nlohmann::json::parse(text);
    (void)parsed;
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    if (const size_t p = what.find("parse error"); p != std::string::npos) what = what.substr(p);
    throw Failure(source + " is not valid JSON: " + what);
  }
  Http http(o);
  const std::string terrain = ResolveTerrain(http, o);
  Response r = http.Post(TerrainPath(terrain) + "/" + route, text, "application/json");
  Expect200(r, http.url());
  WriteBody(r.body);
  return 0;
}

int RunInfo(const Options& o) {
  if (!o.args.empty()) throw UsageError("info takes no arguments (the terrain is --terrain NAME)");
  Http http(o);
  const std::string terrain = ResolveTerrain(http, o);
  Response r = http.Get(TerrainPath(terrain));
  Expect200(r, http.url());
  WriteBody(r.body);
  return 0;
}

int RunTerrains(const Options& o) {
  if (!o.args.empty()) throw UsageError("terrains takes no arguments");
  Http http(o);
  Response r = http.Get("/v1/terrains");
  Expect200(r, http.url());
  if (o.format == "json") {
    WriteBody(r.body);
    return 0;
  }
  auto j = nlohmann::json::parse(r.body, nullptr, false);
  if (j.is_discarded() || !j.contains("terrains") || !j["terrains"].is_array()) throw Failure("not a terrain list");
  std::string out;
  for (const auto& t : j["terrains"])
    if (t.contains("name") && t["name"].is_string()) out += t["name"].get<std::string>() + "\n";
  WriteOut(out);
  return 0;
}

}  // namespace tc
