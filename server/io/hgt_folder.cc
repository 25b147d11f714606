#include "io/hgt_folder.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include "core/text.h"
#include "io/file_check.h"

namespace terrain {
namespace {

namespace fs = std::filesystem;

constexpr int kOneArcSecond = 3601;    // samples a side
constexpr int kThreeArcSecond = 1201;  // samples a side
constexpr std::uintmax_t kOneArcSecondBytes = 2ull * kOneArcSecond * kOneArcSecond;
constexpr std::uintmax_t kThreeArcSecondBytes = 2ull * kThreeArcSecond * kThreeArcSecond;
constexpr double kSrtmVoid = -32768.0;


// By name alone: an entry named like a tile that is not a readable file (a
// dangling link, a FIFO) is then an error naming it, not a silent hole.
bool IsHgtFile(const fs::directory_entry& entry) { return LowerAscii(entry.path().extension().string()) == ".hgt"; }

// The folder's own name, also for "data/srtm/", "." and "..".
std::string FolderName(const std::string& folder) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(folder), ec);
  if (ec) p = fs::path(folder);
  p = p.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // a trailing separator
  return p.filename().string();
}

struct HgtFile {
  std::string path;
  int lat = 0, lon = 0;  // south-west corner
  int size = 0;          // samples a side
};

bool Digits(const std::string& s, size_t pos, size_t n, int* out) {
  int v = 0;
  for (size_t i = pos; i < pos + n; ++i) {
    if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    v = v * 10 + (s[i] - '0');
  }
  *out = v;
  return true;
}

// N36W085 (optionally followed by ".anything") -> lat 36, lon -85.
Status ParseTileName(const std::string& path, HgtFile* f) {
  const std::string stem = fs::path(path).stem().string();
  const auto bad = [&](const std::string& why) {
    return InvalidArgument(path + ": " + why +
                           " (an SRTM tile is named by its south-west corner, N or S and 2 digits of latitude, "
                           "E or W and 3 digits of longitude, e.g. N36W085.hgt)");
  };
  const char ns = char(std::toupper(static_cast<unsigned char>(stem.empty() ? ' ' : stem[0])));
  const char ew = char(std::toupper(static_cast<unsigned char>(stem.size() > 3 ? stem[3] : ' ')));
  int lat = 0, lon = 0;
  if ((ns != 'N' && ns != 'S') || (ew != 'E' && ew != 'W') || !Digits(stem, 1, 2, &lat) ||
      !Digits(stem, 4, 3, &lon) || (stem.size() > 7 && stem[7] != '.')) {
    return bad("\"" + stem + "\" is not an SRTM tile name");
  }
  f->lat = ns == 'N' ? lat : -lat;
  f->lon = ew == 'E' ? lon : -lon;
  if (f->lat < -90 || f->lat > 89) return bad("latitude " + std::to_string(f->lat) + " is outside -90..89");
  if (f->lon < -180 || f->lon > 179) return bad("longitude " + std::to_string(f->lon) + " is outside -180..179");
  return Status::Ok();
}

Status TileSize(const std::string& path, HgtFile* f) {
  TERRAIN_RETURN_IF_ERROR(CheckRegularFile(path, ".hgt tile"));
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec) return Unavailable(path + ": cannot read: " + ec.message());
  if (bytes == kOneArcSecondBytes) f->size = kOneArcSecond;
  else if (bytes == kThreeArcSecondBytes) f->size = kThreeArcSecond;
  else {
    return DataLoss(path + ": " + std::to_string(bytes) + " bytes is not an SRTM tile (1 arc-second: 3601 x 3601 "
                    "int16 = " + std::to_string(kOneArcSecondBytes) + " bytes; 3 arc-second: 1201 x 1201 = " +
                    std::to_string(kThreeArcSecondBytes) + " bytes)");
  }
  return Status::Ok();
}

const char* Resolution(int size) { return size == kOneArcSecond ? "1 arc-second (3601 x 3601)" : "3 arc-second (1201 x 1201)"; }

}  // namespace

std::string TerrainNameFrom(const std::string& file_name) {
  std::string out;
  for (unsigned char ch : file_name) {
    if ((ch & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: one character, one '-'
    const unsigned char lower = static_cast<unsigned char>(std::tolower(ch));
    const bool kept = (lower >= 'a' && lower <= 'z') || (lower >= '0' && lower <= '9') || ch == '_' || ch == '-';
    out += kept && ch < 0x80 ? char(lower) : '-';  // a name is [a-z0-9_-]: the others become '-'
    if (out.size() == 64) break;
  }
  return out;
}

bool HoldsHgtFiles(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return false;
  fs::directory_iterator it(folder, ec);
  if (ec) return false;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return false;
    if (IsHgtFile(*it)) return true;
  }
  return false;
}

Result<Manifest> HgtFolderManifest(const std::string& folder) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) return Unavailable(folder + ": cannot list folder: " + ec.message());
  std::vector<std::string> paths;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return Unavailable(folder + ": cannot list folder: " + ec.message());
    if (IsHgtFile(*it)) paths.push_back(it->path().string());
  }
  if (paths.empty()) return NotFound(folder + ": no .hgt files in the folder");
  std::sort(paths.begin(), paths.end());  // Errors name the same file whatever the listing order.

  Manifest m;
  m.manifest_path = folder;
  m.name = TerrainNameFrom(FolderName(folder));
  if (m.name.empty()) return InvalidArgument(folder + ": cannot name a terrain after this folder");

  std::vector<HgtFile> files;
  std::map<std::pair<int, int>, std::string> seen;  // (lat, lon) -> file
  for (const std::string& path : paths) {
    HgtFile f;
    f.path = path;
    TERRAIN_RETURN_IF_ERROR(ParseTileName(path, &f));
    TERRAIN_RETURN_IF_ERROR(TileSize(path, &f));
    if (!files.empty() && f.size != files.front().size) {
      return InvalidArgument(path + ": a " + Resolution(f.size) + " tile in a folder of " +
                             Resolution(files.front().size) + " tiles (" + files.front().path +
                             "); one folder holds one resolution");
    }
    if (auto [at, inserted] = seen.emplace(std::pair(f.lat, f.lon), path); !inserted) {
      return InvalidArgument(path + ": the same SRTM tile as " + at->second);
    }
    files.push_back(std::move(f));
  }

  int min_lat = 90, max_lat = -91, min_lon = 180, max_lon = -181;
  for (const HgtFile& f : files) {
    min_lat = std::min(min_lat, f.lat);
    max_lat = std::max(max_lat, f.lat);
    min_lon = std::min(min_lon, f.lon);
    max_lon = std::max(max_lon, f.lon);
  }
  const int size = files.front().size;
  m.spacing_x = m.spacing_z = 1.0 / double(size - 1);
  // Sample (0, 0) is the north-west corner of the north-west tile slot: row 0
  // of an .hgt file is its northern edge, latitude lat + 1.
  m.origin_x = double(min_lon);
  m.origin_z = double(max_lat + 1);
  m.rows_run_north = false;
  m.triangulation = Triangulation::kBC;
  m.encoding.scale = 1.0;
  m.encoding.offset = 0.0;
  m.encoding.normalize = false;
  m.encoding.nodata = kSrtmVoid;
  m.tile_size = size;
  m.tile_rows = max_lat - min_lat + 1;
  m.tile_cols = max_lon - min_lon + 1;
  for (const HgtFile& f : files) m.tiles.push_back({max_lat - f.lat, f.lon - min_lon, f.path});
  m.raw = RawFormat{RawFormat::Type::kI16BE, size, size};
  GeoSpec geo;
  geo.type = GeoSpec::Type::kGeographic;
  m.geo = geo;
  return m;
}

}  // namespace terrain
