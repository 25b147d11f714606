# libFuzzer targets, one per input surface (TERRAIN_FUZZ=ON with clang: the
# `fuzz` preset in CMakePresets.json, run by scripts/fuzz.sh). The whole
# project is compiled with -fsanitize=fuzzer-no-link,address,undefined by the
# preset; only these executables link libFuzzer's main (-fsanitize=fuzzer).
# Seeds are in corpus/<target>/, the JSON dictionary in json.dict.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TERRAIN_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
endif()
find_package(nlohmann_json 3 REQUIRED)

# add_terrain_fuzzer(NAME LIBS ...): fuzz/NAME.cc + fuzz_util.h.
function(add_terrain_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} nlohmann_json::nlohmann_json terrain_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

add_terrain_fuzzer(fuzz_query_number LIBS terrain::api)
add_terrain_fuzzer(fuzz_points_json LIBS terrain::api)
add_terrain_fuzzer(fuzz_points_binary LIBS terrain::api)
add_terrain_fuzzer(fuzz_routes LIBS terrain::api)
add_terrain_fuzzer(fuzz_manifest LIBS terrain::io)
add_terrain_fuzzer(fuzz_raw_tile LIBS terrain::io)
add_terrain_fuzzer(fuzz_png_tile LIBS terrain::io)
add_terrain_fuzzer(fuzz_tiff_tile LIBS terrain::io)
add_terrain_fuzzer(fuzz_exr_tile LIBS terrain::io)
# Not in scripts/fuzz.sh's default list (the file says why); run by hand.
add_terrain_fuzzer(fuzz_other_image_tile LIBS terrain::io)

# All of them: cmake --build build-fuzz --target fuzzers
add_custom_target(fuzzers DEPENDS fuzz_query_number fuzz_points_json fuzz_points_binary fuzz_routes
                                  fuzz_manifest fuzz_raw_tile fuzz_png_tile fuzz_tiff_tile
                                  fuzz_exr_tile fuzz_other_image_tile)
