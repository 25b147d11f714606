#include "api/shortest_double.h"

#include "api/decimal_powers.h"
#include "api/simd.h"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

#if TERRAIN_X86_SIMD
#include <emmintrin.h>
#endif

namespace terrain::api {

namespace {

using uint128 = unsigned __int128;

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Binary exponents (value in [2^E, 2^(E+1))) the exact path takes: from
// 2^-9 (0.00195...) to below 2^53 (9.0e15), which holds every height a
// terrain has. Below that, the shift would reach 64; above it, it drops
// below 2 (and at 2^54 to 0, where the shifts by 64 - shift are undefined).
constexpr int kMinExponent = -9;
constexpr int kMaxExponent = 52;

// v / 2^shift, for shift in 2..63 and a quotient that fits 64 bits.
uint64_t IntegerPart(uint128 v, int shift) {
  return (uint64_t(v >> 64) << (64 - shift)) | (uint64_t(v) >> shift);
}

int DecimalLength(uint64_t v) {
  const int guess = (std::bit_width(v) * 1233) >> 12;  // floor(log10(2) * bits)
  return guess + (v >= kPowersOfTen[guess]);
}

#if !TERRAIN_X86_SIMD
// The eight decimal digits of v < 10^8 as eight ASCII bytes, the first in
// the lowest-order byte (stored first in little-endian memory): 4 + 4, then
// 2 + 2 + 2 + 2, then one a byte, each step on every lane at once
// (multiplying by 10486 / 2^20 divides by 100 and 103 / 2^10 by 10, exactly
// at these sizes).
uint64_t EightDigitsAscii(uint32_t v) {
  const uint64_t fours = (v / 10000) | (uint64_t(v % 10000) << 32);
  const uint64_t hundreds = ((fours * 10486) >> 20) & 0x0000007F0000007Full;
  const uint64_t pairs = hundreds | ((fours - 100 * hundreds) << 16);
  const uint64_t tens = ((pairs * 103) >> 10) & 0x000F000F000F000Full;
  return (tens | ((pairs - 10 * tens) << 8)) + 0x3030303030303030ull;
}
#endif

#if TERRAIN_X86_SIMD
// The eight decimal digits of v < 10^8 as eight 16-bit lanes, the first
// digit in the lowest: 4 + 4 by one multiplication, then each half divided
// by 1000, 100, 10 and 1 at once (multiplying by fixed-point reciprocals)
// and the next higher digits taken off (the SSE2 conversion of
// Wojciech Mula's and Milo Yip's itoa benchmarks).
inline __m128i EightDigitLanes(uint32_t v) {
  const __m128i value = _mm_cvtsi32_si128(int(v));
  const __m128i high_four = _mm_srli_epi64(_mm_mul_epu32(value, _mm_set1_epi32(int(0xd1b71759))), 45);  // v / 10^4
  const __m128i low_four = _mm_sub_epi32(value, _mm_mul_epu32(high_four, _mm_set1_epi32(10000)));
  const __m128i times_four = _mm_slli_epi64(_mm_unpacklo_epi16(high_four, low_four), 2);
  const __m128i spread = _mm_unpacklo_epi32(_mm_unpacklo_epi16(times_four, times_four),
                                            _mm_unpacklo_epi16(times_four, times_four));
  // Lanes a, ab, abc, abcd, e, ef, efg, efgh.
  const __m128i prefixes = _mm_mulhi_epu16(_mm_mulhi_epu16(spread, _mm_setr_epi16(8389, 5243, 13108, int16_t(32768), 8389,
                                                                                  5243, 13108, int16_t(32768))),
                                           _mm_setr_epi16(1 << 7, 1 << 11, 1 << 13, int16_t(1 << 15), 1 << 7, 1 << 11,
                                                          1 << 13, int16_t(1 << 15)));
  return _mm_sub_epi16(prefixes, _mm_slli_epi64(_mm_mullo_epi16(prefixes, _mm_set1_epi16(10)), 16));
}
#endif

// A number's digits as text held in 64-bit words, the first character in
// the lowest byte of the first word (little-endian memory order): 24 digits,
// leading zeros included, then '0's. Read back eight characters at a time
// from any offset by shifting, never through memory at that offset: a load
// that straddles earlier narrower stores stalls on store forwarding.
struct DigitText {
  uint64_t words[7];  // the last only ever shifted out, but read

  explicit DigitText(uint64_t digits) {
    const uint64_t rest = digits / 100000000;
    // digits < 2 10^17, so the first word holds two digits at most.
    uint16_t pair;
    std::memcpy(&pair, kDigitPairs + 2 * (rest / 100000000), 2);
    words[0] = 0x0000303030303030ull | (uint64_t(pair) << 48);
#if TERRAIN_X86_SIMD
    const __m128i text = _mm_add_epi8(_mm_packus_epi16(EightDigitLanes(uint32_t(rest % 100000000)),
                                                       EightDigitLanes(uint32_t(digits % 100000000))),
                                      _mm_set1_epi8('0'));
    words[1] = uint64_t(_mm_cvtsi128_si64(text));
    words[2] = uint64_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(text, text)));
#else
    words[1] = EightDigitsAscii(uint32_t(rest % 100000000));
    words[2] = EightDigitsAscii(uint32_t(digits % 100000000));
#endif
    words[3] = words[4] = words[5] = words[6] = 0x3030303030303030ull;
  }

  // Characters offset..offset+7 (offset <= 40).
  uint64_t At(int offset) const {
    const int word = offset >> 3, bits = (offset & 7) * 8;
    return (words[word] >> bits) | ((words[word + 1] << 1) << (63 - bits));
  }

  // Stores characters offset..offset+23 (offset <= 24) at out, a word at a
  // time (gathered in an array first, they would be reloaded 16 bytes at
  // once and stall).
  void Store24(char* out, int offset) const {
    for (int i = 0; i < 24; i += 8) {
      const uint64_t chunk = At(offset + i);
      std::memcpy(out + i, &chunk, 8);
    }
  }
};

// digits * 10^exponent, in the notation std::to_chars picks. Whole words are
// stored and later ones overwrite what earlier ones left past their place,
// which is why the caller must leave kShortestDoubleRoom.
char* WriteDecimal(char* out, uint64_t digits, int exponent) {
  const int length = DecimalLength(digits);  // at most 17: above 10^17 a digit is always dropped
  const DigitText text(digits);
  const int first = 24 - length;        // where the digits start in `text`
  const int point = length + exponent;  // digits before the decimal point
  const int scientific_length = length + (length > 1) + 4;  // d.ddde+XX: |point - 1| < 100 here
  const int fixed_length = point >= length ? point : point > 0 ? length + 1 : length + 2 - point;
  if (fixed_length <= scientific_length) {
    if (point > 0 && point <= 7 && fixed_length >= 16) {
      // A height's usual shape, "123.45678901234567", in two stores: the last
      // 16 digits where they end, then the first eight characters (the
      // integer part, the point, the first fraction digits) over their head.
      std::memcpy(out + fixed_length - 16, &text.words[1], 8);  // (8 and 8: a 16-byte
      std::memcpy(out + fixed_length - 8, &text.words[2], 8);   // load would stall)
      const uint64_t head = text.At(first);  // the digits from the first on
      const uint64_t before_point = (uint64_t(1) << (8 * point)) - 1;
      const uint64_t after_point = ~((before_point << 8) | 0xFF);  // bytes point + 1 on
      const uint64_t word = (head & before_point) | (uint64_t('.') << (8 * point)) | ((head << 8) & after_point);
      std::memcpy(out, &word, 8);
      return out + fixed_length;
    }
    if (point >= length) {  // an integer: its zeros come from the text's tail (point <= 16)
      text.Store24(out, first);
    } else if (point > 0) {
      text.Store24(out, first);
      out[point] = '.';
      text.Store24(out + point + 1, first + point);
    } else {
      std::memcpy(out, "0.000000", 8);  // point >= -2 in this range
      text.Store24(out + 2 - point, first);
    }
    return out + fixed_length;
  }
  out[0] = char('0' + ((digits / kPowersOfTen[length - 1]) % 10));
  out[1] = '.';
  text.Store24(out + 2, first + 1);
  char* p = out + length + (length > 1);
  const int written = point - 1;
  *p++ = 'e';
  *p++ = written < 0 ? '-' : '+';
  const int magnitude = written < 0 ? -written : written;
  std::memcpy(p, kDigitPairs + 2 * magnitude, 2);
  return p + 2;
}

}  // namespace

char* WriteShortestDouble(char* out, double value) {
  const uint64_t bits = std::bit_cast<uint64_t>(value);
  const int biased_exponent = int((bits >> 52) & 0x7ff);
  const int exponent = biased_exponent - 1023;
  // The digit words are laid out for little-endian memory (DigitText).
  if constexpr (std::endian::native != std::endian::little) {
    return std::to_chars(out, out + kShortestDoubleRoom, value).ptr;
  }
  if (exponent < kMinExponent || exponent > kMaxExponent) {
    return std::to_chars(out, out + kShortestDoubleRoom, value).ptr;
  }
  if (bits >> 63) *out++ = '-';
  // The value is m * 2^(E-52). Everything below is exact integer arithmetic
  // on 4 m 10^k / 2^shift, the factor 4 making the halfway points to the
  // neighbouring doubles integers too. k = -floor((E-52) log10 2) makes the
  // gap between neighbouring doubles w = 10^k 2^(E-52), in [1, 10), at the
  // scale of the last digit: the value is then m w < 2^53 * 10, of 16 or 17
  // digits, and 10^k < 2^64 (k <= 19).
  const uint64_t fraction = bits & ((uint64_t(1) << 52) - 1);
  const uint64_t mantissa = fraction | (uint64_t(1) << 52);
  const int shift = 54 - exponent;                    // 2..63
  const int k = -(((exponent - 52) * 78913) >> 18);   // 0..19
  const uint64_t scale = kPowersOfTen[k];
  const uint128 mid = uint128(mantissa * 4) * scale;  // < 2^119
  const uint128 upper = mid + 2 * uint128(scale);
  // At a power of two the next double down is half as far as the next up.
  const uint128 lower = mid - (fraction == 0 ? 1 : 2) * uint128(scale);
  // Round-to-even parsing gives an even mantissa its halfway points too.
  // (In this range the inclusion of the bounds, the lopsided interval at a
  // power of two and the clamp below never change the answer: the bounds,
  // (2m +/- 1) 10^k 2^(E-53), are integers only if k >= 53 - E, never here;
  // a power of two here has an exact decimal of at most 16 digits, farther
  // than the wider half-interval from any shorter one; and the value's
  // nearest integer lies inside the interval, which is at least one wide, or
  // is the value itself at a power of two (2^E 10^k is an integer for
  // E >= -22). They keep the arithmetic that of the general algorithm.)
  const bool bounds_included = (mantissa & 1) == 0;
  const uint64_t below_one = (uint64_t(1) << shift) - 1;

  // The integers in the interval that rounds to the value: [low, high].
  uint64_t high = IntegerPart(upper, shift);
  if ((uint64_t(upper) & below_one) == 0 && !bounds_included) --high;
  uint64_t low = IntegerPart(lower, shift);
  if ((uint64_t(lower) & below_one) != 0 || !bounds_included) ++low;
  const uint64_t whole = IntegerPart(mid, shift);
  uint64_t digits;
  int dropped;
  const uint64_t high_tens = high / 10;
  if ((low + 9) / 10 <= high_tens) {
    // A multiple of ten in the interval: as it is narrower than ten, the
    // only one, and any shorter decimal there is that one too. So the
    // shortest is it without its trailing zeros.
    digits = high_tens;
    dropped = 1;
    while (digits % 10 == 0) {
      digits /= 10;
      ++dropped;
    }
  } else {
    // Every decimal in the interval has this many digits: the one closest
    // to the value, ties to even (`below` is what the integer part left,
    // in units of 2^-shift).
    const uint64_t below = uint64_t(mid) & below_one;
    const uint64_t half = uint64_t(1) << (shift - 1);
    digits = whole + ((below > half) | ((below == half) & (whole & 1)));
    digits = digits < low ? low : digits > high ? high : digits;
    dropped = 0;
  }
  return WriteDecimal(out, digits, dropped - k);
}

}  // namespace terrain::api
