// Whether the x86-64 vector paths of the number parser, the points scanner
// and the shortest-double writer are compiled. Every x86-64 CPU has SSE2;
// the SSE4.1 path is also checked at run time. TERRAIN_SCALAR_ONLY turns
// them off, so that the paths other CPUs take are tested on this one
// (tests/unit/api_tests.cmake, api_scalar_numbers_test).
#pragma once

#if defined(__x86_64__) && !defined(TERRAIN_SCALAR_ONLY)
#define TERRAIN_X86_SIMD 1
#else
#define TERRAIN_X86_SIMD 0
#endif
