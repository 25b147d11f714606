#include "api/json_number.h"

#include "api/decimal_powers.h"
#include "api/shortest_double.h"
#include "api/simd.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstring>
#include <cstdint>
#include <cmath>
#include <limits>

#if TERRAIN_X86_SIMD
#include <immintrin.h>
#endif

namespace terrain::api {

namespace {
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

namespace {

// The slow, always-right path: from_chars, with JSON's answer for overflow.
double ParseWithFromChars(std::string_view s, bool tiny) {
  double value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  (void)ptr;
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves the value alone on overflow and underflow; `tiny`
    // (from the caller's decimal order of the value) says which it was.
    const bool negative = s[0] == '-';
    if (tiny) return negative ? -0.0 : 0.0;
    return negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  }
  return value;
}

constexpr double kExactPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

using uint128_t = unsigned __int128;

// kPowersOfFive[k] = 5^k for k in 0..22, all below 2^52.
constexpr auto kPowersOfFive = [] {
  std::array<uint64_t, 23> powers{};
  powers[0] = 1;
  for (size_t k = 1; k < powers.size(); ++k) powers[k] = powers[k - 1] * 5;
  return powers;
}();
static_assert(kPowersOfFive[22] < (uint64_t(1) << 52));

// (high * 2^64 + low) / divisor and its remainder, for high < divisor (so
// the quotient fits 64 bits): one divq on x86-64, where the compiler would
// call the general 128-bit division.
uint64_t DivideNarrow(uint64_t high, uint64_t low, uint64_t divisor, uint64_t* remainder) {
#if defined(__x86_64__)
  uint64_t quotient, rest;
  asm("divq %4" : "=a"(quotient), "=d"(rest) : "a"(low), "d"(high), "rm"(divisor) : "cc");
  *remainder = rest;
  return quotient;
#else
  const uint128_t numerator = (uint128_t(high) << 64) | low;
  *remainder = uint64_t(numerator % divisor);
  return uint64_t(numerator / divisor);
#endif
}

// mantissa / 10^k correctly rounded, for a mantissa of 54-64 bits (above
// Clinger's fast path: the 16-19 significant digits of a double printed in
// full, as most JSON writers do) and k in 1..22. 10^k = 5^k * 2^k with
// 5^k < 2^52, so the value is mantissa / 5^k scaled by a power of two,
// which is exact. The quotient is taken to 63-64 bits with the remainder
// as a sticky bit in its lowest place; rounding that to 53 bits is rounding
// the exact quotient (at least ten bits are dropped, and the sticky bit
// only breaks what would be a tie), and the power of two, 2^-83 to 2^-3
// here, keeps the value normal.
double DivideByPowerOfTen(uint64_t mantissa, int k) {
  const uint64_t divisor = kPowersOfFive[k];
  const int shift = 63 - std::bit_width(mantissa) + std::bit_width(divisor);  // 2..61
  uint64_t remainder = 0;
  const uint64_t quotient =
      DivideNarrow(mantissa >> (64 - shift), mantissa << shift, divisor, &remainder) | uint64_t(remainder != 0);
  return double(quotient) * std::bit_cast<double>(uint64_t(1023 - shift - k) << 52);
}

int CountTrailingZeros128(uint128_t v) {  // v != 0
  const uint64_t low = uint64_t(v);
  return low ? std::countr_zero(low) : 64 + std::countr_zero(uint64_t(v >> 64));
}

// The value of eight decimal digits held one a byte (0-9, the first digit in
// the lowest byte, as a little-endian load of the text minus '0' gives them):
// the SWAR reduction of Lemire's fast_float (parse_eight_digits_unrolled).
uint32_t EightDigits(uint64_t v) {
  v = v * 10 + (v >> 8);  // pairs of digits in bytes 0, 2, 4, 6
  v = (((v & 0x000000FF000000FFull) * (100 + (1000000ull << 32))) +
       (((v >> 16) & 0x000000FF000000FFull) * (1 + (10000ull << 32)))) >> 32;
  return uint32_t(v);
}

// The high bit of each byte of `value` (text XOR '0' a byte) that is not a digit
// (no carry crosses a byte).
uint64_t NonDigitBytes(uint64_t value) {
  return (((value & 0x7F7F7F7F7F7F7F7Full) + 0x7676767676767676ull) | value) & 0x8080808080808080ull;
}

// The length of the run of ASCII digits at p (before end), folded into
// *mantissa (modulo 2^64: callers use it only for runs of 19 digits in all).
// Eight bytes a step, without a branch per character: a digit run of a
// coordinate ends at an unpredictable place.
[[gnu::always_inline]] inline size_t DigitRun(const char* p, const char* end, uint64_t* mantissa) {
  size_t run = 0;
  while (true) {
    uint64_t word = 0;  // bytes past the end stay 0, which is not a digit
    const size_t available = size_t(end - p);
    if (available >= 8) [[likely]] {
      std::memcpy(&word, p, 8);  // one load (a copy of variable length would stall the load after it)
    } else {
      std::memcpy(&word, p, available);
    }
    if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
    const uint64_t value = word ^ 0x3030303030303030ull;  // a digit byte becomes 0-9
    const uint64_t not_digit = NonDigitBytes(value);
    const size_t k = not_digit ? size_t(std::countr_zero(not_digit)) / 8 : 8;
    if (k > 0) *mantissa = *mantissa * kPowersOfTen[k] + EightDigits(value << (64 - 8 * k));
    run += k;
    p += k;
    if (k < 8) return run;
  }
}

// The form coordinates come in, 1-7 integer digits, a point, 1-8 fraction
// digits and no exponent ("-14304.125"), with the byte that ends it inside
// one 16-byte window at p (past the sign): both digit runs found by one mask.
// Returns the length from p, or 0 when the text is anything else, which the
// general scan then reads. At most 14 digits, so the mantissa is below 2^53
// and the value is the general scan's exactly (the same Clinger step).
size_t ParseCommonDecimal(const char* p, bool negative, double* out) {
  uint64_t low, high;  // the caller guarantees 16 readable bytes
  std::memcpy(&low, p, 8);
  std::memcpy(&high, p + 8, 8);
  if constexpr (std::endian::native == std::endian::big) {
    low = __builtin_bswap64(low);
    high = __builtin_bswap64(high);
  }
  const uint64_t low_digits = low ^ 0x3030303030303030ull, high_digits = high ^ 0x3030303030303030ull;
  const uint64_t low_stops = NonDigitBytes(low_digits);
  if (low_stops == 0) return 0;  // eight or more integer digits: the general scan
  const unsigned integer_length = unsigned(std::countr_zero(low_stops)) / 8;
  if (integer_length == 0 || p[integer_length] != '.' || (p[0] == '0' && integer_length > 1)) return 0;
  // The first stop after the point, over both words.
  const unsigned fraction_start = integer_length + 1;  // 2..8
  const uint128_t stops = (uint128_t(NonDigitBytes(high_digits)) << 64) | low_stops;
  const uint128_t after_point = stops >> (8 * fraction_start);
  if (after_point == 0) return 0;
  const unsigned fraction_length = unsigned(CountTrailingZeros128(after_point)) / 8;
  if (fraction_length == 0 || fraction_length > 8) return 0;
  const unsigned length = fraction_start + fraction_length;  // the stop's place: <= 15, so <= 14 digits
  if (p[length] == 'e' || p[length] == 'E') return 0;
  const uint128_t digits = (uint128_t(high_digits) << 64) | low_digits;
  const uint64_t fraction_word = uint64_t(digits >> (8 * fraction_start));
  const uint64_t integer_part = EightDigits(low_digits << (64 - 8 * integer_length));
  const uint64_t mantissa =
      integer_part * kPowersOfTen[fraction_length] + EightDigits(fraction_word << (64 - 8 * fraction_length));
  const double v = double(mantissa) / kExactPowersOfTen[fraction_length];
  *out = std::bit_cast<double>(std::bit_cast<uint64_t>(v) | (uint64_t(negative) << 63));
  return length;
}

}  // namespace

size_t ParseJsonNumberPrefix(std::string_view s, double* out) {
  // One pass checks the grammar and gathers the decimal mantissa and
  // exponent, eight digits at a time. When the digits fit 19 (so the
  // mantissa fits 64 bits), the mantissa fits 2^53 and the power of ten is
  // exact (|exponent| <= 22), one multiplication or division is correctly
  // rounded (Clinger's fast path). A longer mantissa of at most 19 digits
  // over a power of ten up to 10^22 (a double printed in full) takes one
  // integer division; anything else goes to from_chars.
  const char* const begin = s.data();
  const char* const end = begin + s.size();
  const char* p = begin;
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  if (end - p >= 16) {
    if (const size_t length = ParseCommonDecimal(p, negative, out)) return size_t(p - begin) + length;
  }
  if (p >= end) return 0;
  uint64_t mantissa = 0;
  size_t digits = 0;          // integer and fraction digits, leading zeros included
  size_t integer_digits = 0;  // of a number that does not start "0"
  if (*p == '0') {
    ++p;  // JSON allows no other digit after a leading zero: the caller sees it
  } else if (IsDigit(*p)) {
    integer_digits = digits = DigitRun(p, end, &mantissa);
    p += digits;
  } else {
    return 0;
  }
  int64_t exponent = 0;
  if (p < end && *p == '.') {
    ++p;
    const size_t fraction = DigitRun(p, end, &mantissa);
    if (fraction == 0) return 0;
    p += fraction;
    digits += fraction;
    exponent = -int64_t(fraction);
  }
  int64_t written_exponent = 0;
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool exp_negative = false;
    if (p < end && (*p == '+' || *p == '-')) exp_negative = *p++ == '-';
    if (p >= end || !IsDigit(*p)) return 0;
    while (p < end && IsDigit(*p)) {
      if (written_exponent < 100000) written_exponent = written_exponent * 10 + (*p - '0');
      ++p;
    }
    if (exp_negative) written_exponent = -written_exponent;
    exponent += written_exponent;
  }
  const size_t length = size_t(p - begin);
  if (digits <= 19 && mantissa < (uint64_t(1) << 53) && exponent >= -22 && exponent <= 22) {
    double v = double(mantissa);
    v = exponent >= 0 ? v * kExactPowersOfTen[exponent] : v / kExactPowersOfTen[-exponent];
    // The sign as a bit, not a branch: coordinates' signs are random, so a
    // branch here would be mispredicted half the time.
    *out = std::bit_cast<double>(std::bit_cast<uint64_t>(v) | (uint64_t(negative) << 63));
  } else if (digits <= 19 && exponent >= -22 && exponent < 0) {
    // digits <= 19: the mantissa fits 64 bits (and is >= 2^53 here).
    const double v = DivideByPowerOfTen(mantissa, int(-exponent));
    *out = std::bit_cast<double>(std::bit_cast<uint64_t>(v) | (uint64_t(negative) << 63));
  } else {
    // The value lies in [10^(order-1), 10^order) with order = integer digits
    // + written exponent, give or take the fraction's leading zeros: out of
    // range at order <= 0 is underflow, above it overflow.
    *out = ParseWithFromChars(s.substr(0, length), int64_t(integer_digits) + written_exponent <= 0);
  }
  return length;
}

namespace {

#if TERRAIN_X86_SIMD
// For a decimal point at byte p of a 16-byte window (16: none), the shuffle
// that moves the bytes before it one place on, over the point, and a zero
// in at byte 0: the digits then stand together at the window's end.
struct PointClosingShuffles {
  alignas(16) uint8_t at[17][16];
  constexpr PointClosingShuffles() : at{} {
    for (int p = 0; p <= 16; ++p) {
      for (int j = 0; j < 16; ++j) at[p][j] = uint8_t(j > p || p == 16 ? j : j > 0 ? j - 1 : 0x80);
    }
  }
};
constexpr PointClosingShuffles kPointClosingShuffles;

// 16 zero bytes then 16 of 0xFF: the 16 from offset 16 - k keep bytes k.. .
alignas(16) constexpr uint8_t kKeepFrom[32] = {0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
                                               0,    0,    0,    0,    0,    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
                                               0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};

// Sixteen digit values (0-9, a byte each) as two integers of eight digits,
// in lanes 0 and 1: pairs, fours, then eights (the first of two is the
// higher in the text).
[[gnu::target("sse4.1"), gnu::always_inline]] inline __m128i DigitEights(__m128i digits) {
  const __m128i pairs = _mm_maddubs_epi16(digits, _mm_set1_epi16(0x010A));
  const __m128i fours = _mm_madd_epi16(pairs, _mm_set1_epi32(0x00010064));
  return _mm_madd_epi16(_mm_packus_epi32(fours, fours), _mm_set1_epi32(0x00012710));
}

// text[first, last) (1-16 bytes, the 16 before `last` readable) as
// -?(0|[1-9][0-9]*)(\.[0-9]+)?: true with its digits as an integer, the
// count of those after the point, and the sign; false for anything else,
// which the general parser then decides.
struct Decimal {
  uint64_t mantissa;
  unsigned fraction_digits;
  bool negative;
};
[[gnu::target("sse4.1"), gnu::always_inline]] inline bool ReadShortDecimal(const char* first, const char* last,
                                                                                 Decimal* out) {
  const unsigned length = unsigned(last - first);
  const __m128i text = _mm_loadu_si128(reinterpret_cast<const __m128i*>(last - 16));
  const __m128i digits = _mm_sub_epi8(text, _mm_set1_epi8('0'));
  const __m128i is_digit = _mm_cmpeq_epi8(_mm_min_epu8(digits, _mm_set1_epi8(9)), digits);
  const unsigned digit_bits = unsigned(_mm_movemask_epi8(is_digit));
  const unsigned point_bits = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(text, _mm_set1_epi8('.'))));
  const bool negative = *first == '-';
  // Bit k stands for byte k of the window; the number's bytes are the last `length`.
  const unsigned number = (0xFFFFu << (16 - length + unsigned(negative))) & 0xFFFFu;  // without the sign
  const unsigned point = point_bits & number;
  if (number == 0 || (point & (point - 1)) != 0 || (digit_bits & number) != (number & ~point)) return false;
  const unsigned start = unsigned(std::countr_zero(number));               // the first digit
  const unsigned point_at = point ? unsigned(std::countr_zero(point)) : 16;  // 16: no point
  // A digit on both sides of the point, no leading zero. (16 bytes hold at
  // most 15 digits and a point, below 2^53 and exact, or 16 digits and no
  // point, which the conversion to double rounds correctly.)
  if (point_at == start || point_at == 15) return false;
  if (first[start - (16 - length)] == '0' && start + 1 < point_at) return false;
  const __m128i keep = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kKeepFrom + 16 - start));
  const __m128i values = _mm_and_si128(_mm_and_si128(digits, is_digit), keep);  // 0-9, zeros elsewhere
  const __m128i packed = _mm_shuffle_epi8(
      values, _mm_load_si128(reinterpret_cast<const __m128i*>(kPointClosingShuffles.at[point_at])));
  const __m128i eights = DigitEights(packed);
  const uint64_t mantissa = uint64_t(uint32_t(_mm_cvtsi128_si32(eights))) * 100000000u +
                            uint32_t(_mm_extract_epi32(eights, 1));
  out->mantissa = mantissa;
  out->fraction_digits = point ? 15 - point_at : 0;
  out->negative = negative;
  return true;
}

// Both numbers of a pair, their two divisions in one instruction (division
// is the slowest step, and the pair's are independent).
[[gnu::target("sse4.1")]] bool ParseShortDecimalPairSse41(const char* x_first, const char* x_last,
                                                                   const char* z_first, const char* z_last,
                                                                   double* x, double* z) {
  Decimal a, b;
  if (!ReadShortDecimal(x_first, x_last, &a) || !ReadShortDecimal(z_first, z_last, &b)) return false;
  const __m128d quotients = _mm_div_pd(_mm_set_pd(double(int64_t(b.mantissa)), double(int64_t(a.mantissa))),
                                       _mm_set_pd(kExactPowersOfTen[b.fraction_digits], kExactPowersOfTen[a.fraction_digits]));
  const __m128i signs = _mm_set_epi64x(int64_t(uint64_t(b.negative) << 63), int64_t(uint64_t(a.negative) << 63));
  const __m128d signed_quotients = _mm_or_pd(quotients, _mm_castsi128_pd(signs));
  _mm_storel_pd(x, signed_quotients);
  _mm_storeh_pd(z, signed_quotients);
  return true;
}

// text[first, last) (17-21 bytes, the 32 before `last` readable) as
// -?(0|[1-9][0-9]*)(\.[0-9]+)? with at most 19 digits (a double printed in
// full): true with its digits as an integer, the count of those after the
// point, and the sign; false for anything else, which the general parser
// then decides. ReadShortDecimal over two windows: the point is closed in
// whichever holds it (in the later one, the earlier one's last byte moves
// over into it), and the digits then stand together at the end, at most
// three of them in the earlier window.
[[gnu::target("sse4.1"), gnu::always_inline]] inline bool ReadLongDecimal(const char* first, const char* last,
                                                                                Decimal* out) {
  const unsigned length = unsigned(last - first);
  const __m128i early_text = _mm_loadu_si128(reinterpret_cast<const __m128i*>(last - 32));
  const __m128i late_text = _mm_loadu_si128(reinterpret_cast<const __m128i*>(last - 16));
  const __m128i early_digits = _mm_sub_epi8(early_text, _mm_set1_epi8('0'));
  const __m128i late_digits = _mm_sub_epi8(late_text, _mm_set1_epi8('0'));
  const __m128i early_is_digit = _mm_cmpeq_epi8(_mm_min_epu8(early_digits, _mm_set1_epi8(9)), early_digits);
  const __m128i late_is_digit = _mm_cmpeq_epi8(_mm_min_epu8(late_digits, _mm_set1_epi8(9)), late_digits);
  const uint32_t digit_bits =
      uint32_t(_mm_movemask_epi8(early_is_digit)) | (uint32_t(_mm_movemask_epi8(late_is_digit)) << 16);
  const uint32_t point_bits = uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(early_text, _mm_set1_epi8('.')))) |
                              (uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(late_text, _mm_set1_epi8('.')))) << 16);
  const bool negative = *first == '-';
  // Bit k stands for byte k of the 32; the number's bytes are the last `length`.
  const uint32_t number = uint32_t(0xFFFFFFFFull << (32 - length + unsigned(negative)));  // without the sign
  const uint32_t point = point_bits & number;
  if ((point & (point - 1)) != 0 || (digit_bits & number) != (number & ~point)) return false;
  const unsigned start = unsigned(std::countr_zero(number));               // the first digit, <= 16
  const unsigned point_at = point ? unsigned(std::countr_zero(point)) : 32;  // 32: no point
  if (point_at == start || point_at == 31) return false;
  if (first[negative] == '0' && start + 1 < point_at) return false;
  if (32 - start - (point ? 1 : 0) > 19) return false;  // more digits than 64 bits hold
  const __m128i keep = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kKeepFrom + 16 - start));
  const __m128i early_values = _mm_and_si128(_mm_and_si128(early_digits, early_is_digit), keep);
  const __m128i late_values = _mm_and_si128(late_digits, late_is_digit);
  // A point in the late window: the early one moves on a byte (the closing
  // shuffle of a point at 15) and its last byte goes to the late one's first.
  const bool late_point = point_at >= 16 && point_at < 32;
  const unsigned early_close = point_at < 16 ? point_at : late_point ? 15 : 16;
  const unsigned late_close = late_point ? point_at - 16 : 16;
  const __m128i carry = _mm_and_si128(_mm_srli_si128(early_values, 15), _mm_set1_epi8(late_point ? -1 : 0));
  const __m128i early = _mm_shuffle_epi8(
      early_values, _mm_load_si128(reinterpret_cast<const __m128i*>(kPointClosingShuffles.at[early_close])));
  const __m128i late = _mm_or_si128(
      _mm_shuffle_epi8(late_values, _mm_load_si128(reinterpret_cast<const __m128i*>(kPointClosingShuffles.at[late_close]))),
      carry);
  // The late window's two eights of digits, and the early window's second
  // (its first is zero: at most 19 digits, ending at byte 31).
  const __m128i late_eights = DigitEights(late);
  const uint64_t late_value = uint64_t(uint32_t(_mm_cvtsi128_si32(late_eights))) * 100000000u +
                              uint32_t(_mm_extract_epi32(late_eights, 1));
  out->mantissa = uint64_t(uint32_t(_mm_extract_epi32(DigitEights(early), 1))) * 10000000000000000u + late_value;
  out->fraction_digits = point ? 31 - point_at : 0;
  out->negative = negative;
  return true;
}

// One number of 1-21 bytes (the 32 before `last` readable) by the vector
// reads, as the general parser would parse it (the same three conversions
// as its Clinger and division steps); false where they cannot.
[[gnu::target("sse4.1")]] bool ParseDecimalSpanSse41(const char* first, const char* last, double* value) {
  Decimal d;
  if (!(last - first <= 16 ? ReadShortDecimal(first, last, &d) : ReadLongDecimal(first, last, &d))) return false;
  double magnitude;
  if (d.fraction_digits == 0) {
    magnitude = double(d.mantissa);  // the conversion rounds correctly
  } else if (d.mantissa < (uint64_t(1) << 53)) {
    magnitude = double(d.mantissa) / kExactPowersOfTen[d.fraction_digits];  // both exact: Clinger's step
  } else {
    magnitude = DivideByPowerOfTen(d.mantissa, int(d.fraction_digits));
  }
  *value = std::bit_cast<double>(std::bit_cast<uint64_t>(magnitude) | (uint64_t(d.negative) << 63));
  return true;
}

bool HasSse41() {
  static const bool has = __builtin_cpu_supports("sse4.1");
  return has;
}
#endif

}  // namespace

bool ParseJsonNumberSpans(std::string_view text, size_t x_first, size_t x_last, size_t z_first, size_t z_last,
                          double* x, double* z, unsigned* vector_misses) {
#if TERRAIN_X86_SIMD
  const char* const t = text.data();
  if ((vector_misses == nullptr || *vector_misses < kVectorMissLimit) && HasSse41()) {
    if (x_last - x_first - 1 < 16 && z_last - z_first - 1 < 16 && x_last >= 16 && z_last >= 16) {
      if (ParseShortDecimalPairSse41(t + x_first, t + x_last, t + z_first, t + z_last, x, z)) return true;
      if (vector_misses != nullptr) ++*vector_misses;
    } else if (x_last - x_first - 1 < 21 && z_last - z_first - 1 < 21 && x_last >= 32 && z_last >= 32) {
      // Numbers printed in full, one at a time: up to 21 bytes, a sign, 19
      // digits and a point; longer ones cannot be read and would only count
      // misses against the short pairs of the same body.
      if (ParseDecimalSpanSse41(t + x_first, t + x_last, x) && ParseDecimalSpanSse41(t + z_first, t + z_last, z)) {
        return true;
      }
      if (vector_misses != nullptr) ++*vector_misses;
    }
  }
#else
  (void)vector_misses;
#endif
  const auto whole = [&](size_t first, size_t last, double* value) {
    return last > first && ParseJsonNumberPrefix(text.substr(first), value) == last - first;
  };
  return whole(x_first, x_last, x) && whole(z_first, z_last, z);
}

size_t JsonNumberLength(std::string_view s) {
  double ignored;
  return ParseJsonNumberPrefix(s, &ignored);
}

std::optional<double> ParseJsonNumber(std::string_view s) {
  double value;
  const size_t len = ParseJsonNumberPrefix(s, &value);
  if (len == 0 || len != s.size()) return std::nullopt;
  return value;
}

void AppendJsonNumber(std::string& out, double value) {
  char buf[kShortestDoubleRoom];
  out.append(buf, size_t(WriteShortestDouble(buf, value) - buf));
}

std::string JsonNumberText(double value) {
  std::string text;
  AppendJsonNumberOrNull(text, value);
  return text;
}

namespace {

// Writes `value` or null at `out`, which has room for kShortestDoubleRoom; returns the end.
char* WriteJsonNumberOrNull(char* out, double value) {
  if (!std::isfinite(value)) return static_cast<char*>(std::memcpy(out, "null", 4)) + 4;
  return WriteShortestDouble(out, value);
}

}  // namespace

void AppendJsonNumbersOrNull(std::string& out, std::span<const double> values) {
  // Chunks bound what resize() zero-fills beyond the text to one chunk's
  // slack, which stays in cache; the text itself is written once. Each number
  // takes a comma and at most kMaxShortestDoubleChars, and the last one needs
  // kShortestDoubleRoom to be written.
  constexpr size_t kChunk = 256;
  size_t used = out.size();
  for (size_t begin = 0; begin < values.size(); begin += kChunk) {
    const size_t end = std::min(values.size(), begin + kChunk);
    out.resize(used + (end - begin) * (kMaxShortestDoubleChars + 1) + kShortestDoubleRoom);
    char* p = out.data() + used;
    for (size_t i = begin; i < end; ++i) {
      if (i) *p++ = ',';
      p = WriteJsonNumberOrNull(p, values[i]);
    }
    used = size_t(p - out.data());
  }
  out.resize(used);
}

void AppendJsonNumberOrNull(std::string& out, double value) {
  if (std::isfinite(value)) {
    AppendJsonNumber(out, value);
  } else {
    out += "null";
  }
}

}  // namespace terrain::api
