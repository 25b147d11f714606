// Powers of ten as 64-bit integers, shared by the number parser
// (json_number.cc) and the shortest-double writer (shortest_double.cc).
#pragma once

#include <cstdint>

namespace terrain::api {

// kPowersOfTen[k] = 10^k for k in 0..19, every power that fits 64 bits.
inline constexpr uint64_t kPowersOfTen[] = {1ull,
                                            10ull,
                                            100ull,
                                            1000ull,
                                            10000ull,
                                            100000ull,
                                            1000000ull,
                                            10000000ull,
                                            100000000ull,
                                            1000000000ull,
                                            10000000000ull,
                                            100000000000ull,
                                            1000000000000ull,
                                            10000000000000ull,
                                            100000000000000ull,
                                            1000000000000000ull,
                                            10000000000000000ull,
                                            100000000000000000ull,
                                            1000000000000000000ull,
                                            10000000000000000000ull};
static_assert(sizeof kPowersOfTen / sizeof kPowersOfTen[0] == 20);

}  // namespace terrain::api
