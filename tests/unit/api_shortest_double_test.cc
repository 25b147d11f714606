// WriteShortestDouble against std::to_chars, the independent truth it must
// match character for character: on random bit patterns in and around the
// exponents its exact path takes, on short decimals, at powers of two and
// ten and their neighbours, and on hand-checked strings.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "api/shortest_double.h"

namespace terrain::api {
namespace {

// Writes into a heap buffer of exactly kShortestDoubleRoom bytes, so that
// AddressSanitizer sees any write past the room the header promises.
std::string Ours(double v) {
  const auto room = std::make_unique<char[]>(kShortestDoubleRoom);
  const char* end = WriteShortestDouble(room.get(), v);
  return std::string(room.get(), size_t(end - room.get()));
}

std::string Standard(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// Counts the values that differ, reporting the first few.
class Mismatches {
 public:
  void Check(double v) {
    if (!std::isfinite(v)) return;
    ++checked_;
    const std::string ours = Ours(v), standard = Standard(v);
    if (ours != standard && ++count_ <= 10) {
      ADD_FAILURE() << "bits 0x" << std::hex << std::bit_cast<uint64_t>(v) << ": to_chars \"" << standard
                    << "\", ours \"" << ours << "\"";
    }
  }
  int count() const { return count_; }
  int checked() const { return checked_; }

 private:
  int count_ = 0;
  int checked_ = 0;
};

double WithExponent(std::mt19937_64& rng, int exponent) {
  const uint64_t sign = rng() & (uint64_t(1) << 63);
  const uint64_t fraction = rng() & ((uint64_t(1) << 52) - 1);
  return std::bit_cast<double>(sign | (uint64_t(exponent + 1023) << 52) | fraction);
}

TEST(ShortestDouble, MatchesToCharsOnRandomBitsInAndAroundTheExactRange) {
  // The exact path takes binary exponents -9 to 52; a few on each side go to to_chars.
  std::mt19937_64 rng(1);
  Mismatches mismatches;
  for (int exponent = -14; exponent <= 56; ++exponent) {
    for (int i = 0; i < 6000; ++i) mismatches.Check(WithExponent(rng, exponent));
  }
  EXPECT_EQ(mismatches.count(), 0) << "of " << mismatches.checked();
}

TEST(ShortestDouble, MatchesToCharsOnShortDecimals) {
  // Values a person types or a DEM stores (123.4, 0.25, 8848): their
  // shortest form drops many digits, and ties and bounds decide it.
  std::mt19937_64 rng(2);
  Mismatches mismatches;
  for (int decimals = 0; decimals <= 9; ++decimals) {
    const double scale = std::pow(10.0, decimals);
    for (int i = 0; i < 20000; ++i) {
      const double magnitude = std::pow(10.0, double(rng() % 13) - 3);
      const double v = std::uniform_real_distribution<double>(-1, 1)(rng) * magnitude;
      mismatches.Check(std::round(v * scale) / scale);
    }
  }
  for (int i = 0; i <= 100000; ++i) {
    mismatches.Check(i);
    mismatches.Check(i / 8.0);
    mismatches.Check(i / 1000.0);
    mismatches.Check(-i / 100.0);
  }
  EXPECT_EQ(mismatches.count(), 0) << "of " << mismatches.checked();
}

TEST(ShortestDouble, MatchesToCharsAtPowersAndTheRangeEdges) {
  // At a power of two the interval is lopsided; at a power of ten the digit
  // count changes; 2^-9 and 2^52 are where the exact path starts and stops.
  Mismatches mismatches;
  const double inf = std::numeric_limits<double>::infinity();
  auto check_around = [&](double v) {
    for (double w : {v, std::nextafter(v, 0.0), std::nextafter(v, inf), 3 * v, 5 * v, 7 * v}) {
      mismatches.Check(w);
      mismatches.Check(-w);
    }
  };
  for (int e = -20; e <= 60; ++e) check_around(std::ldexp(1.0, e));
  for (int e = -6; e <= 18; ++e) check_around(std::pow(10.0, e));
  for (double v : {0.0, -0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 9007199254740991.0,
                   4503599627370495.5, 0.001953125, 0.3 - 0.1, 0.1 + 0.2}) {
    check_around(v);
  }
  EXPECT_EQ(mismatches.count(), 0) << "of " << mismatches.checked();
}

TEST(ShortestDouble, WritesTheseByHand) {
  // Worked out without to_chars: the fewest digits that read back the same.
  EXPECT_EQ(Ours(123.4), "123.4");
  EXPECT_EQ(Ours(-0.5), "-0.5");
  EXPECT_EQ(Ours(415.0), "415");
  EXPECT_EQ(Ours(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(Ours(0.001953125), "0.001953125");           // 2^-9, the first value of the exact path
  EXPECT_EQ(Ours(0.0625), "0.0625");
  EXPECT_EQ(Ours(1e15), "1e+15");                        // shorter than 1000000000000000
  EXPECT_EQ(Ours(120000.0), "120000");                   // shorter than 1.2e+05
  EXPECT_EQ(Ours(10000.0), "10000");                     // as short as 1e+04: fixed wins the tie
  EXPECT_EQ(Ours(4503599627370495.5), "4503599627370495.5");  // just below 2^52: ulp 1/2
  EXPECT_EQ(Ours(std::nextafter(1.0, 2.0)), "1.0000000000000002");
  EXPECT_EQ(Ours(std::nextafter(1.0, 0.0)), "0.9999999999999999");
  EXPECT_EQ(Ours(8848.86), "8848.86");
  EXPECT_EQ(Ours(-10994.0), "-10994");
}

TEST(ShortestDouble, ReadsBackToTheSameDoubleOnHeights) {
  // The promise the API makes of every height: parse the text, get the bits.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> height(-11000, 9000);
  for (int i = 0; i < 100000; ++i) {
    const double v = height(rng);
    const std::string text = Ours(v);
    double back = 0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    ASSERT_EQ(std::bit_cast<uint64_t>(back), std::bit_cast<uint64_t>(v)) << text;
    ASSERT_LE(text.size(), size_t(kMaxShortestDoubleChars));
  }
}

}  // namespace
}  // namespace terrain::api
