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
# The same number, points and shortest-double tests on the scalar paths that
# CPUs without x86-64's vector units take (TERRAIN_SCALAR_ONLY, api/simd.h):
# those three sources compiled again without their SSE2/SSE4.1 code. (Their
# objects are linked whole, so the library's copies are never pulled in.)
add_terrain_test(api_scalar_numbers_test
                 SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/api_json_number_test.cc
                         ${CMAKE_CURRENT_SOURCE_DIR}/api_shortest_double_test.cc
                         ${CMAKE_CURRENT_SOURCE_DIR}/api_points_parser_test.cc
                         ${PROJECT_SOURCE_DIR}/server/api/json_number.cc
                         ${PROJECT_SOURCE_DIR}/server/api/shortest_double.cc
                         ${PROJECT_SOURCE_DIR}/server/api/points_parser.cc
                 LIBS terrain::api)
target_compile_definitions(api_scalar_numbers_test PRIVATE TERRAIN_SCALAR_ONLY)
