#include "io/manifest.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/text.h"
#include "io/file_check.h"

namespace terrain {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

// A manifest larger than this is not a manifest (likely a heightmap named by
// mistake); refuse it before reading it all into memory.
constexpr std::uintmax_t kMaxManifestBytes = 16u << 20;
// Caps that keep a hostile manifest from allocating absurd slot tables; the
// core's own limit (2^31 samples a side) is checked here too for early errors.
constexpr int64_t kMaxTileSlots = int64_t(1) << 22;
constexpr int64_t kMaxWorldSide = int64_t(1) << 31;

// Builds the one-line messages of one manifest: "<manifest>: <what>".
class Checker {
 public:
  explicit Checker(std::string manifest_path) : path_(std::move(manifest_path)) {}

  Status Error(const std::string& what) const { return InvalidArgument(path_ + ": " + what); }

  // Fails on any key of `obj` not in `allowed`, naming it and listing the
  // allowed ones. `where` is the object's key path ("" for the top level).
  Status OnlyKeys(const Json& obj, const std::string& where,
                  std::initializer_list<std::string_view> allowed) const {
    for (const auto& item : obj.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      return Error("unknown key \"" + item.key() + "\"" + (where.empty() ? "" : " in " + where) +
                   " (allowed: " + list + ")");
    }
    return Status::Ok();
  }

  Status WrongType(const std::string& key, const char* expected, const Json& found) const {
    return Error(key + " must be " + expected + ", got " + found.type_name());
  }

  Status Number(const Json& v, const std::string& key, double* out) const {
    if (!v.is_number()) return WrongType(key, "a number", v);
    const double d = v.get<double>();
    if (!std::isfinite(d)) return Error(key + " must be a finite number");
    *out = d;
    return Status::Ok();
  }

  Status PositiveNumber(const Json& v, const std::string& key, double* out) const {
    TERRAIN_RETURN_IF_ERROR(Number(v, key, out));
    if (!(*out > 0)) return Error(key + " must be > 0, got " + v.dump());
    return Status::Ok();
  }

  // An integer in [lo, hi]. 3.0 counts as 3; 3.5 does not.
  Status Integer(const Json& v, const std::string& key, int64_t lo, int64_t hi, int* out) const {
    if (!v.is_number()) return WrongType(key, "an integer", v);
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::floor(d) != d) return Error(key + " must be an integer, got " + v.dump());
    if (d < double(lo) || d > double(hi)) {
      return Error(key + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + v.dump());
    }
    *out = v.is_number_float() ? int(d) : v.get<int>();
    return Status::Ok();
  }

  Status Bool(const Json& v, const std::string& key, bool* out) const {
    if (!v.is_boolean()) return WrongType(key, "true or false", v);
    *out = v.get<bool>();
    return Status::Ok();
  }

  Status String(const Json& v, const std::string& key, std::string* out) const {
    if (!v.is_string()) return WrongType(key, "a string", v);
    *out = v.get<std::string>();
    return Status::Ok();
  }

  // A string that must be one of `choices`; returns its index.
  Status Choice(const Json& v, const std::string& key, std::initializer_list<std::string_view> choices,
                size_t* index) const {
    std::string s;
    TERRAIN_RETURN_IF_ERROR(String(v, key, &s));
    std::string list;
    size_t i = 0;
    for (std::string_view c : choices) {
      if (s == c) { *index = i; return Status::Ok(); }
      list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
      ++i;
    }
    return Error(key + " must be one of " + list + ", got \"" + s + "\"");
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

bool ValidName(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
  });
}

std::string ResolvePath(const std::string& manifest_path, const std::string& file) {
  // operator/ keeps an absolute `file` as it is.
  return (fs::path(manifest_path).parent_path() / fs::path(file)).lexically_normal().string();
}

// Replaces every {row} and {col} in `pattern`.
std::string ExpandPattern(const std::string& pattern, int row, int col) {
  std::string out;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern.compare(i, 5, "{row}") == 0) { out += std::to_string(row); i += 5; }
    else if (pattern.compare(i, 5, "{col}") == 0) { out += std::to_string(col); i += 5; }
    else out += pattern[i++];
  }
  return out;
}

Status ParseSpacing(const Checker& ck, const Json& v, Manifest* m) {
  if (v.is_array()) {
    if (v.size() != 2) return ck.Error("cell_spacing must be a number or [dx, dz], got an array of " +
                                       std::to_string(v.size()));
    TERRAIN_RETURN_IF_ERROR(ck.PositiveNumber(v[0], "cell_spacing[0]", &m->spacing_x));
    return ck.PositiveNumber(v[1], "cell_spacing[1]", &m->spacing_z);
  }
  if (!v.is_number()) return ck.WrongType("cell_spacing", "a number or [dx, dz]", v);
  TERRAIN_RETURN_IF_ERROR(ck.PositiveNumber(v, "cell_spacing", &m->spacing_x));
  m->spacing_z = m->spacing_x;
  return Status::Ok();
}

Status ParseOrigin(const Checker& ck, const Json& v, Manifest* m) {
  if (v.is_string()) {
    if (v.get<std::string>() != "center") {
      return ck.Error("origin must be \"center\" or {\"x\": X, \"z\": Z}, got \"" + v.get<std::string>() + "\"");
    }
    return Status::Ok();
  }
  if (!v.is_object()) return ck.WrongType("origin", "\"center\" or {\"x\": X, \"z\": Z}", v);
  TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(v, "origin", {"x", "z"}));
  if (!v.contains("x") || !v.contains("z")) return ck.Error("origin needs both \"x\" and \"z\"");
  double x = 0, z = 0;
  TERRAIN_RETURN_IF_ERROR(ck.Number(v["x"], "origin.x", &x));
  TERRAIN_RETURN_IF_ERROR(ck.Number(v["z"], "origin.z", &z));
  m->origin_x = x;
  m->origin_z = z;
  return Status::Ok();
}

Status ParseHeight(const Checker& ck, const Json& v, Manifest* m) {
  if (!v.is_object()) return ck.WrongType("height", "an object", v);
  TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(v, "height", {"scale", "offset", "normalize", "nodata"}));
  HeightEncoding& e = m->encoding;
  if (v.contains("scale")) TERRAIN_RETURN_IF_ERROR(ck.Number(v["scale"], "height.scale", &e.scale));
  if (v.contains("offset")) TERRAIN_RETURN_IF_ERROR(ck.Number(v["offset"], "height.offset", &e.offset));
  if (v.contains("normalize")) TERRAIN_RETURN_IF_ERROR(ck.Bool(v["normalize"], "height.normalize", &e.normalize));
  if (v.contains("nodata") && !v["nodata"].is_null()) {
    double nodata = 0;
    if (!v["nodata"].is_number()) return ck.WrongType("height.nodata", "null or a number", v["nodata"]);
    TERRAIN_RETURN_IF_ERROR(ck.Number(v["nodata"], "height.nodata", &nodata));
    e.nodata = nodata;
  }
  return Status::Ok();
}

Status ParseRaw(const Checker& ck, const Json& v, Manifest* m) {
  if (!v.is_object()) return ck.WrongType("raw", "an object", v);
  TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(v, "raw", {"type", "width", "height"}));
  if (!v.contains("type")) return ck.Error("raw needs \"type\" (u8, u16le, u16be, i16le, i16be or f32le)");
  size_t type = 0;
  TERRAIN_RETURN_IF_ERROR(ck.Choice(v["type"], "raw.type", {"u8", "u16le", "u16be", "i16le", "i16be", "f32le"}, &type));
  RawFormat raw;
  raw.type = RawFormat::Type(type);  // Same order as the enum.
  constexpr int64_t kMaxInt = std::numeric_limits<int>::max();
  if (v.contains("width")) {
    int w = 0;
    TERRAIN_RETURN_IF_ERROR(ck.Integer(v["width"], "raw.width", 1, kMaxInt, &w));
    raw.width = w;
  }
  if (v.contains("height")) {
    int h = 0;
    TERRAIN_RETURN_IF_ERROR(ck.Integer(v["height"], "raw.height", 1, kMaxInt, &h));
    raw.height = h;
  }
  m->raw = raw;
  return Status::Ok();
}

Status ParseGeo(const Checker& ck, const Json& v, Manifest* m) {
  if (!v.is_object()) return ck.WrongType("geo", "an object", v);
  if (!v.contains("type")) return ck.Error("geo needs \"type\" (\"enu\", \"utm\" or \"geographic\")");
  size_t type = 0;
  TERRAIN_RETURN_IF_ERROR(ck.Choice(v["type"], "geo.type", {"enu", "utm", "geographic"}, &type));
  GeoSpec g;
  switch (type) {
    case 0: {
      g.type = GeoSpec::Type::kEnu;
      TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(v, "geo (enu)", {"type", "lat", "lon", "height"}));
      if (!v.contains("lat") || !v.contains("lon")) return ck.Error("geo (enu) needs \"lat\" and \"lon\"");
      TERRAIN_RETURN_IF_ERROR(ck.Number(v["lat"], "geo.lat", &g.lat_deg));
      TERRAIN_RETURN_IF_ERROR(ck.Number(v["lon"], "geo.lon", &g.lon_deg));
      if (v.contains("height")) TERRAIN_RETURN_IF_ERROR(ck.Number(v["height"], "geo.height", &g.height_m));
      if (std::fabs(g.lat_deg) > 90) return ck.Error("geo.lat must be in -90..90, got " + v["lat"].dump());
      if (std::fabs(g.lon_deg) > 180) return ck.Error("geo.lon must be in -180..180, got " + v["lon"].dump());
      break;
    }
    case 1: {
      g.type = GeoSpec::Type::kUtm;
      TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(v, "geo (utm)", {"type", "zone", "north"}));
      if (!v.contains("zone") || !v.contains("north")) return ck.Error("geo (utm) needs \"zone\" and \"north\"");
      TERRAIN_RETURN_IF_ERROR(ck.Integer(v["zone"], "geo.zone", 1, 60, &g.zone));
      TERRAIN_RETURN_IF_ERROR(ck.Bool(v["north"], "geo.north", &g.north));
      break;
    }
    default:
      g.type = GeoSpec::Type::kGeographic;
      TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(v, "geo (geographic)", {"type"}));
      break;
  }
  m->geo = g;
  return Status::Ok();
}

Status ParseTiles(const Checker& ck, const Json& v, Manifest* m) {
  if (!v.is_object()) return ck.WrongType("tiles", "an object", v);
  TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(v, "tiles", {"size", "rows", "cols", "pattern", "files"}));
  for (const char* key : {"size", "rows", "cols"}) {
    if (!v.contains(key)) return ck.Error(std::string("tiles needs \"") + key + "\"");
  }
  constexpr int64_t kMaxInt = std::numeric_limits<int>::max();
  TERRAIN_RETURN_IF_ERROR(ck.Integer(v["size"], "tiles.size", 2, kMaxInt, &m->tile_size));
  TERRAIN_RETURN_IF_ERROR(ck.Integer(v["rows"], "tiles.rows", 1, kMaxInt, &m->tile_rows));
  TERRAIN_RETURN_IF_ERROR(ck.Integer(v["cols"], "tiles.cols", 1, kMaxInt, &m->tile_cols));
  const int64_t slots = int64_t(m->tile_rows) * m->tile_cols;
  if (slots > kMaxTileSlots) {
    return ck.Error("tiles.rows x tiles.cols is " + std::to_string(slots) + " tiles, at most " +
                    std::to_string(kMaxTileSlots));
  }
  const int64_t side_rows = int64_t(m->tile_rows) * (m->tile_size - 1) + 1;
  const int64_t side_cols = int64_t(m->tile_cols) * (m->tile_size - 1) + 1;
  if (side_rows > kMaxWorldSide || side_cols > kMaxWorldSide) {
    return ck.Error("the world would be " + std::to_string(side_rows) + " x " + std::to_string(side_cols) +
                    " samples, at most 2^31 a side");
  }

  const bool has_pattern = v.contains("pattern"), has_files = v.contains("files");
  if (has_pattern == has_files) return ck.Error("tiles needs exactly one of \"pattern\" and \"files\"");

  if (has_pattern) {
    std::string pattern;
    TERRAIN_RETURN_IF_ERROR(ck.String(v["pattern"], "tiles.pattern", &pattern));
    // Each slot must get its own file: a placeholder may only be left out
    // along a dimension of one tile.
    if (m->tile_rows > 1 && pattern.find("{row}") == std::string::npos) {
      return ck.Error("tiles.pattern \"" + pattern + "\" needs a {row} placeholder (tiles.rows is " +
                      std::to_string(m->tile_rows) + ")");
    }
    if (m->tile_cols > 1 && pattern.find("{col}") == std::string::npos) {
      return ck.Error("tiles.pattern \"" + pattern + "\" needs a {col} placeholder (tiles.cols is " +
                      std::to_string(m->tile_cols) + ")");
    }
    const std::string probe = ExpandPattern(pattern, 0, 0);
    if (probe.empty() || probe.find_first_of("{}") != std::string::npos) {
      return ck.Error("tiles.pattern \"" + pattern + "\" may only use the placeholders {row} and {col}");
    }
    m->tiles.reserve(size_t(slots));
    for (int r = 0; r < m->tile_rows; ++r) {
      for (int c = 0; c < m->tile_cols; ++c) {
        m->tiles.push_back({r, c, ResolvePath(ck.path(), ExpandPattern(pattern, r, c))});
      }
    }
    return Status::Ok();
  }

  const Json& files = v["files"];
  if (!files.is_array()) return ck.WrongType("tiles.files", "an array", files);
  if (files.empty()) return ck.Error("tiles.files is empty: a terrain needs at least one tile");
  std::vector<bool> seen(size_t(slots), false);
  for (size_t i = 0; i < files.size(); ++i) {
    const Json& f = files[i];
    const std::string where = "tiles.files[" + std::to_string(i) + "]";
    if (!f.is_object()) return ck.WrongType(where, "an object {\"row\", \"col\", \"file\"}", f);
    TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(f, where, {"row", "col", "file"}));
    for (const char* key : {"row", "col", "file"}) {
      if (!f.contains(key)) return ck.Error(where + " needs \"" + key + "\"");
    }
    TileRef ref;
    TERRAIN_RETURN_IF_ERROR(ck.Integer(f["row"], where + ".row", 0, m->tile_rows - 1, &ref.row));
    TERRAIN_RETURN_IF_ERROR(ck.Integer(f["col"], where + ".col", 0, m->tile_cols - 1, &ref.col));
    std::string file;
    TERRAIN_RETURN_IF_ERROR(ck.String(f["file"], where + ".file", &file));
    if (file.empty()) return ck.Error(where + ".file is empty");
    const size_t slot = size_t(ref.row) * size_t(m->tile_cols) + size_t(ref.col);
    if (seen[slot]) {
      return ck.Error(where + " names tile (row " + std::to_string(ref.row) + ", col " + std::to_string(ref.col) +
                      ") a second time");
    }
    seen[slot] = true;
    ref.path = ResolvePath(ck.path(), file);
    m->tiles.push_back(std::move(ref));
  }
  return Status::Ok();
}

// Parses with a callback that records the first duplicated key of any object:
// nlohmann keeps the last one silently, which would hide a typo'd manifest.
Result<Json> ParseJson(const Checker& ck, const std::string& text) {
  std::vector<std::set<std::string>> open_objects;
  std::string duplicate;
  auto callback = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start: open_objects.emplace_back(); break;
      case Json::parse_event_t::object_end: if (!open_objects.empty()) open_objects.pop_back(); break;
      case Json::parse_event_t::key:
        if (!open_objects.empty() && !open_objects.back().insert(parsed.get<std::string>()).second &&
            duplicate.empty()) {
          duplicate = parsed.get<std::string>();
        }
        break;
      default: break;
    }
    return true;
  };
  Json doc;
  try {
    doc = Json::parse(text, callback, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    // what() is "[json.exception.parse_error.101] parse error at line L, column C: ...".
    std::string what = e.what();
    if (const size_t p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::string hint;
    if (e.byte >= 1 && e.byte <= text.size() && text[e.byte - 1] == '/') {
      hint = " (comments are not allowed: a manifest is plain JSON)";
    }
    return ck.Error("invalid JSON at byte " + std::to_string(e.byte) + ": " + what + hint);
  } catch (const Json::out_of_range& e) {
    // Thrown for a number beyond double's range (1e400): non-finite numbers
    // are refused like any other invalid value.
    std::string what = e.what();
    if (const size_t p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    return ck.Error("invalid JSON: " + what + " (numbers must be finite)");
  }
  if (!duplicate.empty()) return ck.Error("duplicate key \"" + duplicate + "\"");
  return doc;
}

Result<Manifest> ParseDocument(const Checker& ck, const Json& doc) {
  if (!doc.is_object()) return ck.WrongType("the manifest", "a JSON object", doc);
  TERRAIN_RETURN_IF_ERROR(ck.OnlyKeys(doc, "", {"name", "cell_spacing", "origin", "rows_run", "triangulation",
                                                "height", "tiles", "file", "raw", "geo"}));
  Manifest m;
  m.manifest_path = ck.path();

  if (!doc.contains("name")) return ck.Error("missing \"name\"");
  TERRAIN_RETURN_IF_ERROR(ck.String(doc["name"], "name", &m.name));
  if (!ValidName(m.name)) {
    return ck.Error("name \"" + m.name + "\" must be 1 to 64 characters of a-z, 0-9, '_' and '-'");
  }
  if (!doc.contains("cell_spacing")) return ck.Error("missing \"cell_spacing\"");
  TERRAIN_RETURN_IF_ERROR(ParseSpacing(ck, doc["cell_spacing"], &m));
  if (doc.contains("origin")) TERRAIN_RETURN_IF_ERROR(ParseOrigin(ck, doc["origin"], &m));
  if (doc.contains("rows_run")) {
    size_t i = 0;
    TERRAIN_RETURN_IF_ERROR(ck.Choice(doc["rows_run"], "rows_run", {"south", "north"}, &i));
    m.rows_run_north = i == 1;
  }
  if (doc.contains("triangulation")) {
    size_t i = 0;
    TERRAIN_RETURN_IF_ERROR(ck.Choice(doc["triangulation"], "triangulation", {"bc", "ad", "alternating"}, &i));
    m.triangulation = i == 0 ? Triangulation::kBC : i == 1 ? Triangulation::kAD : Triangulation::kAlternating;
  }
  if (doc.contains("height")) TERRAIN_RETURN_IF_ERROR(ParseHeight(ck, doc["height"], &m));
  if (doc.contains("raw")) TERRAIN_RETURN_IF_ERROR(ParseRaw(ck, doc["raw"], &m));
  if (doc.contains("geo")) TERRAIN_RETURN_IF_ERROR(ParseGeo(ck, doc["geo"], &m));

  const bool has_tiles = doc.contains("tiles"), has_file = doc.contains("file");
  if (has_tiles == has_file) return ck.Error("give exactly one of \"file\" and \"tiles\"");
  if (has_file) {
    std::string file;
    TERRAIN_RETURN_IF_ERROR(ck.String(doc["file"], "file", &file));
    if (file.empty()) return ck.Error("file is empty");
    m.tiles.push_back({0, 0, ResolvePath(ck.path(), file)});
  } else {
    TERRAIN_RETURN_IF_ERROR(ParseTiles(ck, doc["tiles"], &m));
  }

  if (m.geo && m.geo->type != GeoSpec::Type::kEnu && !m.origin_x) {
    return ck.Error(std::string("geo type \"") + (m.geo->type == GeoSpec::Type::kUtm ? "utm" : "geographic") +
                    "\" needs an explicit origin {\"x\": ..., \"z\": ...} (position of sample (0, 0))");
  }
  if (!m.raw) {
    for (const TileRef& t : m.tiles) {
      if (IsRawPath(t.path)) {
        return ck.Error("tile " + t.path + " is a RAW file but the manifest has no \"raw\" section "
                        "(e.g. \"raw\": {\"type\": \"u16le\"})");
      }
    }
  }
  return m;
}

}  // namespace

Result<Manifest> ParseManifest(const std::string& json_text, const std::string& manifest_path) {
  const Checker ck(manifest_path);
  try {
    Result<Json> doc = ParseJson(ck, json_text);
    if (!doc.ok()) return doc.status();
    return ParseDocument(ck, *doc);
  } catch (const std::exception& e) {
    // Every access above is type-checked first; this is a last line of defence
    // (e.g. out of memory) so that no input makes the loader throw.
    return ck.Error(std::string("cannot parse manifest: ") + e.what());
  }
}

Result<Manifest> ReadManifest(const std::string& path) {
  TERRAIN_RETURN_IF_ERROR(CheckRegularFile(path, "manifest file"));
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return Unavailable(path + ": cannot read: " + ec.message());
  if (size > kMaxManifestBytes) {
    return InvalidArgument(path + ": " + std::to_string(size) + " bytes is too large for a manifest");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Unavailable(path + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Unavailable(path + ": read error");
  return ParseManifest(text.str(), path);
}

bool IsRawPath(const std::string& path) {
  const std::string ext = LowerAscii(fs::path(path).extension().string());
  return ext == ".raw" || ext == ".r16" || ext == ".r32" || ext == ".bin" || ext == ".hgt";
}

}  // namespace terrain
