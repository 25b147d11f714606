# Regression tests of what the fuzzers (fuzz/, scripts/fuzz.sh) found: each
# failing input, minimized, as a plain unit test in the normal suite.
add_terrain_test(fuzz_regression_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regression_test.cc
                 LIBS terrain::api terrain::io)
