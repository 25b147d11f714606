# io unit tests: manifests (text only), tile readers and terrain loading (both
# write their own image files into a temp folder, hence OpenImageIO; the tile
# reader's test edits a TIFF's tags with libtiff, hence terrain_geotiff).
add_terrain_test(io_manifest_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io_manifest_test.cc LIBS terrain::io)
add_terrain_test(io_tile_reader_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io_tile_reader_test.cc
                 LIBS terrain::io terrain_openimageio terrain_geotiff)
add_terrain_test(io_terrain_loader_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io_terrain_loader_test.cc
                 LIBS terrain::io terrain_openimageio)
# Real DEMs without a manifest: SRTM .hgt folders, and GeoTIFFs (the test
# writes them with libtiff + libgeotiff, hence terrain_geotiff).
add_terrain_test(io_hgt_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io_hgt_test.cc LIBS terrain::io)
add_terrain_test(io_geotiff_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io_geotiff_test.cc
                 LIBS terrain::io terrain_geotiff)
