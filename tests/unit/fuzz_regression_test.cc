// Regression tests of what the fuzzers (fuzz/, scripts/fuzz.sh,
// docs/reliability.md) found: each failing input, minimized, replayed here
// in the normal suite. Under the asan preset these also catch the sanitizer
// reports the fuzzers saw (UndefinedBehaviorSanitizer runs there).
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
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

// fuzz_tiff_tile found these: TIFF headers of a few hundred bytes. One claimed
// 4 million rows in one strip, and OpenImageIO, keeping a message for every
// row that failed, aborted the process past 16 MB of them. Three made it
// allocate 8-39 GB before reading (RowsPerStrip 1951596546, a tile 620
// million samples wide, a 16-million-sample row read 256 rows at a time).
// One overflowed the band loop's int (256 tiles of 16 million samples), and is
// now refused before it for its 496 MB tile. One claimed 16 GB of samples in
// 356 bytes. One, with TileWidth 4294377488 (-589808 as OpenImageIO's int),
// made its reader divide by zero (SIGFPE). Each is an error naming the file.
TEST(FuzzRegression, HostileTiffHeadersAreErrorsNotAbortsOrGigabytes) {
  testing::TempDir dir("terrain_fuzz_regression");
  struct Case {
    const char* name;
    const char* hex;
    const char* why;  // the part of the message only the fix gives
  };
  const Case cases[] = {
      {"abort.tif",
         "49492a008c000000789c2dcaeb4e01600000d057b7d9349650c835e5d64db9935b516259b6360f74faf39ddf27222a0fee5c"
         "caa59c82b23309496957f28a2a6af02e64645d2ba9bad5d0f618f68d3b4df79ebce885ddf2e0d9abbe9169d81d5d13636f16"
         "dec31e9a9859faf0e93becb995b52f3b3f7ec3ded8da3b38fa73f20f5d33953e080000007c0000000a000001040001000000"
         "0a00000001010400010000000900400002010300010000001000000003010300010000000800000006010300010000000100"
         "000011010400010000000800000015010300010000000100000016010400010000000900000017010400010000007c000000"
         "53010300010000000200000000000000", "cannot read image: Invalid strip byte count 0, strip 1"},
      {"rows.tif",
         "49492a000f010000789c406078c77487f514c70eee657c53049b440ac4e3a4aeb11de1dcc4b380bf4fa846344b2242da4dce"
         "4411000f080c4a789c5bc33b4ba043b84c2c453248c6415e4f4946954ba349a4403c4eca47d64a41c4a6b372ba0c6c09033d"
         "00c8de09cf789c8b907693335154521150ffa7f946e796fe09a36da67a4a32aa5c1a3fb49ee95e313864bcc16c9e658f0d00"
         "08530e4d789c63d1fca4fd40ef9ce11e9355e633acda6c4b1c929c6fe99f30da66bac4629275835d9e638c8b97bb85170055"
         "a80fce789cdb6036cfb2c7a6ca3ec329ccd5c5c3c85bc18f2f10004cef065a0800000039000000690000009a000000cb0000"
         "00310000003000000031000000310000001c0000000a0000010400010000000a000000010104000100000009000000020103"
         "0001000000100000000301030001000000080000000601030001000000010000001101040005000000e70000001501030001"
         "0000000100000016010400010000000200537439747970655f696e666f00001701040005000000fb00000053010300010000"
         "000100000000000000", "image that the image reader would read in a chunk of 37223 MB (1951596546 rows, for strips of 1951596546)"},
      {"tile.tif",
         "49492a00da000000789cedd02108c24014c6f10b068361c160302c180c0683c1207882c1605830180c0b068361c160300c11"
         "1922226218a625311a8d8b46a371d16834fa5fbbb2d7051ffce0e0ddc77d9c52e9e8b652312ccd191ef6b820c653abcc49c8"
         "d9ec1df80871c51d093ec877b2f32efb00116e78e095be47a680122a42deecf8468ebb16caa8a2012de4cd8e45d8a8a1892e"
         "1c8c84bcd9b18e167a18c0c51473217731ec8876633c2cb0c246c89b1d2798c1c71a5b1c104aff6f745c22c00e479c10e12c"
         "e4fff3cbf30506973c7708000000ca0000000b0000010400010000000a000000010104000100000009000000020103000100"
         "0000200000000301030001000000080000000601030001000000010000001501030001000000010000004201040001000000"
         "100000254301040001000000100000004401040001000000080000004501040001000000ca00000053010300010000000300"
         "000000000000", "image in tiles of 620757008 x 16 samples"},
      {"wide.tif",
         "49492a000f010000789c636078c77487f514c70eee657c53049b440ac4e3feaeb1c480dcbfb3e11d4fa846344b2242da4dce"
         "4411000f080c4a789c5bc33b4ba043b84c2c453248c6415e4f4946954ba349a4403c4eca47d64a4143594c8d45f393f6033d"
         "00c8de09cf789c8b907692375154521150ffa7f946e796fe09a36da67a4a32aa5c1a3fb49ee95e313864bcc16c9e658f0d00"
         "08530e4d789c63d1fca4fd40ef9ce11e9355e634acda6c4b1c929c6fe99f30da66bac4629275835d9e638c8b97bb85170055"
         "a80fce789cdb6036cfb2c7a6ca3ec329ccd5c5c3c85bc18f2f10004cef065a0800000039000000690000009a000000cb0000"
         "00310000003000000031000000310000001c0000000a0000010400010000000a00fb00010104000100000009000000020103"
         "00010000001000000000002f0000001200080000000601030001000000010000001101040005000000e70000001500000001"
         "0000001601040001000000020000001701040005000000fb0000005321010300010000000100000000000000", "claims 16449546 x 9 x 1 samples (282 MB), more than its 394 bytes can hold"},
      {"band.tif",
         "49492a0094020000789c05c1456308000040e1f796da515b4f3b6aeb69476d3deda8ada71db5f526779c5e4f3b6aeb693f41"
         "f37d20010412443021843288c10c6128c318ce0846124638114412453431c43289c94c612ad398ce0c6612473c0924924432"
         "29a4b288c52c6129cb58ce0a5692463a196492453639e4b289cd6c612bdbd8ceec896db8c1faebad443125947288c31ce128"
         "c738ce094e524639155452453535d452c7252e7385ab5ce33af534d244332db4d2463b1ddce7010f79c4639ef0946774d245"
         "373df4d2473f03bce7031ff9c467bef0956f7ce7073ff9c56ffef0977fa006186890c18618ea28473bc6b18e73bc139c6898"
         "e146186994d1c618eb2c673bc7b9ce73be0b5c689cf126986892c9a698ea2a57bbc6b5ae73bd1bdc689ae966986996d9e698"
         "eb2e77bbc7bdee73bf073c01000000000000009658ea294f7bc6b39ef3bc17bc6899e556586995d5d6586b8337bce92d6f7b"
         "c7bbdeb3d1269b6db1d533dbedf0b92f7ce92b5ffbc6b7beb3d32ebbedb1d73efb1df03ff5ab7879789c75c9a5a102000045"
         "d1771b52902190820c81143e0c81146408a4204320053e432005190229c8104cf04e3d114515535c4e4659e594b75fd19faa"
         "aad96faba3ae7af6c79a68aa99fdb536fad7d6fe49675d74b5ffd25b1f7ded070812228cfb044952a4ed172852a26cbf4e83"
         "262dfb7d060c19d99fb360c9cafe8e3d078ef66fdc79f0b4ff038af51ea1789cedc189114300000041770d44889ff45f5e90"
         "10bf3accd8fdd0d2d1f3e5c7c0c89f899985958d9d8387a14f23635f26a666e6169656d636be0d6e977602ed701111789c63"
         "6062646262626662c001e499149814999470ca8f82a10d001ee30099080000008601000012020000550200007e0100008c00"
         "0000430000001f0000000b000001040001000000140000000101040001000000120000000201030001000000100000000301"
         "0300010000000800000006010300010000000100000015010300010000000100000042010400010000001000f80043010400"
         "010000001000000044010400040000007402000045010400040000008402000053010300010000000100000000000000", "image in tiles of 16252944 x 16 samples of 1 channels, 496 MB a tile"},
      {"past.tif",
         "49492a00da000000789cedd02108c24014c6f10b068361c160302c180c0683c1207882c16058301801000000000000e10c11"
         "1922226218a625311a8d8b46a371d16834fa5fbbb2d7051ffce0e0ddc77d9c52e9e8b652322ccd191ef6b820c653abcc49c8"
         "d9ec1df80871c83ec51d0977b2f32efb00cb6e78e095be47a680122a42deecf8468ebb16caa8a2012de4cd8e45d8a8a1892e"
         "1c8c84bcd9b18e167a18c0c51473216f76ec6388303c2cb0c246c89b1d2798c1c71a5b1c104aff6f745c22c00e479c10e12c"
         "e4fff3cbf30506973c7708000000ca0000000b000001040001000000000000040101040001000000fb000000260103000100"
         "0000200000000301030001000000080000000601030001000000010000001501030001000000010000004201040001000000"
         "107261774301040001000000100000004401040001000000080000004501040001000000ca00000053010300010000000300"
         "000000000000", "claims 67108864 x 251 x 1 samples (16064 MB), more than its 356 bytes can hold"},
      {"fpe.tif",
         "49492a0094020000789c05c1456308000040e1f796da515b4f3b6aeb69476d3deda8ada71db5f526779c5e4f3b6aeb693f41"
         "f37d200104124430e200000000000000c318ce0846124638114412453431c43289c94c612ad398ce0c6612473c0924924432"
         "29a4b288c52c6129cb58ce0a5692463a196492453639e4b289cd6c612bdbd8ceec896db8c1faebad443125947288c31ce128"
         "c738ce094e524639155452453535d452c7252e7385ab5ce33af534d244332db4d2463b1ddce7010f79c4639ef0946774d245"
         "373df4d2473f03bce7031ff9c467bef0956f7ce7073ff9c56ffef0977fa006186890c18618ea28473bc6b18e73bc139c6898"
         "e146186994d1c618eb2c673bc7b9ce73be0b5c689cf126986892c9a698ea2a57bbc6b5ae73bd1bdc689ae966986996d9e698"
         "eb2e77bbc7bdee73bf073c01000000000000009658ea294f7bc6b39ef3bc17bc6899e556586995d5d6586b8337bce92d6f7b"
         "c7bbdeb3d1269b6db1d533dbedf0b92f7ce92b5ffbc6b7beb3d32ebbedb1d73efb1df03ff5ab7879789c75c9a5a102000045"
         "d1771b52902190820c81143e0c81146408a4204320053e432005190229c8104cf04e3d114515535c4e4659e594b75fd19faa"
         "aad96faba3ae7af6c79a68aa99fdb536fad7d6fe49675d74b5ffd25b1f7ded070812228cfb044952a4ed172852a26cbf4e83"
         "262dfb7d060c19d99fb360c9cafe8e3d078ef66fdc79f0b4ff038af51ea1789cedc189114300000041770d44889ff45f5e90"
         "10bf3accd8fdd0d2d1f3e5c7c0c89f899985958d9d8387a14f23635f26a666e6169656d636be0d6e977602ed701111789c63"
         "6062646262626662c001e499149814999470ca8f82a10d001ee30099080000008601000012020000550200007e0100008c00"
         "0000430000001f0000000b000001040001000000140000000101040001000000120500000201030001000000100000000301"
         "0300010000000800000006010300010000000100000015010300010000000100000042010400010000001000f7ff43010400"
         "010000001000000044010400040000007402000045010400040000008402000053000100000301010000000000000000", "tiles of 4294377488 x 16 samples are out of range"},
  };
  for (const auto& [name, hex, why] : cases) {
    std::vector<uint8_t> bytes;
    for (const char* p = hex; p[0] && p[1]; p += 2) bytes.push_back(uint8_t(std::stoi(std::string(p, 2), nullptr, 16)));
    const std::string path = dir.Write(name, bytes);
    const Result<Tile> t = ReadImageTile(path, false);
    ASSERT_FALSE(t.ok()) << name;
    EXPECT_EQ(t.status().code(), StatusCode::kDataLoss) << name;
    EXPECT_EQ(t.status().message().rfind(path + ": ", 0), 0u) << t.status().message();
    EXPECT_NE(t.status().message().find(why), std::string::npos) << t.status().message();
  }
}

}  // namespace
}  // namespace terrain
