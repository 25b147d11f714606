#include "api/preview_handlers.h"

#include <algorithm>
#include <bit>
#include <map>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "api/json_number.h"
#include "core/hillshade.h"

namespace terrain::api {
namespace {

using nlohmann::json;

ApiResponse Error(ErrorCode code, std::string message) { return ErrorResponse({code, std::move(message)}); }

// The query parameters of one route: each at most once, none unknown.
std::optional<ApiError> ReadParams(const QueryParams* query, std::initializer_list<std::string_view> known,
                                   std::map<std::string, std::string, std::less<>>* out) {
  if (query == nullptr) return std::nullopt;
  for (const auto& [key, value] : *query) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      return ApiError{ErrorCode::kInvalidParameter,
                      "unknown query parameter " + JsonQuote(key) + "; this route takes " + list};
    }
    if (!out->emplace(key, value).second) return ApiError{ErrorCode::kInvalidParameter, key + " is given more than once"};
  }
  return std::nullopt;
}

std::optional<ApiError> ParseNumber(std::string_view key, std::string_view text, double* out) {
  const std::optional<double> v = ParseJsonNumber(text);
  if (!v || !std::isfinite(*v)) {
    return ApiError{ErrorCode::kInvalidParameter, std::string(key) +
                                                      " must be a finite number written as in JSON, got " +
                                                      JsonQuote(text)};
  }
  *out = *v;
  return std::nullopt;
}

std::optional<ApiError> ParseInt(std::string_view key, std::string_view text, int64_t lo, int64_t hi, int64_t* out) {
  double v;
  if (auto e = ParseNumber(key, text, &v)) return e;
  if (v != std::floor(v) || v < double(lo) || v > double(hi)) {
    return ApiError{ErrorCode::kInvalidParameter, std::string(key) + " must be a whole number from " +
                                                      std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                                                      JsonQuote(text)};
  }
  *out = int64_t(v);
  return std::nullopt;
}

// bbox=min_x,min_z,max_x,max_z in local units; the whole terrain when absent.
std::optional<ApiError> ParseBbox(const std::map<std::string, std::string, std::less<>>& params,
                                  const Surface& surface, Bounds* out) {
  *out = surface.bounds();
  const auto it = params.find("bbox");
  if (it == params.end()) return std::nullopt;
  const std::string& text = it->second;
  double v[4];
  size_t pos = 0;
  for (int k = 0; k < 4; ++k) {
    const size_t comma = k < 3 ? text.find(',', pos) : std::string::npos;
    if (k < 3 && comma == std::string::npos) {
      return ApiError{ErrorCode::kInvalidParameter,
                      "bbox must be four numbers min_x,min_z,max_x,max_z, got " + JsonQuote(text)};
    }
    const std::string_view part = std::string_view(text).substr(pos, comma == std::string::npos ? std::string::npos
                                                                                               : comma - pos);
    if (auto e = ParseNumber("bbox", part, &v[k])) return e;
    pos = comma + 1;
  }
  if (!(v[0] < v[2]) || !(v[1] < v[3])) {
    return ApiError{ErrorCode::kInvalidParameter, "bbox must have min_x < max_x and min_z < max_z (order: "
                                                  "min_x,min_z,max_x,max_z), got " + JsonQuote(text)};
  }
  *out = {v[0], v[2], v[1], v[3]};
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// GLB: a 12-byte header ("glTF", version 2, total length), a JSON chunk
// (padded with spaces to 4 bytes) and a BIN chunk (padded with zeros).

void AppendU32(std::string& out, uint32_t v) {
  const char b[4] = {char(v & 0xff), char((v >> 8) & 0xff), char((v >> 16) & 0xff), char((v >> 24) & 0xff)};
  out.append(b, 4);
}

template <typename T>
void AppendLittleEndian(std::string& bin, const std::vector<T>& values) {
  static_assert(std::endian::native == std::endian::little, "the GLB writer assumes a little-endian host");
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

}  // namespace

std::string WriteGlb(const ExportedMesh& mesh, const std::string& name) {
  const size_t n = mesh.positions.size() / 3;
  std::string bin;
  bin.reserve(mesh.positions.size() * 8 + mesh.indices.size() * 4);
  AppendLittleEndian(bin, mesh.positions);
  const size_t normals_offset = bin.size();
  AppendLittleEndian(bin, mesh.normals);
  const size_t indices_offset = bin.size();
  AppendLittleEndian(bin, mesh.indices);
  const size_t bin_length = bin.size();
  while (bin.size() % 4) bin.push_back('\0');

  json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "terrain-server"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes",
       {{{"name", name},
         {"mesh", 0},
         // Vertex positions are relative to this point, so float32 keeps
         // their precision; readers add it (in double) to get (x, y, -z).
         {"translation", {mesh.origin[0], mesh.origin[1], mesh.origin[2]}}}}},
      {"meshes",
       {{{"name", name},
         {"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"mode", 4}}}}}}},
      {"buffers", {{{"byteLength", bin_length}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", normals_offset}, {"target", 34962}},
        {{"buffer", 0}, {"byteOffset", normals_offset}, {"byteLength", indices_offset - normals_offset},
         {"target", 34962}},
        {{"buffer", 0}, {"byteOffset", indices_offset}, {"byteLength", bin_length - indices_offset},
         {"target", 34963}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"},
         {"min", {mesh.pos_min[0], mesh.pos_min[1], mesh.pos_min[2]}},
         {"max", {mesh.pos_max[0], mesh.pos_max[1], mesh.pos_max[2]}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5125}, {"count", mesh.indices.size()}, {"type", "SCALAR"}}}},
      {"extras",
       {{"terrain", name},
        {"frame", "glTF: (x, y, -z) of the terrain's local space; x east, y up, +z south"},
        {"step", mesh.step},
        {"grid_rows", mesh.grid_rows},
        {"grid_cols", mesh.grid_cols}}},
  };
  std::string text = doc.dump();
  while (text.size() % 4) text.push_back(' ');

  std::string out;
  out.reserve(12 + 8 + text.size() + 8 + bin.size());
  AppendU32(out, 0x46546C67);  // "glTF"
  AppendU32(out, 2);
  AppendU32(out, uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  AppendU32(out, uint32_t(text.size()));
  AppendU32(out, 0x4E4F534A);  // "JSON"
  out += text;
  AppendU32(out, uint32_t(bin.size()));
  AppendU32(out, 0x004E4942);  // "BIN\0"
  out += bin;
  return out;
}

std::string WriteObj(const ExportedMesh& mesh, const std::string& name) {
  const size_t n = mesh.positions.size() / 3;
  std::string out;
  out.reserve(n * 90 + mesh.indices.size() * 12 + 256);
  out += "# terrain-server mesh export of terrain " + name + ", step " + std::to_string(mesh.step) + ", " +
         std::to_string(mesh.grid_rows) + " x " + std::to_string(mesh.grid_cols) + " vertices\n";
  out += "# frame: (x, y, -z) of the terrain's local space; x east, y up, +z south; faces CCW seen from +y\n";
  out += "o " + name + "\n";
  char line[128];
  for (size_t v = 0; v < n; ++v) {
    out += "v ";
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      AppendJsonNumber(out, mesh.positions_exact[3 * v + k]);
    }
    out += '\n';
  }
  for (size_t v = 0; v < n; ++v) {
    const int len = std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", double(mesh.normals[3 * v]),
                                  double(mesh.normals[3 * v + 1]), double(mesh.normals[3 * v + 2]));
    out.append(line, size_t(len));
  }
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t] + 1, b = mesh.indices[t + 1] + 1, c = mesh.indices[t + 2] + 1;
    const int len = std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
    out.append(line, size_t(len));
  }
  return out;
}

ApiResponse HandleMesh(const Terrain& terrain, const ApiRequest& request, const ServiceConfig& config) {
  std::map<std::string, std::string, std::less<>> params;
  if (auto e = ReadParams(request.query, {"bbox", "step", "format"}, &params)) return ErrorResponse(*e);
  const Surface& surface = terrain.surface;
  Bounds bbox;
  if (auto e = ParseBbox(params, surface, &bbox)) return ErrorResponse(*e);
  int64_t step = 1;
  if (auto it = params.find("step"); it != params.end()) {
    if (auto e = ParseInt("step", it->second, 1, 1 << 20, &step)) return ErrorResponse(*e);
  }
  std::string format = "glb";
  if (auto it = params.find("format"); it != params.end()) format = it->second;
  if (format != "glb" && format != "obj") {
    return Error(ErrorCode::kInvalidParameter, "format must be glb or obj, got " + JsonQuote(format));
  }
  SampleRange range;
  if (!SampleRangeForBounds(surface, bbox, &range)) {
    const Bounds b = surface.bounds();
    return Error(ErrorCode::kInvalidParameter,
                 "bbox does not overlap terrain " + JsonQuote(terrain.name) + ", which covers x " +
                     JsonNumberText(b.min_x) + " to " + JsonNumberText(b.max_x) + " and z " +
                     JsonNumberText(b.min_z) + " to " + JsonNumberText(b.max_z));
  }
  const int64_t vertices = MeshVertexCount(range, step);
  // uint32 indices: never past 2^32 vertices, whatever --max-points says.
  if (vertices > int64_t(config.max_points) || vertices >= (int64_t(1) << 32)) {
    const int64_t cells = (range.row1 - range.row0 + 1) * (range.col1 - range.col0 + 1);
    const int64_t need = int64_t(std::ceil(std::sqrt(double(cells) / double(std::max<size_t>(config.max_points, 1)))));
    return Error(ErrorCode::kTooManyPoints,
                 "this mesh has " + std::to_string(vertices) + " vertices, more than this server's limit of " +
                     std::to_string(config.max_points) + " (--max-points); use a smaller bbox or step=" +
                     std::to_string(std::max<int64_t>(need + 1, step + 1)) + " or more");
  }
  const ExportedMesh mesh = BuildMesh(surface, range, step);
  if (mesh.indices.empty()) {
    return Error(ErrorCode::kNoData, "the terrain has no data in this bbox (every triangle touches a hole)");
  }
  ApiResponse r;
  if (format == "glb") {
    r.content_type = "model/gltf-binary";
    r.body = WriteGlb(mesh, terrain.name);
  } else {
    r.content_type = "model/obj; charset=utf-8";
    r.body = WriteObj(mesh, terrain.name);
  }
  r.points = size_t(vertices);
  return r;
}

namespace {

// What a hillshade request asks for, checked.
struct HillshadeRequest {
  Bounds bbox;
  int64_t width = 512, height = 0;
  Light light;  // azimuth 315, altitude 45 unless given
  bool tint = false;  // color=elevation
  // Metres per local unit at the bbox's centre: shading (and the default
  // height's aspect) in metres, for grids in degrees too.
  MetricScale metric;
};

// The query of GET .../hillshade.png, or the first thing wrong with it (in
// this order: unknown or repeated parameters, bbox, width, height, color,
// azimuth, altitude, then the --max-points limit on width * height).
std::optional<ApiError> ParseHillshadeRequest(const Terrain& terrain, const ApiRequest& request,
                                              const ServiceConfig& config, HillshadeRequest* out) {
  std::map<std::string, std::string, std::less<>> params;
  if (auto e = ReadParams(request.query, {"width", "height", "bbox", "color", "azimuth", "altitude"}, &params)) {
    return e;
  }
  Bounds& bbox = out->bbox;
  if (auto e = ParseBbox(params, terrain.surface, &bbox)) return e;
  constexpr int64_t kMaxSide = 16384;
  if (auto it = params.find("width"); it != params.end()) {
    if (auto e = ParseInt("width", it->second, 1, kMaxSide, &out->width)) return e;
  }
  const double cx = 0.5 * (bbox.min_x + bbox.max_x), cz = 0.5 * (bbox.min_z + bbox.max_z);
  const MetricScale metric = terrain.frame ? terrain.frame->ScaleAt(cx, cz) : MetricScale{};
  out->metric = metric;
  if (auto it = params.find("height"); it != params.end()) {
    if (auto e = ParseInt("height", it->second, 1, kMaxSide, &out->height)) return e;
  } else {
    const double aspect = ((bbox.max_z - bbox.min_z) * metric.z) / ((bbox.max_x - bbox.min_x) * metric.x);
    out->height = std::clamp<int64_t>(int64_t(std::lround(double(out->width) * aspect)), 1, kMaxSide);
  }
  if (auto it = params.find("color"); it != params.end()) {
    if (it->second != "gray" && it->second != "elevation") {
      return ApiError{ErrorCode::kInvalidParameter, "color must be gray or elevation, got " + JsonQuote(it->second)};
    }
    out->tint = it->second == "elevation";
  }
  if (auto it = params.find("azimuth"); it != params.end()) {
    if (auto e = ParseNumber("azimuth", it->second, &out->light.azimuth_deg)) return e;
  }
  if (auto it = params.find("altitude"); it != params.end()) {
    if (auto e = ParseNumber("altitude", it->second, &out->light.altitude_deg)) return e;
    if (out->light.altitude_deg < 0 || out->light.altitude_deg > 90) {
      return ApiError{ErrorCode::kInvalidParameter, "altitude must be from 0 to 90 degrees"};
    }
  }
  const int64_t pixels = out->width * out->height;
  if (pixels > int64_t(config.max_points)) {
    return ApiError{ErrorCode::kTooManyPoints, "a " + std::to_string(out->width) + " x " +
                                                   std::to_string(out->height) + " image is " +
                                                   std::to_string(pixels) +
                                                   " pixels, more than this server's limit of " +
                                                   std::to_string(config.max_points) + " (--max-points)"};
  }
  return std::nullopt;
}

// width x height straight-alpha RGBA bytes as a PNG, written by OpenImageIO
// into memory.
std::optional<ApiError> EncodePng(const std::vector<uint8_t>& rgba, int width, int height, std::string* out) {
  std::vector<unsigned char> png;
  OIIO::Filesystem::IOVecOutput proxy(png);
  auto writer = OIIO::ImageOutput::create("png");
  if (!writer) return ApiError{ErrorCode::kInternal, "OpenImageIO has no PNG writer: " + OIIO::geterror()};
  OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // our alpha is straight, as PNG's is
  spec.attribute("png:compressionLevel", 3);
  if (!writer->set_ioproxy(&proxy) || !writer->open("hillshade.png", spec) ||
      !writer->write_image(OIIO::TypeDesc::UINT8, rgba.data()) || !writer->close()) {
    return ApiError{ErrorCode::kInternal, "the PNG could not be written: " + writer->geterror()};
  }
  out->assign(reinterpret_cast<const char*>(png.data()), png.size());
  return std::nullopt;
}

}  // namespace

ApiResponse HandleHillshade(const Terrain& terrain, const ApiRequest& request, const ServiceConfig& config) {
  HillshadeRequest q;
  if (auto e = ParseHillshadeRequest(terrain, request, config, &q)) return ErrorResponse(*e);
  const int width = int(q.width), height = int(q.height);  // at most 16384 each
  const std::vector<uint8_t> rgba = ShadeRelief(terrain.surface, q.bbox, width, height, q.light, q.metric, q.tint);
  ApiResponse r;
  if (auto e = EncodePng(rgba, width, height, &r.body)) return ErrorResponse(*e);
  r.content_type = "image/png";
  r.points = size_t(q.width * q.height);
  return r;
}

}  // namespace terrain::api
