# The geometry: grid, cell/triangle rule, tiled world. No HTTP, JSON or image library.
add_library(terrain_core STATIC
  surface.cc
  heights_avx2.cc
  tile_cache.cc
  tile.cc
  cell_faces.cc
  raycast.cc
  placement.cc
  profile.cc
  geo_frame.cc
  geo_profile.cc
  interpolation.cc
  mesh_export.cc
  hillshade.cc
)
add_library(terrain::core ALIAS terrain_core)
target_include_directories(terrain_core PUBLIC ${PROJECT_SOURCE_DIR}/server)
# GeographicLib does the geodesy (lat/lon <-> local frames, geodesic lines).
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
target_link_libraries(terrain_core PUBLIC PkgConfig::GEOGRAPHICLIB PRIVATE terrain_warnings)
