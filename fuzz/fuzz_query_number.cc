// The query-string path: ParseJsonNumber on the whole input (checked against
// glibc's correctly rounded strtod and against its own round trip; the
// answer writer against std::to_chars on that value and on the input's first
// eight bytes taken as a double, with the exponent folded into the range of
// heights now and then), then the
// input as a decoded query string, key=value&key=value (httplib decodes
// before the service sees it), on GET .../height and the GET compatibility
// routes, whose answers must be 2xx-4xx JSON.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "api/json_number.h"
#include "fuzz_util.h"

namespace {

using terrain::api::QueryParams;

bool SameDouble(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The answer writer against std::to_chars, which must write the same characters.
void CheckFormatting(double v) {
  if (!std::isfinite(v)) return;
  std::string ours;
  terrain::api::AppendJsonNumber(ours, v);
  char standard[64];
  const char* end = std::to_chars(standard, standard + sizeof standard, v).ptr;
  FUZZ_CHECK(ours == std::string_view(standard, size_t(end - standard)), "%.17g: ours \"%s\", to_chars \"%.*s\"", v,
             ours.c_str(), int(end - standard), standard);
}

void CheckNumber(std::string_view text) {
  using namespace terrain::api;
  const std::optional<double> v = ParseJsonNumber(text);
  double prefix_value = 0;
  const size_t prefix = ParseJsonNumberPrefix(text, &prefix_value);
  FUZZ_CHECK(prefix == JsonNumberLength(text), "prefix lengths differ");
  FUZZ_CHECK(v.has_value() == (prefix != 0 && prefix == text.size()), "ParseJsonNumber vs prefix length");
  if (!v) return;
  FUZZ_CHECK(SameDouble(*v, prefix_value), "ParseJsonNumber vs ParseJsonNumberPrefix");
  // The reference: strtod is correctly rounded and gives +-HUGE_VAL on
  // overflow and the correctly rounded (sub)normal or zero on underflow.
  const std::string s(text);
  const double want = std::strtod(s.c_str(), nullptr);
  FUZZ_CHECK(SameDouble(*v, want), "ParseJsonNumber(\"%s\") = %.17g, strtod = %.17g", s.c_str(), *v, want);
  if (std::isfinite(*v)) {
    std::string out;
    AppendJsonNumber(out, *v);
    const std::optional<double> back = ParseJsonNumber(out);
    FUZZ_CHECK(back && SameDouble(*back, *v), "round trip of %.17g through \"%s\"", *v, out.c_str());
    CheckFormatting(*v);
  }
}

QueryParams ParseQuery(std::string_view text) {
  QueryParams q;
  while (!text.empty()) {
    const size_t amp = text.find('&');
    const std::string_view pair = text.substr(0, amp);
    const size_t eq = pair.find('=');
    q.emplace(std::string(pair.substr(0, eq)), eq == std::string_view::npos ? "" : std::string(pair.substr(eq + 1)));
    if (amp == std::string_view::npos) break;
    text.remove_prefix(amp + 1);
  }
  return q;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  CheckNumber(text);
  if (size >= 8) {
    uint64_t bits;
    std::memcpy(&bits, data, 8);
    CheckFormatting(std::bit_cast<double>(bits));
    // The same mantissa with a binary exponent of -12 to 55: around the writer's exact range.
    const uint64_t exponent = 1023 - 12 + (bits >> 52) % 68;
    CheckFormatting(std::bit_cast<double>((bits & 0x800FFFFFFFFFFFFFull) | (exponent << 52)));
  }
  const QueryParams query = ParseQuery(text);
  for (const auto& [key, value] : query) CheckNumber(value);
  terrain::fuzz::Get("/v1/terrains/small/height", query);
  terrain::fuzz::Get("/v1/terrains/geo/height", query);
  terrain::fuzz::Get("/v1/geo", query);          // Open Topo Data
  terrain::fuzz::Get("/api/v1/lookup", query);   // Open-Elevation
  return 0;
}
