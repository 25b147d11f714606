// Regression tests of what the fuzzers (fuzz/, scripts/fuzz.sh,
// docs/reliability.md) found: each failing input, minimized, replayed here
// in the normal suite. Under the asan preset these also catch the sanitizer
// reports the fuzzers saw (UndefinedBehaviorSanitizer runs there).
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/json_number.h"
#include "api/points_parser.h"
#include "core/profile.h"
#include "core/surface.h"
#include "io/tile_reader.h"
#include "unit/temp_dir.h"

namespace terrain::api {
namespace {

// fuzz_query_number (strtod as the reference): a number whose decimal
// magnitude is out of range was classified by whether its text contains
// "e-", so a huge number written with a negative exponent parsed as 0 and a
// tiny one written without an exponent as infinity.
TEST(FuzzRegression, OutOfRangeNumbersAreClassifiedByMagnitudeNotByTheirExponentSign) {
  const double inf = std::numeric_limits<double>::infinity();
  // 10^400 * 10^-10 = 1e390: too large, so infinity (a finite-only caller rejects it).
  EXPECT_EQ(ParseJsonNumber("1" + std::string(400, '0') + "e-10"), inf);
  EXPECT_EQ(ParseJsonNumber("-1" + std::string(400, '0') + "e-10"), -inf);
  // 10^-401: too small, so zero (with the sign), not infinity.
  const auto tiny = ParseJsonNumber("0." + std::string(400, '0') + "1");
  ASSERT_TRUE(tiny.has_value());
  EXPECT_EQ(*tiny, 0.0);
  EXPECT_FALSE(std::signbit(*tiny));
  const auto negative_tiny = ParseJsonNumber("-0." + std::string(400, '0') + "1");
  ASSERT_TRUE(negative_tiny.has_value());
  EXPECT_EQ(*negative_tiny, 0.0);
  EXPECT_TRUE(std::signbit(*negative_tiny));
  // 1e400 * 1e-800 = 1e-400 and 1e-400 * 1e800 = 1e400 (exponent and digits disagree).
  EXPECT_EQ(ParseJsonNumber("1" + std::string(400, '0') + "e-800"), 0.0);
  EXPECT_EQ(ParseJsonNumber("0." + std::string(399, '0') + "1e800"), inf);
  // The unchanged cases around them.
  EXPECT_EQ(ParseJsonNumber("1e400"), inf);
  EXPECT_EQ(ParseJsonNumber("1e-400"), 0.0);
  EXPECT_EQ(ParseJsonNumber("4.9e-324"), std::numeric_limits<double>::denorm_min());
}

// fuzz_points_binary (UBSan: "null pointer passed as argument 1, which is
// declared to never be null"): an empty body at an address that is not
// 8-byte aligned took the copying path, memcpy(scratch.data() == nullptr,
// body, 0). Harmless in practice, undefined behaviour all the same.
TEST(FuzzRegression, EmptyMisalignedBinaryBodyIsNoPoints) {
  alignas(8) char buffer[8] = {};
  std::vector<Point2> scratch;
  std::span<const Point2> points;
  const auto error = ViewPointsBinary(std::string_view(buffer + 1, 0), 16, scratch, &points);
  EXPECT_FALSE(error.has_value());
  EXPECT_TRUE(points.empty());
}

// fuzz_query_number (std::to_chars as the reference), input "1e14": the
// answer writer read one word past its digit text when writing a one-digit
// number in scientific notation (1e+14). The word was shifted out, so the
// text was right, but the read was undefined behaviour.
TEST(FuzzRegression, OneDigitScientificAnswerStaysInsideTheDigitText) {
  for (const double v : {1e14, 1e15, 2e15, 9e15, -3e14}) {
    std::string out;
    AppendJsonNumber(out, v);
    char standard[32];
    EXPECT_EQ(out, std::string(standard, std::to_chars(standard, standard + sizeof standard, v).ptr));
  }
}

// fuzz_points_json (nlohmann::json as the reference): a trailing comma in a
// {"lat", "lon"} point, {"lat": 1, "lon": 2,}, was accepted; it is not JSON.
TEST(FuzzRegression, TrailingCommaInALatLonPointIsMalformedJson) {
  std::vector<Point2> points;
  ParsedPoints info;
  for (const char* body : {R"({"points": [{"lon": -74, "lat": 3.91,}]})", R"({"points": [{"lat": 1, "lon": 2, }]})",
                           R"({"points": [{"lat": 1,}]})", R"({"points": [{,}]})"}) {
    const auto error = ParsePointsJson(body, 16, points, &info);
    ASSERT_TRUE(error.has_value()) << body;
    EXPECT_EQ(error->code, ErrorCode::kInvalidJson) << body << ": " << error->message;
  }
  // The same points without the comma still parse.
  EXPECT_FALSE(ParsePointsJson(R"({"points": [{"lon": -74, "lat": 3.91}]})", 16, points, &info).has_value());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].x, -74);
  EXPECT_EQ(points[0].z, 3.91);
}

}  // namespace
}  // namespace terrain::api

namespace terrain {
namespace {

// fuzz_routes found it: a path of ~2e22 m at spacing 4.5 made the "too many
// samples" message convert 4.7e21 to int64 (undefined behaviour).
TEST(FuzzRegression, ProfileTooManySamplesOnAnEnormousPathIsAnErrorNotUB) {
  SurfaceSpec spec;
  spec.layout = {1, 1, 2, 2};
  spec.frame = {0, 1, 1, 1};
  std::vector<std::optional<Tile>> tiles;
  tiles.emplace_back(Tile::FromVector(SampleType::kU8, 2, 2, std::vector<uint8_t>(4, 1), "t"));
  const Surface s = std::move(*Surface::Create(spec, std::move(tiles)));
  const std::vector<Point2> path = {{-13, 84}, {19, -21234567890123456789010.0}};
  ProfileRequest r;
  r.path = path;
  r.spacing = 4.5;
  const auto out = Profile(s, r);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.status().code(), StatusCode::kResourceExhausted);
  EXPECT_NE(out.status().message().find("the profile would have at least 47187928644718"), std::string::npos)
      << out.status().message();
}

// fuzz_png_tile found it: a damaged PNG that OIIO, trying every decoder in
// turn, read as a 17480 x 18701 camera RAW, and LibRaw asked for 2.6 GB.
// The decoder its extension names refuses it, and no other is tried.
TEST(FuzzRegression, DamagedPngIsNotTriedAsAnotherFormat) {
  testing::TempDir dir("terrain_fuzz_regression");
  const std::vector<uint8_t> bytes = {
      0x38, 0xa3, 0x09, 0x52, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
      0x00, 0x04, 0x00, 0x00, 0x00, 0x02, 0x10, 0x00, 0x00, 0x00, 0x00, 0x0a, 0x53, 0xfe, 0xfc, 0x00, 0x00, 0x00,
      0x53, 0x00, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x60, 0x60, 0x60, 0xfc, 0x0b, 0x04, 0x51, 0x87, 0x81,
      0x81, 0x9d, 0x81, 0x83, 0x93, 0x81, 0x0b, 0x00, 0x1b, 0x48, 0x02, 0x4f, 0x0b, 0x04, 0x92, 0xf0, 0x00, 0x00,
      0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  const std::string path = dir.Write("oom.png", bytes);
  const Result<Tile> t = ReadImageTile(path, false);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kDataLoss);
  EXPECT_EQ(t.status().message().rfind(path + ": cannot read image as png: ", 0), 0u) << t.status().message();
}

}  // namespace
}  // namespace terrain
