// The batch body parsers: every accepted shape, every error code they give,
// the --max-points edge, and agreement with nlohmann's parser on valid input.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/json_number.h"
#include "api/points_parser.h"
#include "unit/guarded_text.h"

namespace terrain::api {
namespace {

constexpr size_t kNoLimit = 1'000'000'000;

std::optional<ApiError> Parse(const std::string& body, std::vector<Point2>* out, ParsedPoints* info = nullptr,
                              size_t max_points = kNoLimit) {
  return ParsePointsJson(body, max_points, *out, info);
}

TEST(PointsJson, ParsesPairsInOrder) {
  std::vector<Point2> pts;
  ParsedPoints info;
  ASSERT_FALSE(Parse(R"({"points": [[1, 2], [-3.5, 4e2] ,[0,-0]]})", &pts, &info));
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0].x, 1);
  EXPECT_EQ(pts[0].z, 2);
  EXPECT_EQ(pts[1].x, -3.5);
  EXPECT_EQ(pts[1].z, 400);
  EXPECT_TRUE(std::signbit(pts[2].z));
  EXPECT_FALSE(info.lat_lon);
}

TEST(PointsJson, AcceptsWhitespaceEverywhereAndEmptyArrays) {
  std::vector<Point2> pts;
  ASSERT_FALSE(Parse(" \n{ \"points\" :\t[ [ 1 , 2 ] ] } \r\n", &pts));
  EXPECT_EQ(pts.size(), 1u);
  ASSERT_FALSE(Parse(R"({"points": []})", &pts));
  EXPECT_TRUE(pts.empty());
}

TEST(PointsJson, ParsesLatLonObjectsAsLonLat) {
  std::vector<Point2> pts;
  ParsedPoints info;
  ASSERT_FALSE(Parse(R"({"points": [{"lat": 36.5, "lon": -84.2}, {"lon": 1, "lat": 2}]})", &pts, &info));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_TRUE(info.lat_lon);
  EXPECT_EQ(pts[0].x, -84.2);
  EXPECT_EQ(pts[0].z, 36.5);
  EXPECT_EQ(pts[1].x, 1);
  EXPECT_EQ(pts[1].z, 2);
}

TEST(PointsJson, HugeCoordinatesBecomeInfinityNotAnError) {
  std::vector<Point2> pts;
  ASSERT_FALSE(Parse(R"({"points": [[1e400, 0]]})", &pts));
  EXPECT_EQ(pts[0].x, std::numeric_limits<double>::infinity());
}

TEST(PointsJson, ErrorsCarryTheSpecsCodes) {
  struct Case {
    const char* body;
    ErrorCode code;
    const char* message_part;
  } cases[] = {
      {"", ErrorCode::kInvalidJson, "byte 0"},
      {"{", ErrorCode::kInvalidJson, "ends early"},
      {R"({"points": [[1, 2])", ErrorCode::kInvalidJson, "byte"},
      {R"({"points": [[1, 2]]} x)", ErrorCode::kInvalidJson, "after the JSON"},
      {R"({"points": [[1, 2],]})", ErrorCode::kInvalidJson, "byte"},
      {R"({"points": [[NaN, 2]]})", ErrorCode::kInvalidJson, "number"},
      {R"({"points": [[Infinity, 2]]})", ErrorCode::kInvalidJson, "number"},
      {R"({"points": [[0x10, 2]]})", ErrorCode::kInvalidJson, "byte"},
      {R"({"points": [[1 2]]})", ErrorCode::kInvalidJson, "byte"},
      {"[1, 2]", ErrorCode::kInvalidJson, "JSON object"},
      {R"({"points": "abc"})", ErrorCode::kInvalidParameter, "array"},
      {R"({"points": [[1, "2"]]})", ErrorCode::kInvalidParameter, "z of point 0 must be a number, got a string"},
      {R"({"points": [[null, 2]]})", ErrorCode::kInvalidParameter, "got null"},
      {R"({"points": [[1, 2, 3]]})", ErrorCode::kInvalidParameter, "exactly two"},
      {R"({"points": [[1]]})", ErrorCode::kInvalidParameter, "exactly two"},
      {R"({"points": [5]})", ErrorCode::kInvalidParameter, "point 0"},
      {R"({"points": [[1, 2], {"lat": 1, "lon": 2}]})", ErrorCode::kInvalidParameter, "mixes"},
      {R"({"points": [{"lat": 1, "lon": 2, "h": 3}]})", ErrorCode::kInvalidParameter, "unknown field \"h\""},
      {R"({"points": [{"lat": 1}]})", ErrorCode::kMissingParameter, "lon"},
      {R"({"points": [[1, 2]], "extra": 1})", ErrorCode::kInvalidParameter, "unknown field \"extra\""},
      {R"({"points": [], "points": []})", ErrorCode::kInvalidParameter, "twice"},
      {R"({})", ErrorCode::kMissingParameter, "points"},
  };
  for (const Case& c : cases) {
    std::vector<Point2> pts;
    const auto error = Parse(c.body, &pts);
    ASSERT_TRUE(error.has_value()) << c.body;
    EXPECT_EQ(error->code, c.code) << c.body << " -> " << error->message;
    EXPECT_NE(error->message.find(c.message_part), std::string::npos) << c.body << " -> " << error->message;
  }
}

// RFC 8259 text is UTF-8 and its strings are Unicode: nlohmann refuses the
// same bodies, so every body route calls them malformed alike.
TEST(PointsJson, StringsMustBeUnicode) {
  const char* malformed[] = {
      "{\"points\": [], \"\xff\": 1}",            // not a UTF-8 byte
      "{\"points\": [], \"\xc3\": 1}",            // truncated sequence
      "{\"points\": [], \"\xc0\xaf\": 1}",       // overlong '/'
      "{\"points\": [], \"\xed\xa0\x80\": 1}",   // an encoded surrogate
      "{\"points\": [], \"\xf4\x90\x80\x80\": 1}",  // past U+10FFFF
      R"({"points": [], "\ud800": 1})",             // lone high surrogate
      R"({"points": [], "\udc00": 1})",             // lone low surrogate
      R"({"points": [], "\ud800\u0041": 1})",       // high surrogate, then not a low one
  };
  for (const char* body : malformed) {
    std::vector<Point2> pts;
    const auto error = Parse(body, &pts);
    ASSERT_TRUE(error.has_value()) << body;
    EXPECT_EQ(error->code, ErrorCode::kInvalidJson) << body << " -> " << error->message;
  }
  // Well-formed non-ASCII keys are keys like any other: unknown.
  for (const char* body : {"{\"points\": [], \"h\xc3\xb6he\": 1}", "{\"points\": [], \"\xf0\x9f\x97\xbb\": 1}",
                           R"({"points": [], "\ud83d\uddfb": 1})"}) {
    std::vector<Point2> pts;
    const auto error = Parse(body, &pts);
    ASSERT_TRUE(error.has_value()) << body;
    EXPECT_EQ(error->code, ErrorCode::kInvalidParameter) << body << " -> " << error->message;
  }
  // A surrogate pair decodes to its one code point (U+1F5FB as 4 UTF-8 bytes).
  std::vector<Point2> pts;
  const auto error = Parse(R"({"points": [], "\ud83d\uddfb": 1})", &pts);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->message.find("\xf0\x9f\x97\xbb"), std::string::npos) << error->message;
}

TEST(PointsJson, MaxPointsIsInclusive) {
  std::vector<Point2> pts;
  EXPECT_FALSE(Parse(R"({"points": [[1,2],[3,4],[5,6]]})", &pts, nullptr, 3));
  const auto error = Parse(R"({"points": [[1,2],[3,4],[5,6],[7,8]]})", &pts, nullptr, 3);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kTooManyPoints);
}

TEST(PointsJson, DeepNestingIsARejectionNotARecursion) {
  std::vector<Point2> pts;
  const std::string body = "{\"points\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const auto error = Parse(body, &pts);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kInvalidParameter);
}

TEST(PointsJson, RandomBodiesRoundTripThroughTheFormatter) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-1e6, 1e6);
  std::vector<Point2> want(5000);
  std::string body = "{\"points\":[";
  for (size_t i = 0; i < want.size(); ++i) {
    want[i] = {coord(rng), coord(rng)};
    if (i) body += ',';
    body += '[';
    AppendJsonNumber(body, want[i].x);
    body += ',';
    AppendJsonNumber(body, want[i].z);
    body += ']';
  }
  body += "]}";
  std::vector<Point2> got;
  ASSERT_FALSE(Parse(body, &got));
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(std::memcmp(got.data(), want.data(), want.size() * sizeof(Point2)), 0);
}

// A pair written without spaces is read in one step (CompactPair); with a
// space after its '[' it takes the general steps. Both must give the same
// points, or the same error but for the byte offsets the spaces move, on
// well-formed and malformed compact pairs alike.
TEST(PointsJson, CompactPairsParseAsTheGeneralStepsDo) {
  const std::vector<std::string> pairs = {
      "[1,2]", "[-1.5,2.25]", "[0.5,-0.125]", "[-14304.125,14800.5]", "[1234567.1234567,2]", "[0,0]", "[-0,-0]",
      "[1e5,2]", "[1.5E-3,2]", "[1,2e+7]", "[00.5,1]", "[01,2]", "[1.,2]", "[.5,1]", "[-,1]", "[1,2,3]", "[1,]",
      "[1]", "[,2]", "[]", "[1,2", "[1 ,2]", "[1, 2]", "[\"1\",2]", "[1,\"2\"]", "[true,1]", "[1,null]",
      "[1.5.5,2]", "[1,2.]", "[1,-]", "[12345678.5,1]", "[1.123456789,2]", "[1,2]]", "[1,2}", "[[1,2],3]"};
  std::mt19937_64 rng(13);
  int compared = 0;
  for (int i = 0; i < 4000; ++i) {
    std::string compact = "{\"points\":[";
    // Short bodies, and long ones of mostly good pairs, which CompactRun
    // reads from the separators' bitmap until a pair that is not.
    const bool long_body = i % 2;
    const int n = long_body ? 8 + int(rng() % 40) : 1 + int(rng() % 4);
    for (int k = 0; k < n; ++k) {
      if (k) compact += ',';
      compact += pairs[long_body && rng() % 16 ? rng() % 7 : rng() % pairs.size()];
    }
    compact += rng() % 8 ? "]}" : "";  // now and then the body ends early
    if (rng() % 2) compact += std::string(16, ' ');  // room for the number window, or not
    std::string spaced;
    for (char c : compact) {
      spaced += c;
      if (c == '[' && spaced.size() > 12) spaced += ' ';  // after the points array's own '['
    }
    // And as Python's json.dumps spaces it, one space after every comma
    // (CompactRun reads that layout too).
    std::string python;
    for (size_t k = 0; k < compact.size(); ++k) {
      python += compact[k];
      if (compact[k] == ',' && k > 11) python += ' ';
    }
    std::vector<Point2> a, b;
    const auto ea = ParsePointsJson(compact, kNoLimit, a, nullptr);
    for (const std::string* other : {&spaced, &python}) {
      const auto eb = ParsePointsJson(*other, kNoLimit, b, nullptr);
      ASSERT_EQ(bool(ea), bool(eb)) << compact << "\n" << *other;
      if (ea) {
        const auto without_offsets = [](std::string m) {
          const size_t at = m.find(" at byte ");
          if (at != std::string::npos) m.erase(at, m.find(':', at) - at);
          return m;
        };
        EXPECT_EQ(ea->code, eb->code) << compact << "\n" << *other;
        EXPECT_EQ(without_offsets(ea->message), without_offsets(eb->message)) << compact << "\n" << *other;
        continue;
      }
      ++compared;
      ASSERT_EQ(a.size(), b.size()) << compact << "\n" << *other;
      EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Point2)), 0) << compact << "\n" << *other;
    }
  }
  EXPECT_GT(compared, 600);
}

// Long compact bodies with one bad pair deep inside: the error, its offset
// included, is the one a person can count by hand, whatever pair the
// separator bitmap stopped at.
TEST(PointsJson, LongCompactBodiesFailAtTheirBadPair) {
  std::string head = "{\"points\":[";  // 11 bytes
  for (int i = 0; i < 100; ++i) head += "[1.5,-2.25],";  // 12 bytes each: the bad pair starts at byte 1211
  std::string tail;  // long enough for the bitmap to reach past the bad pair (it stops 64 bytes before the end)
  for (int i = 0; i < 20; ++i) tail += ",[3.5,4.5]";
  tail += "]}";
  const struct {
    const char* pair;
    ErrorCode code;
    const char* message;
  } cases[] = {
      {"[1.5,x]", ErrorCode::kInvalidJson, "malformed JSON at byte 1216: expected a number for z of point 100"},
      {"[-x,2]", ErrorCode::kInvalidJson, "malformed JSON at byte 1212: expected a number for x of point 100"},
      {"[1.5,\"2\"]", ErrorCode::kInvalidParameter, "z of point 100 must be a number, got a string"},
      {"[1.5,2.5,3]", ErrorCode::kInvalidParameter, "point 100 must have exactly two numbers [x, z]"},
      {"[1.5]", ErrorCode::kInvalidParameter, "point 100 must have exactly two numbers [x, z]"},
      {"[01,2]", ErrorCode::kInvalidJson, "malformed JSON at byte 1213: expected ',' or ']' in point 100"},
      {"[1.,2]", ErrorCode::kInvalidJson, "malformed JSON at byte 1212: expected a number for x of point 100"},
      {"[1,2}", ErrorCode::kInvalidJson, "malformed JSON at byte 1215: expected ',' or ']' in point 100"},
      {"[1,2[", ErrorCode::kInvalidJson, "malformed JSON at byte 1215: expected ',' or ']' in point 100"},
      {"[1,2,", ErrorCode::kInvalidParameter, "point 100 must have exactly two numbers [x, z]"},
      {",5,6]", ErrorCode::kInvalidJson,
       "malformed JSON at byte 1211: expected a point, [x, z] or {\"lat\": .., \"lon\": ..}"},
      {"[1]2]", ErrorCode::kInvalidParameter, "point 100 must have exactly two numbers [x, z]"},
      {"[1,2]x", ErrorCode::kInvalidJson, "malformed JSON at byte 1216: expected ',' or ']' in \"points\""},
      {"[1,2]][0,0]", ErrorCode::kInvalidJson, "malformed JSON at byte 1217: expected ',' or '}' in the body object"},
      {"x[7,8]", ErrorCode::kInvalidJson,
       "malformed JSON at byte 1211: expected a point, [x, z] or {\"lat\": .., \"lon\": ..}"},
      {"{\"lat\":1,\"lon\":2}", ErrorCode::kInvalidParameter,
       "point 100 mixes [x, z] and {\"lat\", \"lon\"} forms; use one form per request"},
  };
  for (const auto& c : cases) {
    std::vector<Point2> pts;
    const auto error = Parse(head + c.pair + tail, &pts);
    ASSERT_TRUE(error) << c.pair;
    EXPECT_EQ(error->code, c.code) << c.pair;
    EXPECT_EQ(error->message, c.message) << c.pair;
  }
  // And the same body with a good pair there, also after a space: every
  // point, in order.
  for (const char* pair : {"[7,8]", " [7,8]"}) {
    std::vector<Point2> pts;
    ASSERT_FALSE(Parse(head + pair + tail, &pts)) << pair;
    ASSERT_EQ(pts.size(), 121u);
    EXPECT_EQ(pts[99].x, 1.5);
    EXPECT_EQ(pts[99].z, -2.25);
    EXPECT_EQ(pts[100].x, 7);
    EXPECT_EQ(pts[100].z, 8);
    EXPECT_EQ(pts[120].x, 3.5);
    EXPECT_EQ(pts[120].z, 4.5);
  }
}

TEST(PointsJson, MaxPointsHoldsInLongCompactBodies) {
  std::string body = "{\"points\":[";
  for (int i = 0; i < 200; ++i) body += std::string(i ? "," : "") + "[" + std::to_string(i) + ".5,1.25]";
  body += "]}";
  std::vector<Point2> pts;
  ASSERT_FALSE(Parse(body, &pts, nullptr, 200));
  ASSERT_EQ(pts.size(), 200u);
  EXPECT_EQ(pts[199].x, 199.5);
  for (size_t limit : {199, 100, 57, 1}) {
    std::vector<Point2> kept;
    const auto error = Parse(body, &kept, nullptr, limit);
    ASSERT_TRUE(error) << limit;
    // A body over the limit costs no more than the limit: parsing stopped there.
    EXPECT_LE(kept.size(), limit);
    EXPECT_EQ(error->code, ErrorCode::kTooManyPoints);
    EXPECT_EQ(error->message, "more than " + std::to_string(limit) +
                                  " points in one request (--max-points); split the batch");
  }
}

// Bodies between unreadable pages: the separator bitmap's 64-byte blocks
// and the numbers' 16-byte windows stay inside the body, at its start and
// its end, compact or spaced, whole or cut anywhere near the end.
TEST(PointsJson, CompactRunsReadOnlyTheBody) {
  using terrain::testing::GuardedText;
  for (const char* comma : {",", ", "}) {
    std::string body = "{\"points\":[";
    for (int i = 0; i < 300; ++i) {
      body += std::string(i ? comma : "") + "[" + std::to_string(i % 7 * 1000 - 3000) + "." + std::to_string(i % 9) +
              comma + std::to_string(i) + ".25]";
    }
    body += "]}";
    std::vector<Point2> want;
    ASSERT_FALSE(Parse(body, &want));
    ASSERT_EQ(want.size(), 300u);
    for (const GuardedText::Edge edge : {GuardedText::Edge::kStart, GuardedText::Edge::kEnd}) {
      const GuardedText guarded(body, edge);
      std::vector<Point2> got;
      ASSERT_FALSE(ParsePointsJson(guarded.view(), kNoLimit, got, nullptr));  // a stray read ends the test here
      ASSERT_EQ(got.size(), want.size());
      EXPECT_EQ(std::memcmp(got.data(), want.data(), want.size() * sizeof(Point2)), 0);
    }
    for (size_t cut = body.size() - 200; cut < body.size(); ++cut) {
      const GuardedText guarded(std::string_view(body).substr(0, cut), GuardedText::Edge::kEnd);
      std::vector<Point2> got;
      const auto error = ParsePointsJson(guarded.view(), kNoLimit, got, nullptr);
      ASSERT_TRUE(error) << cut;
      EXPECT_EQ(error->code, ErrorCode::kInvalidJson) << cut;
    }
  }
}

// ---- Parsing in parts: every answer, points or error, is the sequential one.

// A body of `n` random pairs, in a random layout of spaces.
std::string RandomPairsBody(size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coord(-1e5, 1e5);
  const char* spaces[] = {"", "", "", " ", "\n", " \t ", "\r\n"};
  const auto space = [&] { return spaces[rng() % std::size(spaces)]; };
  std::string body = "{\"points\":";
  body += space();
  body += '[';
  for (size_t i = 0; i < n; ++i) {
    if (i) (body += space()) += ',';
    ((body += space()) += '[') += space();
    AppendJsonNumber(body, rng() % 4 == 0 ? double(int(coord(rng))) : coord(rng));
    (body += space()) += ',';
    AppendJsonNumber(body += space(), coord(rng));
    (body += space()) += ']';
  }
  (body += space()) += "]}";
  return body;
}

// Parses `body` on one thread and in `parts`, and checks the two agree.
// Returns the parts taken in (0 when the parallel parse fell back).
unsigned ExpectSameInParts(const std::string& body, unsigned parts, size_t max_points = kNoLimit) {
  std::vector<Point2> one, many;
  ParsedPoints one_info, many_info;
  const auto one_error = ParsePointsJson(body, max_points, one, &one_info, 1);
  const auto many_error = ParsePointsJson(body, max_points, many, &many_info, parts);
  EXPECT_EQ(bool(one_error), bool(many_error)) << body.substr(0, 200);
  if (one_error && many_error) {
    EXPECT_EQ(one_error->code, many_error->code);
    EXPECT_EQ(one_error->message, many_error->message);
    return 0;
  }
  EXPECT_EQ(one_info.lat_lon, many_info.lat_lon);
  EXPECT_EQ(one_info.parts_taken, 0u);
  EXPECT_EQ(one.size(), many.size());
  if (one.size() == many.size() && !one.empty()) {
    EXPECT_EQ(std::memcmp(one.data(), many.data(), one.size() * sizeof(Point2)), 0);
  }
  return many_info.parts_taken;
}

TEST(PointsJsonInParts, RandomBodiesParseTheSameInEveryNumberOfParts) {
  std::mt19937_64 rng(11);
  for (size_t n : {1, 2, 3, 5, 17, 100, 2000}) {
    const std::string body = RandomPairsBody(n, rng);
    for (unsigned parts : {2u, 3u, 4u, 7u, 16u}) {
      const unsigned taken = ExpectSameInParts(body, parts);
      // Every cut that found a pair start was taken in.
      if (n >= 100) {
        EXPECT_EQ(taken, parts - 1) << n << " points in " << parts;
      }
    }
  }
}

TEST(PointsJsonInParts, DamagedBodiesFailWithTheSequentialError) {
  std::mt19937_64 rng(12);
  const std::string clean = RandomPairsBody(400, rng);
  const char* inserts[] = {"\"x\"", "{", "}", "[", "]", ",", "]]", "],[", "[1,2]", "nul", "1e999", "-", "\x01", "\xff"};
  for (int trial = 0; trial < 600; ++trial) {
    std::string body = clean;
    const size_t at = rng() % body.size();
    switch (trial % 4) {
      case 0: body.erase(at, 1 + rng() % 3); break;
      case 1: body.insert(at, inserts[rng() % std::size(inserts)]); break;
      case 2: body[at] = inserts[rng() % std::size(inserts)][0]; break;
      case 3: body.resize(at); break;
    }
    ExpectSameInParts(body, 2 + unsigned(trial % 7));
  }
}

TEST(PointsJsonInParts, CutsOutsideThePointsArrayFallBack) {
  // Pairs after the points array (an unknown field), in a key, or only the
  // lat/lon form: the parts are not taken, and the errors are the scanner's.
  std::string pairs;
  for (int i = 0; i < 300; ++i) pairs += std::string(i ? "," : "") + "[" + std::to_string(i) + ",1]";
  EXPECT_EQ(ExpectSameInParts("{\"points\": [[1,2]], \"extra\": [" + pairs + "]}", 4), 0u);
  EXPECT_EQ(ExpectSameInParts("{\"" + pairs + "\": 1, \"points\": [[1,2]]}", 4), 0u);
  EXPECT_EQ(ExpectSameInParts("{\"points\": [" + pairs + "], \"points\": [" + pairs + "]}", 4), 0u);
  std::string objects;
  for (int i = 0; i < 300; ++i) objects += std::string(i ? "," : "") + "{\"lat\": 1, \"lon\": " + std::to_string(i) + "}";
  EXPECT_EQ(ExpectSameInParts("{\"points\": [" + objects + "]}", 4), 0u);
  // Mixed forms after a cut, and nested pairs at a cut.
  EXPECT_EQ(ExpectSameInParts("{\"points\": [" + objects + "," + pairs + "]}", 4), 0u);
  EXPECT_EQ(ExpectSameInParts("{\"points\": [" + pairs + ",[" + pairs + "]]}", 2), 0u);
  // The cut pairs parse, and the whole body is still one object.
  EXPECT_EQ(ExpectSameInParts("{\"points\": [" + pairs + "]", 4), 0u);
  EXPECT_EQ(ExpectSameInParts("{\"points\": [" + pairs + "]} x", 4), 0u);
  EXPECT_EQ(ExpectSameInParts("{\"points\": [" + pairs + "]}", 4), 3u);
}

TEST(PointsJsonInParts, TheLimitHoldsAcrossParts) {
  std::mt19937_64 rng(13);
  const std::string body = RandomPairsBody(1000, rng);
  EXPECT_EQ(ExpectSameInParts(body, 4, 1000), 3u);
  for (size_t limit : {999, 500, 100, 1}) EXPECT_EQ(ExpectSameInParts(body, 4, limit), 0u) << limit;
}

TEST(PointsBinary, ViewsAlignedBodiesInPlace) {
  std::vector<double> raw = {1, 2, 3, 4};
  std::string_view body(reinterpret_cast<const char*>(raw.data()), raw.size() * sizeof(double));
  std::vector<Point2> scratch;
  std::span<const Point2> pts;
  ASSERT_FALSE(ViewPointsBinary(body, kNoLimit, scratch, &pts));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(static_cast<const void*>(pts.data()), static_cast<const void*>(raw.data()));
  EXPECT_EQ(pts[1].x, 3);
  EXPECT_EQ(pts[1].z, 4);
}

TEST(PointsBinary, CopiesMisalignedBodies) {
  std::vector<char> buffer(1 + 32);
  const double values[4] = {5, 6, 7, 8};
  std::memcpy(buffer.data() + 1, values, sizeof values);
  std::vector<Point2> scratch;
  std::span<const Point2> pts;
  ASSERT_FALSE(ViewPointsBinary({buffer.data() + 1, 32}, kNoLimit, scratch, &pts));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[0].x, 5);
  EXPECT_EQ(pts[1].z, 8);
}

TEST(PointsBinary, RejectsPartialPairsAndTooManyPoints) {
  std::vector<Point2> scratch;
  std::span<const Point2> pts;
  const std::string seventeen(17, '\0');
  auto error = ViewPointsBinary(seventeen, kNoLimit, scratch, &pts);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kInvalidParameter);
  const std::string three_points(48, '\0');
  EXPECT_FALSE(ViewPointsBinary(three_points, 3, scratch, &pts));
  error = ViewPointsBinary(three_points, 2, scratch, &pts);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code, ErrorCode::kTooManyPoints);
}

}  // namespace
}  // namespace terrain::api
