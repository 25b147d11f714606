// GeoTIFF DEMs named directly on the command line (no terrain.json): the
// georeference comes from the file's own tags, read with libgeotiff; the
// pixels through ReadImageTile (OpenImageIO).
//
// What is read:
//   ModelTiepointTag + ModelPixelScaleTag (one tiepoint), or a
//   ModelTransformationTag without rotation or shear;
//   GTModelTypeGeoKey with GeographicTypeGeoKey 4326 (WGS84 lat/lon: local
//   x = longitude, z = latitude, degrees) or ProjectedCSTypeGeoKey 326zz /
//   327zz (WGS84 UTM zone zz north / south: local x/z = easting/northing);
//   GTRasterTypeGeoKey: PixelIsArea (the default) puts the tiepoint on a
//   pixel's outer corner, so sample (0, 0) stands half a pixel in from it;
//   PixelIsPoint puts it on the sample itself;
//   GDAL_NODATA (tag 42113, ASCII) -> height.nodata ("nan" adds nothing:
//   NaN float samples are holes anyway).
// The terrain is then the Manifest a terrain.json would have given: the
// single-file form, name = the file's stem with the .hgt folder rule
// (lower-cased, other characters as '-'), origin = position of sample (0, 0),
// cell_spacing = the pixel scale, height scale 1, offset 0, normalize false
// (unsigned samples are metres too), triangulation bc. A negative y pixel
// scale (row 0 the south edge) loads as rows_run north.
//
// Errors (one line naming the file): no GeoTIFF tags, several tiepoints
// (ground control points), a rotated transformation, an EPSG code other than
// 4326 or WGS84 UTM (named in the message), angular units other than degrees
// or linear units other than metres, an unreadable GDAL_NODATA.
// Thread safety: reentrant (libtiff's handlers are per-file).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/status.h"
#include "core/terrain.h"
#include "io/manifest.h"

namespace terrain {

// True for a .tif or .tiff path (any case).
bool IsGeoTiffPath(const std::string& path);

// The georeference of a GeoTIFF, as read from its tags.
struct GeoTiffInfo {
  GeoSpec geo;
  int epsg = 0;                 // 4326, 326zz or 327zz
  bool pixel_is_point = false;  // GTRasterTypeGeoKey
  int width = 0, height = 0;    // pixels
  double origin_x = 0, origin_z = 0;  // model position of sample (0, 0), i.e. pixel (0, 0)'s centre
  double spacing_x = 0, spacing_z = 0;  // > 0
  bool rows_run_north = false;          // row 0 is the south edge (negative y pixel scale)
  std::optional<double> nodata;         // GDAL_NODATA
};

// Reads the georeference tags; no pixels.
Result<GeoTiffInfo> ReadGeoTiffInfo(const std::string& path);

// The single-file Manifest of a GeoTIFF.
Result<Manifest> GeoTiffManifest(const std::string& path);

// For any TIFF (geo-referenced or not) compressed with deflate: inflates every
// strip or tile to the end of its stream, so that damage anywhere, down to
// zlib's checksum, is a DataLoss naming the block. The decoders stop short of
// that: libtiff stops once a strip's bytes are out (before the checksum), and
// OpenImageIO 2.4 decompresses 8- and 16-bit strips itself and drops zlib's
// error. Ok for other compressions, which have no check of their own to run.
Status CheckDeflateStreams(const std::string& path);

}  // namespace terrain
