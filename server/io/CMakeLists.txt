# The loaders: manifests and tile files. The only users of nlohmann_json for
# manifests and of OpenImageIO; both stay PRIVATE so the core's users never
# see them.
find_package(nlohmann_json 3 REQUIRED)

# terrain_openimageio: OpenImageIO for this target and for the io tests (which
# write test images). pkg-config first: Debian's OpenImageIO CMake config names
# /usr/include/opencv4 in its include dirs, which fails the generate step when
# OpenCV's headers are not installed.
add_library(terrain_openimageio INTERFACE)
pkg_check_modules(OIIO IMPORTED_TARGET OpenImageIO)
if(OIIO_FOUND)
  target_link_libraries(terrain_openimageio INTERFACE PkgConfig::OIIO)
else()
  find_package(OpenImageIO CONFIG REQUIRED)
  target_link_libraries(terrain_openimageio INTERFACE OpenImageIO::OpenImageIO)
endif()

# terrain_geotiff: libgeotiff (no pkg-config file on Debian), libtiff and zlib,
# for the GeoTIFF loader, the TIFF deflate check and the io tests (which write GeoTIFFs).
find_path(GEOTIFF_INCLUDE_DIR geotiff/geotiff.h REQUIRED)
find_library(GEOTIFF_LIBRARY NAMES geotiff REQUIRED)
pkg_check_modules(LIBTIFF REQUIRED IMPORTED_TARGET libtiff-4)
# zlib: to inflate a deflate TIFF's strips to their checksums (CheckDeflateStreams).
find_package(ZLIB REQUIRED)
add_library(terrain_geotiff INTERFACE)
target_include_directories(terrain_geotiff SYSTEM INTERFACE ${GEOTIFF_INCLUDE_DIR})
target_link_libraries(terrain_geotiff INTERFACE ${GEOTIFF_LIBRARY} PkgConfig::LIBTIFF ZLIB::ZLIB)

add_library(terrain_io STATIC
  image_headers.cc
  geotiff.cc
  hgt_folder.cc
  manifest.cc
  tile_reader.cc
  terrain_loader.cc
)
add_library(terrain::io ALIAS terrain_io)
target_link_libraries(terrain_io
  PUBLIC terrain::core Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json terrain_openimageio terrain_geotiff terrain::platform terrain_warnings)
