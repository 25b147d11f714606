#include "io/geotiff.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

#include <geotiff/geotiff.h>
#include <geotiff/geotiffio.h>
#include <geotiff/geovalues.h>
#include <geotiff/xtiffio.h>
#include <tiffio.h>
#include <zlib.h>

#include "core/text.h"
#include "io/file_check.h"
#include "io/hgt_folder.h"

namespace terrain {
namespace {

namespace fs = std::filesystem;

constexpr int kEpsgWgs84 = 4326;
constexpr int kEpsgUnitDegree = 9102;
constexpr int kEpsgUnitMetre = 9001;

// libtiff's messages for one file, kept instead of printed.
struct Messages {
  std::string first_error;
};

int OnError(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  auto* m = static_cast<Messages*>(user);
  if (m->first_error.empty()) {
    char buf[512];
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    m->first_error = buf;
    std::replace(m->first_error.begin(), m->first_error.end(), '\n', ' ');
    (void)module;
  }
  return 1;  // handled: not also printed by the global handler
}

int OnWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }  // unknown tags and the like

// libgeotiff's messages, kept the same way (by default it prints them on a
// line of their own before ours).
void OnGeoKeyMessage(GTIF* gtif, int level, const char* fmt, ...) {
  auto* m = static_cast<Messages*>(GTIFGetUserData(gtif));
  if (m == nullptr || level != LIBGEOTIFF_ERROR || !m->first_error.empty()) return;
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  m->first_error = buf;
  std::replace(m->first_error.begin(), m->first_error.end(), '\n', ' ');
  while (!m->first_error.empty() && m->first_error.back() == ' ') m->first_error.pop_back();
}

// GDAL_NODATA (42113, ASCII) as a named field. libtiff 4 does not register it
// itself (it would read it as an anonymous tag); an extender chained after
// libgeotiff's adds it to every TIFF opened from then on. Registering a tag
// that is already known is a no-op in libtiff.
TIFFExtendProc g_parent_extender = nullptr;
void ExtendTags(TIFF* tif) {
  static const TIFFFieldInfo kGdalNodata[] = {
      {TIFFTAG_GDAL_NODATA, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, const_cast<char*>("GDALNoDataValue")}};
  TIFFMergeFieldInfo(tif, kGdalNodata, 1);
  if (g_parent_extender) g_parent_extender(tif);
}

void RegisterTags() {
  static std::once_flag once;
  std::call_once(once, [] {
    XTIFFInitialize();  // the GeoTIFF tags (tiepoints, pixel scale, keys...)
    g_parent_extender = TIFFSetTagExtender(ExtendTags);
  });
}

// An open TIFF with libgeotiff's tags registered (and its geokeys read,
// unless `read_keys` is false), closed on scope exit.
class GeoTiffFile {
 public:
  explicit GeoTiffFile(const std::string& path, bool read_keys = true) {
    RegisterTags();
    TIFFOpenOptions* opts = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(opts, OnError, &messages_);
    TIFFOpenOptionsSetWarningHandlerExtR(opts, OnWarning, nullptr);
    tif_ = TIFFOpenExt(path.c_str(), "r", opts);
    TIFFOpenOptionsFree(opts);
    if (tif_ && read_keys) gtif_ = GTIFNewEx(tif_, OnGeoKeyMessage, &key_messages_);
  }
  ~GeoTiffFile() {
    if (gtif_) GTIFFree(gtif_);
    if (tif_) TIFFClose(tif_);
  }
  GeoTiffFile(const GeoTiffFile&) = delete;
  GeoTiffFile& operator=(const GeoTiffFile&) = delete;

  TIFF* tif() const { return tif_; }
  GTIF* gtif() const { return gtif_; }
  std::string error() const { return messages_.first_error.empty() ? "not a TIFF file" : messages_.first_error; }
  // Why the geokeys could not be read, or "" when libgeotiff said nothing.
  std::string key_error() const { return key_messages_.first_error.empty() ? "" : ": " + key_messages_.first_error; }

  // A SHORT geokey, or nullopt when absent or not one SHORT. (GTIFKeyGet
  // copies the key's own type: a key stored as a DOUBLE would write 8 bytes
  // into the short.)
  std::optional<int> ShortKey(geokey_t key) const {
    int size = 0;
    tagtype_t type = TYPE_UNKNOWN;
    if (GTIFKeyInfo(gtif_, key, &size, &type) != 1 || type != TYPE_SHORT || size != int(sizeof(unsigned short))) {
      return std::nullopt;
    }
    unsigned short v = 0;
    if (GTIFKeyGet(gtif_, key, &v, 0, 1) != 1) return std::nullopt;
    return int(v);
  }

  // A DOUBLE array tag (tiepoints, pixel scale, transformation); empty when absent.
  std::vector<double> Doubles(uint32_t tag) const {
    const TIFFField* f = TIFFFieldWithTag(tif_, tag);
    if (!f) return {};
    const double* data = nullptr;
    uint32_t n = 0;
    if (TIFFFieldPassCount(f)) {
      if (TIFFFieldReadCount(f) == TIFF_VARIABLE2) {
        if (!TIFFGetField(tif_, tag, &n, &data)) return {};
      } else {
        uint16_t n16 = 0;
        if (!TIFFGetField(tif_, tag, &n16, &data)) return {};
        n = n16;
      }
    } else {
      const int fixed = TIFFFieldReadCount(f);
      if (fixed <= 0 || !TIFFGetField(tif_, tag, &data)) return {};
      n = uint32_t(fixed);
    }
    if (!data) return {};
    return std::vector<double>(data, data + n);
  }

  // An ASCII tag (GDAL_NODATA); nullopt when absent.
  std::optional<std::string> Ascii(uint32_t tag) const {
    const TIFFField* f = TIFFFieldWithTag(tif_, tag);
    if (!f) return std::nullopt;
    const char* s = nullptr;
    if (TIFFFieldPassCount(f)) {
      if (TIFFFieldReadCount(f) == TIFF_VARIABLE2) {
        uint32_t n = 0;
        if (!TIFFGetField(tif_, tag, &n, &s)) return std::nullopt;
        if (s) return std::string(s, strnlen(s, n));
      } else {
        uint16_t n = 0;
        if (!TIFFGetField(tif_, tag, &n, &s)) return std::nullopt;
        if (s) return std::string(s, strnlen(s, n));
      }
    } else if (TIFFGetField(tif_, tag, &s) && s) {
      return std::string(s);
    }
    return std::nullopt;
  }

 private:
  Messages messages_;
  Messages key_messages_;
  TIFF* tif_ = nullptr;
  GTIF* gtif_ = nullptr;
};


// GDAL_NODATA text -> a value; nullopt for "nan" (NaN floats are holes already).
Status ParseNodata(const std::string& path, const std::string& text, std::optional<double>* out) {
  std::string s = text;
  while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == '\0')) s.pop_back();
  size_t start = 0;
  while (start < s.size() && std::isspace(static_cast<unsigned char>(s[start]))) ++start;
  s = s.substr(start);
  char* end = nullptr;
  const double v = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    return InvalidArgument(path + ": GDAL_NODATA tag (42113) \"" + text + "\" is not a number");
  }
  if (std::isnan(v)) out->reset();
  else *out = v;
  return Status::Ok();
}

Status ReadCrs(const std::string& path, const GeoTiffFile& f, GeoTiffInfo* info) {
  const std::optional<int> model = f.ShortKey(GTModelTypeGeoKey);
  const std::optional<int> gcs = f.ShortKey(GeographicTypeGeoKey);
  const std::optional<int> pcs = f.ShortKey(ProjectedCSTypeGeoKey);
  const std::string supported = " (supported: EPSG:4326 WGS84 lat/lon, EPSG:32601-32660 and 32701-32760 WGS84 UTM)";
  const bool projected = model ? *model == ModelTypeProjected : pcs.has_value();
  const bool geographic = model ? *model == ModelTypeGeographic : !pcs && gcs.has_value();
  if (projected) {
    if (!pcs) return InvalidArgument(path + ": projected GeoTIFF without ProjectedCSTypeGeoKey" + supported);
    if (*pcs == KvUserDefined) {
      return InvalidArgument(path + ": user-defined projected CRS (ProjectedCSTypeGeoKey 32767) is not supported" +
                             supported);
    }
    if (*pcs >= 32601 && *pcs <= 32660) {
      info->geo.zone = *pcs - 32600;
      info->geo.north = true;
    } else if (*pcs >= 32701 && *pcs <= 32760) {
      info->geo.zone = *pcs - 32700;
      info->geo.north = false;
    } else {
      return InvalidArgument(path + ": EPSG:" + std::to_string(*pcs) + " is not supported" + supported);
    }
    if (const auto unit = f.ShortKey(ProjLinearUnitsGeoKey); unit && *unit != kEpsgUnitMetre) {
      return InvalidArgument(path + ": linear unit EPSG:" + std::to_string(*unit) + " is not supported (metres only)");
    }
    info->geo.type = GeoSpec::Type::kUtm;
    info->epsg = *pcs;
    return Status::Ok();
  }
  if (geographic) {
    if (!gcs) return InvalidArgument(path + ": geographic GeoTIFF without GeographicTypeGeoKey" + supported);
    if (*gcs != kEpsgWgs84) {
      return InvalidArgument(path + ": EPSG:" + std::to_string(*gcs) + " is not supported" + supported);
    }
    if (const auto unit = f.ShortKey(GeogAngularUnitsGeoKey); unit && *unit != kEpsgUnitDegree) {
      return InvalidArgument(path + ": angular unit EPSG:" + std::to_string(*unit) + " is not supported (degrees only)");
    }
    info->geo.type = GeoSpec::Type::kGeographic;
    info->epsg = kEpsgWgs84;
    return Status::Ok();
  }
  if (model) {
    return InvalidArgument(path + ": GTModelTypeGeoKey " + std::to_string(*model) +
                           " is not supported (1 projected, 2 geographic)" + supported);
  }
  return InvalidArgument(path + ": no coordinate system (GTModelTypeGeoKey, GeographicTypeGeoKey, "
                         "ProjectedCSTypeGeoKey)" + supported);
}

// Pixel -> model: X = tx + (i - ti) * sx, Y = ty - (j - tj) * sy.
Status ReadTransform(const std::string& path, const GeoTiffFile& f, GeoTiffInfo* info) {
  const std::vector<double> tie = f.Doubles(TIFFTAG_GEOTIEPOINTS);
  const std::vector<double> scale = f.Doubles(TIFFTAG_GEOPIXELSCALE);
  const std::vector<double> matrix = f.Doubles(TIFFTAG_GEOTRANSMATRIX);
  double ti = 0, tj = 0, tx = 0, ty = 0, sx = 0, sy = 0;
  if (tie.size() >= 6 && scale.size() >= 2) {
    if (tie.size() > 6) {
      return InvalidArgument(path + ": " + std::to_string(tie.size() / 6) +
                             " tiepoints (ground control points) are not supported; one tiepoint and a pixel scale");
    }
    ti = tie[0], tj = tie[1], tx = tie[3], ty = tie[4];
    sx = scale[0], sy = scale[1];
  } else if (matrix.size() >= 16) {
    if (matrix[1] != 0 || matrix[4] != 0) {
      return InvalidArgument(path + ": ModelTransformationTag with rotation or shear is not supported");
    }
    sx = matrix[0], sy = -matrix[5], tx = matrix[3], ty = matrix[7];
  } else {
    return InvalidArgument(path + ": no georeference (needs ModelTiepointTag and ModelPixelScaleTag, "
                           "or ModelTransformationTag)");
  }
  for (double v : {ti, tj, tx, ty, sx, sy}) {
    if (!std::isfinite(v)) return InvalidArgument(path + ": georeference tags hold a non-finite number");
  }
  if (!(sx > 0)) return InvalidArgument(path + ": x pixel scale must be > 0, got " + ExactNumberText(sx));
  if (sy == 0) return InvalidArgument(path + ": y pixel scale must not be 0");

  // Pixel (0, 0)'s sample: its centre for PixelIsArea (raster space puts
  // integer coordinates on pixel corners), the raster point (0, 0) itself for
  // PixelIsPoint.
  const std::optional<int> raster = f.ShortKey(GTRasterTypeGeoKey);
  if (raster && *raster != RasterPixelIsArea && *raster != RasterPixelIsPoint) {
    return InvalidArgument(path + ": GTRasterTypeGeoKey " + std::to_string(*raster) +
                           " is neither PixelIsArea (1) nor PixelIsPoint (2)");
  }
  info->pixel_is_point = raster && *raster == RasterPixelIsPoint;
  const double r0 = info->pixel_is_point ? 0.0 : 0.5;
  info->origin_x = tx + (r0 - ti) * sx;
  info->origin_z = ty - (r0 - tj) * sy;
  info->spacing_x = sx;
  info->spacing_z = std::fabs(sy);
  info->rows_run_north = sy < 0;  // Y grows down the rows: row 0 is the south edge.
  return Status::Ok();
}


}  // namespace

bool IsGeoTiffPath(const std::string& path) {
  const std::string ext = LowerAscii(fs::path(path).extension().string());
  return ext == ".tif" || ext == ".tiff";
}

Result<GeoTiffInfo> ReadGeoTiffInfo(const std::string& path) {
  TERRAIN_RETURN_IF_ERROR(CheckRegularFile(path, "GeoTIFF"));
  GeoTiffFile f(path);
  if (!f.tif()) return DataLoss(path + ": cannot read TIFF: " + f.error());
  if (!f.gtif()) return DataLoss(path + ": cannot read GeoTIFF keys" + f.key_error());
  int versions[3] = {0, 0, 0}, keys = 0;
  GTIFDirectoryInfo(f.gtif(), versions, &keys);
  if (keys == 0 && f.Doubles(TIFFTAG_GEOTIEPOINTS).empty() && f.Doubles(TIFFTAG_GEOTRANSMATRIX).empty()) {
    return InvalidArgument(path + ": not a GeoTIFF (no GeoKeyDirectory or georeference tags); "
                           "a plain image needs a terrain.json");
  }
  GeoTiffInfo info;
  uint32_t w = 0, h = 0;
  TIFFGetField(f.tif(), TIFFTAG_IMAGEWIDTH, &w);
  TIFFGetField(f.tif(), TIFFTAG_IMAGELENGTH, &h);
  info.width = int(std::min<uint32_t>(w, uint32_t(INT32_MAX)));
  info.height = int(std::min<uint32_t>(h, uint32_t(INT32_MAX)));
  TERRAIN_RETURN_IF_ERROR(ReadCrs(path, f, &info));
  TERRAIN_RETURN_IF_ERROR(ReadTransform(path, f, &info));
  if (const std::optional<std::string> nodata = f.Ascii(TIFFTAG_GDAL_NODATA)) {
    TERRAIN_RETURN_IF_ERROR(ParseNodata(path, *nodata, &info.nodata));
  }
  return info;
}

Result<Manifest> GeoTiffManifest(const std::string& path) {
  Result<GeoTiffInfo> info = ReadGeoTiffInfo(path);
  if (!info.ok()) return info.status();
  Manifest m;
  m.manifest_path = path;
  m.name = TerrainNameFrom(fs::path(path).stem().string());
  if (m.name.empty()) return InvalidArgument(path + ": cannot name a terrain after this file");
  m.spacing_x = info->spacing_x;
  m.spacing_z = info->spacing_z;
  m.origin_x = info->origin_x;
  m.origin_z = info->origin_z;
  m.rows_run_north = info->rows_run_north;
  m.triangulation = Triangulation::kBC;
  m.encoding.scale = 1.0;
  m.encoding.offset = 0.0;
  m.encoding.normalize = false;
  m.encoding.nodata = info->nodata;
  m.tile_size = 0;  // single-file form: dimensions from the file
  m.tiles.push_back({0, 0, path});
  m.geo = info->geo;
  return m;
}

namespace {

// Inflates one deflate stream to its end into `scratch`, which is thrown
// away: zlib checks the stream's structure and, at its end, its Adler-32
// checksum. "" when the stream is whole and decodes to `min_bytes` to
// `max_bytes` (a last strip may be written whole, past the image's last row);
// else why not. Stops once past `max_bytes`, so a small strip cannot make it
// inflate gigabytes.
std::string InflateWhole(const std::vector<unsigned char>& raw, uint64_t min_bytes, uint64_t max_bytes,
                         std::vector<unsigned char>& scratch) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return "could not be inflated (zlib could not start)";
  const unsigned char* next = raw.data();
  size_t left = raw.size();
  uint64_t produced = 0;
  int rc = Z_OK;
  while (rc == Z_OK && produced <= max_bytes) {
    if (z.avail_in == 0 && left > 0) {  // zlib counts in 32 bits: a huge strip goes in parts
      const size_t part = std::min<size_t>(left, size_t(1) << 30);
      z.next_in = const_cast<unsigned char*>(next);
      z.avail_in = uInt(part);
      next += part;
      left -= part;
    }
    z.next_out = scratch.data();
    z.avail_out = uInt(scratch.size());
    rc = inflate(&z, Z_NO_FLUSH);
    produced += scratch.size() - z.avail_out;
  }
  const std::string zlib_message = z.msg ? z.msg : "";
  inflateEnd(&z);
  const std::string size = std::to_string(min_bytes) + " bytes";
  if (produced > max_bytes) return "decodes to more than its " + std::to_string(max_bytes) + " bytes";
  if (rc == Z_STREAM_END) {
    return produced >= min_bytes ? "" : "decodes to " + std::to_string(produced) + " of its " + size;
  }
  if (rc == Z_BUF_ERROR) return "ends before its deflate stream does";
  return zlib_message.empty() ? "is not a valid deflate stream (zlib error " + std::to_string(rc) + ")"
                              : "is damaged (zlib: " + zlib_message + ")";
}

}  // namespace

Status CheckDeflateStreams(const std::string& path) {
  GeoTiffFile f(path, /*read_keys=*/false);
  if (!f.tif()) return DataLoss(path + ": cannot read TIFF: " + f.error());
  TIFF* tif = f.tif();
  uint16_t compression = COMPRESSION_NONE;
  TIFFGetFieldDefaulted(tif, TIFFTAG_COMPRESSION, &compression);
  if (compression != COMPRESSION_ADOBE_DEFLATE && compression != COMPRESSION_DEFLATE) return Status::Ok();
  std::error_code ec;
  const uint64_t file_bytes = fs::file_size(path, ec);
  if (ec) return Unavailable(path + ": cannot read: " + ec.message());
  const bool tiled = TIFFIsTiled(tif) != 0;
  const uint32_t blocks = tiled ? TIFFNumberOfTiles(tif) : TIFFNumberOfStrips(tif);
  uint32_t height = 0, rows_per_strip = 0;
  TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &height);
  TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &rows_per_strip);
  const uint32_t strips_per_plane =
      tiled || rows_per_strip == 0 ? 1 : uint32_t((uint64_t(height) + rows_per_strip - 1) / rows_per_strip);
  std::vector<unsigned char> raw, scratch(1 << 16);
  const char* kind = tiled ? "tile " : "strip ";
  for (uint32_t b = 0; b < blocks; ++b) {
    const uint64_t raw_bytes = TIFFGetStrileByteCount(tif, b);
    if (raw_bytes == 0) continue;  // no stream to check (libtiff refuses such a block when it is read)
    if (raw_bytes > file_bytes) {
      return DataLoss(path + ": " + kind + std::to_string(b) + " claims " + std::to_string(raw_bytes) +
                      " bytes, more than the file's " + std::to_string(file_bytes));
    }
    uint64_t min_bytes = 0, max_bytes = 0;
    if (tiled) {
      min_bytes = max_bytes = TIFFTileSize64(tif);
    } else {
      const uint64_t first_row = uint64_t(b % strips_per_plane) * rows_per_strip;
      const uint64_t rows = std::min<uint64_t>(rows_per_strip, height > first_row ? height - first_row : 0);
      min_bytes = TIFFVStripSize64(tif, uint32_t(rows));
      // A strip may be written whole, rows past the image's last included
      // (libtiff drops them): up to RowsPerStrip rows. Inflating never gives
      // more than about 1032 bytes a byte, so that bounds the work too.
      max_bytes = uint64_t(std::min(double(TIFFScanlineSize64(tif)) * double(rows_per_strip),
                                    1032.0 * double(raw_bytes) + 65536.0));
      max_bytes = std::max(max_bytes, min_bytes);
    }
    raw.resize(size_t(raw_bytes));
    const tmsize_t read = tiled ? TIFFReadRawTile(tif, b, raw.data(), tmsize_t(raw_bytes))
                                : TIFFReadRawStrip(tif, b, raw.data(), tmsize_t(raw_bytes));
    if (read != tmsize_t(raw_bytes)) {
      return DataLoss(path + ": cannot read " + kind + std::to_string(b) + ": " + f.error());
    }
    const std::string why = InflateWhole(raw, min_bytes, max_bytes, scratch);
    if (!why.empty()) {
      return DataLoss(path + ": " + kind + std::to_string(b) + " of " + std::to_string(blocks) + " " + why);
    }
  }
  return Status::Ok();
}

}  // namespace terrain
