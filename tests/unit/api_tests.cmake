# Unit tests of the HTTP layer's pieces (without a server; the guard test uses socket pairs).
find_package(nlohmann_json 3 REQUIRED)
add_terrain_test(api_json_number_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_json_number_test.cc LIBS terrain::api)
add_terrain_test(api_shortest_double_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_shortest_double_test.cc LIBS terrain::api)
add_terrain_test(api_points_parser_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_points_parser_test.cc LIBS terrain::api)
add_terrain_test(api_parallel_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_parallel_test.cc LIBS terrain::api)
add_terrain_test(api_service_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_service_test.cc
                 LIBS terrain::api nlohmann_json::nlohmann_json)
add_terrain_test(api_compat_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_compat_test.cc
                 LIBS terrain::api nlohmann_json::nlohmann_json)
# The worker pool's guard against slow and silent clients, over socket pairs.
add_terrain_test(api_connection_guard_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_connection_guard_test.cc
                 LIBS terrain::http)
