# Facts of the machine the server runs on, read from the system (no geometry,
# no HTTP): the cores a process may use. Kept out of core/, which touches no
# files of its own.
add_library(terrain_platform STATIC usable_cores.cc)
add_library(terrain::platform ALIAS terrain_platform)
target_include_directories(terrain_platform PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(terrain_platform PRIVATE terrain_warnings)
