// Numbers as JSON writes them: a strict parser for query strings and request
// bodies, and a shortest round-trip formatter for answers.
//
// Accepted: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)? and nothing else
// (no "0x10", "1,5", "+1", ".5", "nan", "inf", "", surrounding spaces).
// Values too large for a double parse as +/-infinity; callers reject those
// where a finite number is required.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace terrain::api {

// Parses the JSON number at the start of `text` into *value in one pass;
// returns its length, 0 when `text` does not start with one.
size_t ParseJsonNumberPrefix(std::string_view text, double* value);

// Whether text[x_first, x_last) and text[z_first, z_last), both inside
// `text`, are each exactly one JSON number, parsed into *x and *z as
// ParseJsonNumberPrefix parses them (*x and *z are unspecified when not),
// for a caller that already knows where the numbers end. Numbers of up to 16
// bytes without an exponent are read from the 16 bytes that end where they
// end in a few vector steps (with SSE4.1, when at least 16 bytes of `text`
// are there), and those of up to 21 bytes and 19 digits (doubles printed in
// full) from the 32 bytes that end there; anything else, both numbers then,
// goes through ParseJsonNumberPrefix. With `vector_misses`, pairs the vector steps could
// not read are counted there, and from kVectorMissLimit on they are no
// longer tried: a body written another way (exponents) pays for them only
// a few times.
inline constexpr unsigned kVectorMissLimit = 8;
bool ParseJsonNumberSpans(std::string_view text, size_t x_first, size_t x_last, size_t z_first, size_t z_last,
                          double* x, double* z, unsigned* vector_misses = nullptr);

// Length of the JSON number at the start of `text`, 0 when there is none.
size_t JsonNumberLength(std::string_view text);

// The whole of `text` as a JSON number, correctly rounded; nullopt when
// `text` is not exactly one JSON number.
std::optional<double> ParseJsonNumber(std::string_view text);

// Appends the shortest decimal that parses back to exactly `value` (which
// must be finite), e.g. 415, 0.1, 1e+300: what std::to_chars writes
// (WriteShortestDouble in shortest_double.h).
void AppendJsonNumber(std::string& out, double value);

// Appends `value`, or `null` when it is NaN or infinite.
void AppendJsonNumberOrNull(std::string& out, double value);

// The text AppendJsonNumberOrNull appends, for messages ("-84.41333333333333",
// not std::to_string's "-84.413333").
std::string JsonNumberText(double value);

// Appends the values as AppendJsonNumberOrNull would, separated by commas
// ("1.5,null,2"): the body of a JSON array. Writes straight into `out` a
// few hundred numbers at a time, without a copy or a capacity check a number.
void AppendJsonNumbersOrNull(std::string& out, std::span<const double> values);

}  // namespace terrain::api
