// The strict JSON number grammar of query strings and bodies, and the
// shortest round-trip formatting of answers.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "api/json_number.h"
#include "unit/guarded_text.h"

namespace terrain::api {
namespace {

TEST(JsonNumber, AcceptsEveryJsonNumberForm) {
  struct Case {
    const char* text;
    double value;
  } cases[] = {
      {"0", 0.0},         {"-0", -0.0},       {"12", 12.0},        {"-12.5", -12.5},  {"1e3", 1000.0},
      {"1E3", 1000.0},    {"1e+3", 1000.0},   {"2.5e-3", 0.0025},  {"0.1", 0.1},      {"123456789012345678", 123456789012345678.0},
      {"1e308", 1e308},   {"-1e308", -1e308}, {"5e-324", 5e-324},  {"0.30000000000000004", 0.30000000000000004},
  };
  for (const Case& c : cases) {
    const auto v = ParseJsonNumber(c.text);
    ASSERT_TRUE(v.has_value()) << c.text;
    EXPECT_EQ(*v, c.value) << c.text;
    EXPECT_EQ(std::signbit(*v), std::signbit(c.value)) << c.text;
  }
}

TEST(JsonNumber, RejectsWhatJsonDoesNotWrite) {
  for (const char* text : {"", " 1", "1 ", "+1", ".5", "5.", "01", "-", "0x10", "1,5", "nan", "NaN", "inf",
                           "-inf", "Infinity", "1e", "1e+", "--1", "1.2.3", "abc", "1_000", "١"}) {
    EXPECT_FALSE(ParseJsonNumber(text).has_value()) << "'" << text << "'";
  }
}

TEST(JsonNumber, OverflowIsInfinityAndUnderflowIsZero) {
  EXPECT_EQ(*ParseJsonNumber("1e400"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(*ParseJsonNumber("-1e400"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(*ParseJsonNumber("1e-400"), 0.0);
  EXPECT_TRUE(std::signbit(*ParseJsonNumber("-1e-400")));
}

TEST(JsonNumber, LengthStopsAtTheFirstNonNumberCharacter) {
  EXPECT_EQ(JsonNumberLength("12.5,3"), 4u);
  EXPECT_EQ(JsonNumberLength("-1e5]"), 4u);
  EXPECT_EQ(JsonNumberLength("x"), 0u);
  EXPECT_EQ(JsonNumberLength("1.]"), 0u);  // a fraction needs a digit
}

TEST(JsonNumber, FormattingRoundTripsEveryDoubleBitForBit) {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 100000; ++i) {
    uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    std::string s;
    AppendJsonNumber(s, v);
    const auto back = ParseJsonNumber(s);
    ASSERT_TRUE(back.has_value()) << s;
    uint64_t back_bits;
    std::memcpy(&back_bits, &*back, sizeof back_bits);
    ASSERT_EQ(back_bits, bits) << s;
  }
}

// The one-pass parser's fast path (mantissa < 2^53, |exponent| <= 22) must
// round exactly as from_chars does, on the decimals clients really send.
TEST(JsonNumber, FastPathAgreesWithFromCharsOnTypicalCoordinates) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> digits(1, 19), point(0, 19), exp(-30, 30), flag(0, 3);
  for (int i = 0; i < 200000; ++i) {
    std::string text = flag(rng) == 0 ? "-" : "";
    const int n = digits(rng);
    const int dot = point(rng);
    const bool zero_point = flag(rng) == 2;  // "0.ddd": the one integer part that may start with 0
    if (zero_point) text += "0.";
    for (int k = 0; k < n; ++k) {
      if (k == dot && k > 0 && !zero_point) text += '.';
      text += char('0' + (k == 0 && n > 1 && !zero_point ? 1 + rng() % 9 : rng() % 10));
    }
    if (flag(rng) == 1) {
      text += 'e';
      text += std::to_string(exp(rng));
    }
    double want = 0;
    std::from_chars(text.data(), text.data() + text.size(), want);
    const auto got = ParseJsonNumber(text);
    ASSERT_TRUE(got.has_value()) << text;
    ASSERT_EQ(*got, want) << text;
    // The same number inside a body, with room after it for the window.
    double in_body = 0;
    ASSERT_EQ(ParseJsonNumberPrefix(text + ",0000000000000000]", &in_body), text.size()) << text;
    ASSERT_EQ(std::bit_cast<uint64_t>(in_body), std::bit_cast<uint64_t>(want)) << text;
  }
  for (const char* text : {"0.1", "0.001", "123.456e-2", "0.1e1", "9007199254740993", "1e22", "1e23", "4.35",
                           "-14304.5", "36.5872", "-84.1278", "0.30000000000000004", "1000000.0000001",
                           "1234567.12345678", "-0.5", "0.00000001"}) {
    double want = 0;
    std::from_chars(text, text + std::strlen(text), want);
    EXPECT_EQ(*ParseJsonNumber(text), want) << text;
    double in_body = 0;  // with room for the 16-byte window after it
    EXPECT_EQ(ParseJsonNumberPrefix(std::string(text) + ",0000000000000000]", &in_body), std::strlen(text)) << text;
    EXPECT_EQ(std::bit_cast<uint64_t>(in_body), std::bit_cast<uint64_t>(want)) << text;
  }
}

// The digits of a double printed in full (16-19 significant digits, a
// mantissa above 2^53) and a negative power of ten up to 10^-22 take the
// exact division path. It must round as from_chars does: on doubles printed
// to 16-19 digits, on decimals a unit of the 19th digit either side of the
// midpoint between two neighbouring doubles, and on exact ties, which must
// go to the even neighbour. The ties are written from 2^49 to 2^62 with at
// least one fraction digit: those of up to 19 digits (4503599627370497.5)
// take the division, the longer ones from_chars.
void ExpectParsesAsFromChars(const std::string& text) {
  double want = 0;
  ASSERT_EQ(std::from_chars(text.data(), text.data() + text.size(), want).ec, std::errc{}) << text;
  const auto got = ParseJsonNumber(text);
  ASSERT_TRUE(got.has_value()) << text;
  ASSERT_EQ(std::bit_cast<uint64_t>(*got), std::bit_cast<uint64_t>(want)) << text;
  double in_body = 0;  // inside a body, where the 16-byte window has room
  ASSERT_EQ(ParseJsonNumberPrefix(text + ",0000000000000000]", &in_body), text.size()) << text;
  ASSERT_EQ(std::bit_cast<uint64_t>(in_body), std::bit_cast<uint64_t>(want)) << text;
}

// n / 10^k as decimal text with k fraction digits ("123.45" for 12345, 2).
std::string DecimalText(unsigned __int128 n, int k, bool negative) {
  std::string digits;
  do {
    digits.insert(digits.begin(), char('0' + int(n % 10)));
    n /= 10;
  } while (n);
  if (int(digits.size()) <= k) digits.insert(0, size_t(k + 1 - int(digits.size())), '0');
  digits.insert(digits.end() - k, '.');
  if (negative) digits.insert(digits.begin(), '-');
  return digits;
}

TEST(JsonNumber, LongMantissasRoundAsFromCharsDoes) {
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> magnitude(-7, 15);
  char buf[64];
  for (int i = 0; i < 100000; ++i) {
    const double v = std::pow(10.0, magnitude(rng)) * (rng() % 2 ? -1 : 1);
    for (int precision : {16, 17, 18, 19}) {
      std::snprintf(buf, sizeof buf, "%.*f", std::max(1, precision - 1 - int(std::floor(std::log10(std::fabs(v))))), v);
      ExpectParsesAsFromChars(buf);
    }
    // Near the midpoint of |v| and its upper neighbour: mid * 10^k, for the
    // k that gives it 19 digits, truncated, and the integers around it.
    int exponent = 0;
    const double fraction = std::frexp(std::fabs(v), &exponent);  // |v| = fraction * 2^exponent
    const uint64_t twice_mid = (uint64_t(std::ldexp(fraction, 53)) << 1) | 1;  // mid = twice_mid * 2^(exponent - 54)
    const int k = 18 - int(std::floor(std::log10(std::fabs(v))));
    if (k < 1 || k > 22) continue;
    unsigned __int128 scaled = twice_mid;  // < 2^54 * 10^22 < 2^128
    for (int j = 0; j < k; ++j) scaled *= 10;
    const unsigned __int128 truncated = scaled >> (54 - exponent);  // exponent >= -23 here
    for (int d = 0; d < 4; ++d) ExpectParsesAsFromChars(DecimalText(truncated - 1 + unsigned(d), k, v < 0));
    if (::testing::Test::HasFailure()) return;
  }
  // Exact ties: odd multiples of half the spacing of doubles in
  // [2^(e-1), 2^e), (2^53 + odd) * 2^(e-54), as decimals with at least one
  // fraction digit.
  for (int e = 50; e <= 62; ++e) {
    for (int j = 0; j < 2000; ++j) {
      const uint64_t tie = (uint64_t(1) << 53) | (rng() & ((uint64_t(1) << 53) - 1)) | 1;
      unsigned __int128 n = tie;
      int places = 1;
      if (e < 54) {
        places = 54 - e;  // tie / 2^places = tie * 5^places / 10^places
        for (int q = 0; q < places; ++q) n *= 5;
      } else {
        n = (n << (e - 54)) * 10;
      }
      ExpectParsesAsFromChars(DecimalText(n, places, j % 2));
    }
  }
  for (const char* text : {"9007199254740993.0", "9007199254740995.0", "4503599627370497.5", "4503599627370496.5",
                           "2251799813685248.25", "2251799813685248.75", "1125899906842624.125", "-9007199254740993.00",
                           "1844674407370955161.5", "0.1000000000000000055", "0.1000000000000000056",
                           "1.000000000000000000", "9999999999999999999.0", "0.0000000000000000001"}) {
    ExpectParsesAsFromChars(text);
  }
}

// The grammar written out character by character, as the parser once was:
// the length of the JSON number at the start of `s`, 0 when there is none.
size_t ReferenceLength(std::string_view s) {
  auto digit = [&](size_t i) { return i < s.size() && s[i] >= '0' && s[i] <= '9'; };
  size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  if (!digit(i)) return 0;
  if (s[i] == '0') {
    ++i;
  } else {
    while (digit(i)) ++i;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digit(i)) return 0;
    while (digit(i)) ++i;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digit(i)) return 0;
    while (digit(i)) ++i;
  }
  return i;
}

// ParseJsonNumberPrefix on `text` against the plain grammar (the length) and
// from_chars (the value, bit for bit, where it is in range; JSON's answer for
// out of range is checked above). True when a value was compared.
bool MatchesTheReferences(const std::string& text) {
  double got = 0;
  const size_t len = ParseJsonNumberPrefix(text, &got);
  EXPECT_EQ(len, ReferenceLength(text)) << "'" << text << "'";
  if (len == 0 || len != ReferenceLength(text)) return false;
  double want = 0;
  const auto r = std::from_chars(text.data(), text.data() + len, want);
  EXPECT_EQ(size_t(r.ptr - text.data()), len) << "'" << text << "'";
  if (r.ec == std::errc::result_out_of_range) return false;
  EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << "'" << text.substr(0, len) << "': " << got << " vs " << want;
  return true;
}

// The eight-digits-at-a-time scan: every length of digit run, on both sides
// of the point, ended by every byte (the ASCII neighbours of the digits '/'
// and ':', bytes >= 0x80, NUL) or by the end of the text, with from_chars as
// the reference value and the plain grammar as the reference length.
TEST(JsonNumber, DigitRunsOfEveryLengthEndWhereTheGrammarSays) {
  std::mt19937_64 rng(5);
  auto digits = [&](int n, bool nonzero_first) {
    std::string d;
    for (int k = 0; k < n; ++k) d += char('0' + ((k == 0 && nonzero_first) ? 1 + rng() % 9 : rng() % 10));
    return d;
  };
  const std::string enders[] = {"", "/", ":", ",", "]", " ", std::string(1, '\0'), "\x80", "\xff", "x", ".", "e", "-"};
  int checked = 0;
  for (int int_len = 1; int_len <= 25; ++int_len) {
    for (int frac_len = 0; frac_len <= 25; ++frac_len) {
      for (const std::string& ender : enders) {
        std::string text = (rng() & 1) ? "-" : "";
        text += digits(int_len, true);
        if (frac_len > 0) {
          text += '.';
          text += digits(frac_len, false);
        }
        if (rng() % 4 == 0) {
          text += 'e';
          text += std::to_string(int(rng() % 60) - 30);
        }
        text += ender;
        checked += MatchesTheReferences(text);
        // With 16 bytes or more after the sign the common form "ddd.ddd" is
        // read from one window (ParseCommonDecimal): the same again, padded.
        checked += MatchesTheReferences(text + "]]]]]]]]]]]]]]]]");
        checked += MatchesTheReferences(text + "1111111111111111");
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

// Random strings over the characters numbers are made of (and their
// neighbours): the parser's length is the grammar's, its value from_chars'.
TEST(JsonNumber, RandomTextParsesAsTheGrammarSays) {
  std::mt19937_64 rng(8);
  const std::string alphabet = "0123456789000111999.-+eE/: x";
  int numbers = 0;
  for (int i = 0; i < 300000; ++i) {
    std::string text;
    const int n = 1 + int(rng() % 30);
    for (int k = 0; k < n; ++k) text += alphabet[rng() % alphabet.size()];
    numbers += MatchesTheReferences(text);
    numbers += MatchesTheReferences(text + ",000000000000000");  // room for the 16-byte window
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(numbers, 30000);
}

// ParseJsonNumberSpans: two numbers whose ends the caller knows, as in a
// compact pair "[x,z]". Whether each span is exactly one number must be the
// grammar's answer and the values from_chars', for spans of every shape the
// vector path takes (up to 16 bytes, no exponent: the point at every place,
// signs, leading zeros) and random text around and in them, with the spans
// near the body's start (fewer than 16 bytes before their end) too.
bool SpansMatchTheReferences(const std::string& prefix, const std::string& x, const std::string& z) {
  // Sometimes nothing after the pair but its ']', sometimes the 16 bytes ParseJsonNumberPrefix's window needs.
  const std::string text = prefix + x + "," + z + "]" + std::string((x.size() + z.size()) % 2 ? 0 : 16, ']');
  const size_t x_first = prefix.size(), x_last = x_first + x.size();
  const size_t z_first = x_last + 1, z_last = z_first + z.size();
  const bool want = !x.empty() && !z.empty() && ReferenceLength(x) == x.size() && ReferenceLength(z) == z.size();
  double got_x = 0, got_z = 0;
  const bool got = ParseJsonNumberSpans(text, x_first, x_last, z_first, z_last, &got_x, &got_z);
  EXPECT_EQ(got, want) << "'" << x << "', '" << z << "' after '" << prefix << "'";
  if (!got || !want) return false;
  for (const auto& [span, value] : {std::pair{x, got_x}, std::pair{z, got_z}}) {
    double reference = 0;
    if (std::from_chars(span.data(), span.data() + span.size(), reference).ec != std::errc{}) return false;
    EXPECT_EQ(std::bit_cast<uint64_t>(value), std::bit_cast<uint64_t>(reference)) << "'" << span << "'";
  }
  return true;
}

TEST(JsonNumber, SpansOfEveryShortShapeParseAsTheGrammarSays) {
  std::mt19937_64 rng(21);
  const auto digits = [&](int n, bool nonzero_first) {
    std::string d;
    for (int k = 0; k < n; ++k) d += char('0' + ((k == 0 && nonzero_first) ? 1 + rng() % 9 : rng() % 10));
    return d;
  };
  const std::string hand[] = {"0", "-0", "0.0", "-0.0", "00", "01", "-01", "0.5", "-0.5", "1.", ".5", "-.5", "-",
                              "--1", "1.2.3", "1e5", "1E+5", "2e-3", "+1", " 1", "1 ", "1,", "123456789012345",
                              "-123456789012345", "1234567890123456", "12345678.1234567", "9007199254740993",
                              "0.000000000000001", "99999999999999.9", "1e999", "-1e999"};
  int numbers = 0;
  for (const std::string& x : hand) {
    for (const std::string& z : hand) numbers += SpansMatchTheReferences(std::string(20, '['), x, z);
  }
  for (int integer = 0; integer <= 16; ++integer) {
    for (int fraction = 0; fraction <= 16; ++fraction) {
      for (int trial = 0; trial < 20; ++trial) {
        std::string x = rng() % 2 ? "-" : "";
        x += integer == 0 ? "0" : digits(integer, rng() % 8 != 0);  // now and then a leading zero
        if (fraction > 0) (x += '.') += digits(fraction, false);
        const std::string z = rng() % 2 ? x : std::to_string(int(rng() % 2000) - 1000) + ".25";
        const std::string prefix(rng() % 24, "[,]"[rng() % 3]);
        numbers += SpansMatchTheReferences(prefix, x, z) + SpansMatchTheReferences(prefix, z, x);
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  const std::string alphabet = "0123456789000111999.-+eE/: x,]";
  for (int i = 0; i < 200000; ++i) {
    std::string parts[3];
    for (std::string& part : parts) {
      const int n = int(rng() % 19);
      for (int k = 0; k < n; ++k) part += alphabet[rng() % alphabet.size()];
    }
    numbers += SpansMatchTheReferences(parts[0], parts[1], parts[2]);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(numbers, 10000);
}

// Spans of 17-34 bytes, the numbers a JSON writer prints for computed
// doubles, which the vector path reads (up to 21 bytes) from two 16-byte
// windows: every split of up to 19 digits (and a few more) around the
// point, leading zeros and signs, the shortest forms of random doubles, and
// random text, each after a prefix long enough for both windows (and
// sometimes not).
TEST(JsonNumber, SpansOfNumbersPrintedInFullParseAsTheGrammarSays) {
  std::mt19937_64 rng(34);
  const auto digits = [&](int n, bool nonzero_first) {
    std::string d;
    for (int k = 0; k < n; ++k) d += char('0' + ((k == 0 && nonzero_first) ? 1 + rng() % 9 : rng() % 10));
    return d;
  };
  const auto prefix = [&] { return std::string(rng() % 8 == 0 ? rng() % 32 : 32 + rng() % 8, "[,]"[rng() % 3]); };
  int numbers = 0;
  for (int integer = 0; integer <= 21; ++integer) {
    for (int fraction = 0; fraction <= 22; ++fraction) {
      for (int trial = 0; trial < 12; ++trial) {
        std::string x = rng() % 2 ? "-" : "";
        x += integer == 0 ? "0" : digits(integer, rng() % 8 != 0);  // now and then a leading zero
        if (fraction > 0) (x += '.') += digits(fraction, false);
        if (rng() % 16 == 0) x[rng() % x.size()] = "e.-x"[rng() % 4];  // now and then damaged
        const std::string z = rng() % 2 ? x : std::to_string(int(rng() % 2000) - 1000) + ".125";
        const std::string p = prefix();
        numbers += SpansMatchTheReferences(p, x, z) + SpansMatchTheReferences(p, z, x);
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  std::uniform_real_distribution<double> magnitude(-8, 19);
  char buf[64];
  for (int i = 0; i < 50000; ++i) {
    const double v = std::pow(10.0, magnitude(rng)) * (rng() % 2 ? -1 : 1);
    const std::string x(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    std::snprintf(buf, sizeof buf, "%.*f", int(rng() % 20), v);
    numbers += SpansMatchTheReferences(prefix(), x, buf);
    if (::testing::Test::HasFailure()) return;
  }
  const std::string alphabet = "0123456789000111999.-+eE/: x,]";
  for (int i = 0; i < 100000; ++i) {
    std::string parts[2];
    for (std::string& part : parts) {
      const int n = 15 + int(rng() % 19);
      for (int k = 0; k < n; ++k) part += alphabet[rng() % 20 < 17 ? rng() % 10 : rng() % alphabet.size()];
    }
    numbers += SpansMatchTheReferences(prefix(), parts[0], parts[1]);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(numbers, 50000);
}

// The vector read takes the 16 (or 32) bytes that end where a number ends: at the
// body's first bytes it must not look before them, nor past the body's end
// anywhere. Spans at both edges of a text between unreadable pages.
TEST(JsonNumber, SpansAtTheTextsEdgesAreReadInsideIt) {
  using terrain::testing::GuardedText;
  for (const std::string& pair : {std::string("1.5,-2.25"), std::string("7,8"), std::string("-1234567.125,0.5"),
                                  std::string("123456789012345,-9.75"), std::string("1e3,2"),
                                  std::string("-3104.8712403216446,12007.51130429513"),
                                  std::string("0.1,1844674407370955161.5")}) {
    const size_t comma = pair.find(',');
    for (const std::string& pad : {std::string(), std::string(5, ']'), std::string(20, ']'), std::string(40, ']')}) {
      for (const bool at_end : {false, true}) {
        const std::string text = at_end ? pad + pair : pair + pad;
        const GuardedText guarded(text, at_end ? GuardedText::Edge::kEnd : GuardedText::Edge::kStart);
        const size_t first = at_end ? pad.size() : 0;
        double x = 0, z = 0, want_x = 0, want_z = 0;
        ASSERT_TRUE(ParseJsonNumberSpans(guarded.view(), first, first + comma, first + comma + 1,
                                         first + pair.size(), &x, &z))  // a stray read ends the test here
            << text;
        std::from_chars(pair.data(), pair.data() + comma, want_x);
        std::from_chars(pair.data() + comma + 1, pair.data() + pair.size(), want_z);
        EXPECT_EQ(x, want_x) << text;
        EXPECT_EQ(z, want_z) << text;
      }
    }
  }
}

TEST(JsonNumber, FormatsIntegersWithoutAFractionAndNonFiniteAsNull) {
  std::string s;
  AppendJsonNumber(s, 415.0);
  EXPECT_EQ(s, "415");
  s.clear();
  AppendJsonNumberOrNull(s, std::nan(""));
  s += ',';
  AppendJsonNumberOrNull(s, std::numeric_limits<double>::infinity());
  s += ',';
  AppendJsonNumberOrNull(s, 0.1);
  EXPECT_EQ(s, "null,null,0.1");
}

// The chunked array writer against one AppendJsonNumberOrNull a value,
// across chunk edges (256 values), after existing text, with NaN, infinities,
// the longest doubles (24 characters), random bit patterns and heights.
TEST(JsonNumber, ArrayWriterWritesWhatOneNumberAtATimeWrites) {
  std::mt19937_64 rng(11);
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> special = {-2.2250738585072014e-308, -1.7976931348623157e+308, -5e-324, -0.0, 0.0,
                                       std::nan(""), inf, -inf, 553.2462158203125, 1e21, 1e-7};
  for (size_t n : {size_t(0), size_t(1), size_t(2), size_t(255), size_t(256), size_t(257), size_t(513), size_t(2000)}) {
    std::vector<double> values(n);
    for (size_t i = 0; i < n; ++i) {
      // Specials, random bit patterns (mostly huge or tiny), and heights (the exact path).
      values[i] = i % 7 == 0   ? special[(i / 7) % special.size()]
                  : i % 2 == 0 ? std::bit_cast<double>(rng())
                               : double(int64_t(rng() % 2000000) - 1000000) / 97.0;
    }
    std::string expected = "{\"heights\":[";
    for (size_t i = 0; i < n; ++i) {
      if (i) expected += ',';
      AppendJsonNumberOrNull(expected, values[i]);
    }
    std::string got = "{\"heights\":[";
    AppendJsonNumbersOrNull(got, values);
    EXPECT_EQ(got, expected) << n << " values";
  }
  std::string longest;
  AppendJsonNumbersOrNull(longest, std::vector<double>(300, -2.2250738585072014e-308));
  EXPECT_EQ(longest.size(), 300 * 24 + 299);
}

}  // namespace
}  // namespace terrain::api
