# Benchmarks of the core query kernel (Google Benchmark). Results: docs/performance.md.
find_package(benchmark REQUIRED)
add_executable(surface_bench surface_bench.cc)
target_link_libraries(surface_bench PRIVATE terrain::core benchmark::benchmark Threads::Threads terrain_warnings)
# The geometry queries: placements and ray casts.
add_executable(geometry_bench geometry_bench.cc)
target_link_libraries(geometry_bench PRIVATE terrain::core benchmark::benchmark Threads::Threads terrain_warnings)
# The batch route in process (Service::Handle, the JSON parser): the server's
# CPU a point without the network.
add_executable(api_bench api_bench.cc)
target_link_libraries(api_bench PRIVATE terrain::api terrain::io benchmark::benchmark Threads::Threads terrain_warnings)
target_compile_definitions(api_bench PRIVATE TERRAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Reference parsers/formatters for api_bench, only where installed (not
# dependencies): apt-get install libsimdjson-dev libfmt-dev.
find_package(simdjson QUIET)
find_package(fmt QUIET)
if(simdjson_FOUND AND fmt_FOUND)
  target_link_libraries(api_bench PRIVATE simdjson::simdjson fmt::fmt)
  target_compile_definitions(api_bench PRIVATE TERRAIN_BENCH_REFERENCES=1)
endif()
