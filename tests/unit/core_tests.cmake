# core unit tests: terrain::Surface against an independent mesh oracle, hand-computed cases,
# tiling, holes, invalid input, normals, the batch path and Create's validation.

# The independent reference mesh (mesh_oracle.h) shared by the core tests.
add_library(terrain_mesh_oracle STATIC ${CMAKE_CURRENT_SOURCE_DIR}/mesh_oracle.cc)
target_include_directories(terrain_mesh_oracle PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(terrain_mesh_oracle PUBLIC terrain::core PRIVATE terrain_warnings)

add_terrain_test(surface_oracle_test SOURCES surface_oracle_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(surface_hand_test SOURCES surface_hand_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(surface_normals_test SOURCES surface_normals_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(surface_tiles_test SOURCES surface_tiles_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(surface_nodata_test SOURCES surface_nodata_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(surface_invalid_test SOURCES surface_invalid_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(surface_create_test SOURCES surface_create_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(surface_batch_test SOURCES surface_batch_test.cc LIBS terrain_mesh_oracle Threads::Threads)
add_terrain_test(surface_vector_test SOURCES surface_vector_test.cc LIBS terrain_mesh_oracle)
add_terrain_test(hillshade_test SOURCES hillshade_test.cc LIBS terrain_mesh_oracle)
