// The shortest decimal that parses back to a double, written the way
// std::to_chars(first, last, value) writes it, byte for byte, and about 1.6x
// as fast on the values heights take (docs/performance.md).
#pragma once

namespace terrain::api {

// The longest shortest-round-trip double, "-2.2250738585072014e-308".
inline constexpr int kMaxShortestDoubleChars = 24;

// What WriteShortestDouble needs at `out`: it moves digits with copies of
// fixed size, so it may write (not keep) bytes past the end it returns.
inline constexpr int kShortestDoubleRoom = 48;

// Writes the shortest round-trip form of the finite `value` at `out`, which
// has room for kShortestDoubleRoom; returns the end, at most
// kMaxShortestDoubleChars on. The same characters
// as std::to_chars: the fewest, then the closest to the value, ties to an
// even last digit; fixed notation unless scientific is shorter.
char* WriteShortestDouble(char* out, double value);

}  // namespace terrain::api
