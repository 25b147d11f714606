// Small text helpers for messages and file names, shared by the core and
// the loaders.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>

namespace terrain {

// v with every digit it needs to be read back exactly (%.17g): a sample
// value or a bound in a message is the number stored, not a rounding of it.
inline std::string ExactNumberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// s with its ASCII letters lowered (file extensions, tile names).
inline std::string LowerAscii(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return ch >= 'A' && ch <= 'Z' ? char(ch + 32) : char(ch); });
  return s;
}

}  // namespace terrain
