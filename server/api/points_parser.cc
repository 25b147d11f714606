#include "api/points_parser.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <latch>
#include <limits>
#include <string>

#include "api/json_number.h"
#include "api/parallel.h"
#include "api/simd.h"

#if TERRAIN_X86_SIMD
#include <emmintrin.h>
#endif

namespace terrain::api {
namespace {

bool IsJsonSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

#if TERRAIN_X86_SIMD
// The bytes ',' '[' and ']' of the 64 at p, one bit a byte (bit k: p[k]).
uint64_t SeparatorBits(const char* p) {
  uint64_t bits = 0;
  for (int k = 0; k < 4; ++k) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * k));
    const __m128i separator = _mm_or_si128(
        _mm_or_si128(_mm_cmpeq_epi8(v, _mm_set1_epi8(',')), _mm_cmpeq_epi8(v, _mm_set1_epi8('['))),
        _mm_cmpeq_epi8(v, _mm_set1_epi8(']')));
    bits |= uint64_t(uint32_t(_mm_movemask_epi8(separator))) << (16 * k);
  }
  return bits;
}
#endif

// A one-pass scanner over the exact shapes this route takes. Every method
// returns false after recording the first error.
class Scanner {
 public:
  // A range of the points array parsed on a thread of its own (ParsePointsJson).
  struct Part {
    size_t begin = 0;  // a pair's '[' after a ','
    size_t end = 0;    // where the next part begins, or the array's ']' (the last part)
    bool ok = false;   // whole [x, z] pairs from begin to end
    std::vector<Point2> points;
  };

  Scanner(std::string_view text, size_t max_points, std::vector<Point2>& out)
      : s_(text), max_points_(max_points), out_(out) {}

  // The parts Run() takes in when it reaches the first one's begin, once
  // `done` is released; parts must stay alive until Run() returns.
  void JoinParts(std::span<Part> parts, std::latch* done) {
    parts_ = parts;
    parts_done_ = done;
  }

  // Parses whole [x, z] pairs from `begin` on, each followed by ',' or by the
  // array's ']'. Up to `stop` (the next part's begin: true only if a pair
  // ends exactly there) or, with npos, up to the ']' (stored in *end).
  bool Pairs(size_t begin, size_t stop, size_t* end) {
    i_ = begin;
    while (true) {
      if (i_ >= compact_retry_at_ && Peek() == '[') CompactRun(stop);
      if (Peek() != '[' || out_.size() >= max_points_ || !PairPoint()) return false;
      SkipSpace();
      if (Peek() == ']') {
        *end = i_;
        return stop == std::string_view::npos;
      }
      if (Peek() != ',') return false;
      ++i_;
      SkipSpace();
      if (i_ >= stop) {
        *end = i_;
        return i_ == stop;
      }
    }
  }

  std::optional<ApiError> Run(ParsedPoints* info) {
    SkipSpace();
    if (!Expect('{', "the body must be a JSON object like {\"points\": [[x, z], ...]}")) return error_;
    bool saw_points = false;
    SkipSpace();
    if (Peek() == '}') {
      ++i_;
    } else {
      while (true) {
        SkipSpace();
        std::string_view key;
        if (!String(&key)) return error_;
        SkipSpace();
        if (!Expect(':', "expected ':' after an object key")) return error_;
        SkipSpace();
        if (key == "points") {
          if (saw_points) return Fail(ErrorCode::kInvalidParameter, "\"points\" is given twice");
          saw_points = true;
          if (!PointsArray()) return error_;
        } else {
          return Fail(ErrorCode::kInvalidParameter,
                      "unknown field " + JsonQuote(key) + "; this route takes only \"points\"");
        }
        SkipSpace();
        if (Peek() == ',') { ++i_; continue; }
        if (!Expect('}', "expected ',' or '}' in the body object")) return error_;
        break;
      }
    }
    SkipSpace();
    if (i_ != s_.size()) return Syntax("unexpected data after the JSON body");
    if (!saw_points) return Fail(ErrorCode::kMissingParameter, "the body needs a \"points\" array: {\"points\": [[x, z], ...]}");
    if (info) {
      info->lat_lon = lat_lon_;
      info->parts_taken = parts_taken_;
    }
    return std::nullopt;
  }

 private:
  char Peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void SkipSpace() {
    while (i_ < s_.size() && IsJsonSpace(s_[i_])) ++i_;
  }
  std::optional<ApiError> Fail(ErrorCode code, std::string message) {
    if (!error_) error_ = ApiError{code, std::move(message)};
    return error_;
  }
  std::optional<ApiError> Syntax(const std::string& what) {
    return Fail(ErrorCode::kInvalidJson, "malformed JSON at byte " + std::to_string(i_) + ": " + what);
  }
  bool Expect(char c, const std::string& what) {
    if (Peek() != c) { Syntax(i_ >= s_.size() ? what + " (the body ends early)" : what); return false; }
    ++i_;
    return true;
  }

  // A JSON string: returned in place when it has no escapes, else decoded
  // into key_buffer_ (keys may be written with escapes, "p\u006fints").
  bool String(std::string_view* out) {
    if (!Expect('"', "expected a string")) return false;
    const size_t start = i_;
    bool escaped = false;
    while (i_ < s_.size()) {
      const unsigned char c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        *out = escaped ? Unescape(s_.substr(start, i_ - start)) : s_.substr(start, i_ - start);
        ++i_;
        return true;
      }
      if (c == '\\') {
        escaped = true;
        ++i_;
        if (i_ >= s_.size()) break;
        const char e = s_[i_];
        if (e == 'u') {
          const int unit = HexUnitAt(i_ + 1);
          if (unit < 0) { Syntax("bad \\u escape"); return false; }
          i_ += 4;
          // RFC 8259 strings are Unicode: a surrogate escape only as a high-low pair.
          if (unit >= 0xDC00 && unit <= 0xDFFF) { Syntax("lone low surrogate \\u escape"); return false; }
          if (unit >= 0xD800 && unit <= 0xDBFF) {
            const int low = i_ + 2 < s_.size() && s_[i_ + 1] == '\\' && s_[i_ + 2] == 'u' ? HexUnitAt(i_ + 3) : -1;
            if (low < 0xDC00 || low > 0xDFFF) { Syntax("high surrogate \\u escape without its low half"); return false; }
            i_ += 6;
          }
        } else if (e == '\0' || std::strchr("\"\\/bfnrt", e) == nullptr) {
          Syntax("bad escape in a string");
          return false;
        }
      } else if (c < 0x20) {
        Syntax("control character in a string");
        return false;
      } else if (c >= 0x80) {
        const size_t length = Utf8SequenceLength(s_, i_);
        if (length == 0) { Syntax("invalid UTF-8 in a string"); return false; }
        i_ += length;
        continue;
      }
      ++i_;
    }
    Syntax("unterminated string");
    return false;
  }

  // The value of the 4 hex digits at `at`, or -1.
  int HexUnitAt(size_t at) const {
    if (at + 4 > s_.size()) return -1;
    int unit = 0;
    for (size_t k = at; k < at + 4; ++k) {
      const char h = s_[k];
      const int digit = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10 : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
      if (digit < 0) return -1;
      unit = unit * 16 + digit;
    }
    return unit;
  }

  // Decodes the escapes of an already validated string body into key_buffer_
  // (\uXXXX and surrogate pairs as UTF-8).
  std::string_view Unescape(std::string_view raw) {
    key_buffer_.clear();
    for (size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] != '\\') { key_buffer_ += raw[k]; continue; }
      const char e = raw[++k];
      switch (e) {
        case 'b': key_buffer_ += '\b'; break;
        case 'f': key_buffer_ += '\f'; break;
        case 'n': key_buffer_ += '\n'; break;
        case 'r': key_buffer_ += '\r'; break;
        case 't': key_buffer_ += '\t'; break;
        case 'u': {
          unsigned cp = unsigned(std::stoul(std::string(raw.substr(k + 1, 4)), nullptr, 16));
          k += 4;
          if (cp >= 0xD800 && cp <= 0xDBFF) {  // validated: the low half follows
            const unsigned low = unsigned(std::stoul(std::string(raw.substr(k + 3, 4)), nullptr, 16));
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            k += 6;
          }
          if (cp < 0x80) {
            key_buffer_ += char(cp);
          } else if (cp < 0x800) {
            key_buffer_ += char(0xC0 | (cp >> 6));
            key_buffer_ += char(0x80 | (cp & 0x3F));
          } else if (cp < 0x10000) {
            key_buffer_ += char(0xE0 | (cp >> 12));
            key_buffer_ += char(0x80 | ((cp >> 6) & 0x3F));
            key_buffer_ += char(0x80 | (cp & 0x3F));
          } else {
            key_buffer_ += char(0xF0 | (cp >> 18));
            key_buffer_ += char(0x80 | ((cp >> 12) & 0x3F));
            key_buffer_ += char(0x80 | ((cp >> 6) & 0x3F));
            key_buffer_ += char(0x80 | (cp & 0x3F));
          }
          break;
        }
        default: key_buffer_ += e;  // \" \\ \/
      }
    }
    return key_buffer_;
  }

  static bool IsValueStart(char c) {
    return c == '"' || c == '[' || c == '{' || c == 't' || c == 'f' || c == 'n' || c == '-' || (c >= '0' && c <= '9');
  }

  // What a value that is not a number is, for messages.
  std::string DescribeValueAt() const {
    switch (Peek()) {
      case '"': return "a string";
      case '[': return "an array";
      case '{': return "an object";
      case 't': case 'f': return "a boolean";
      case 'n': return "null";
      case '\0': return "the end of the body";
      default: {
        std::string quoted = "'?'";  // built in place: GCC 12 warns falsely on "'" + string
        quoted[1] = Peek();
        return quoted;
      }
    }
  }

  bool Number(double* out, const char* what) {
    const size_t len = ParseJsonNumberPrefix(s_.substr(i_), out);
    if (len == 0) {
      const char c = Peek();
      const bool json_value = c == '"' || c == '[' || c == '{' || c == 't' || c == 'f' || c == 'n';
      if (json_value) {
        Fail(ErrorCode::kInvalidParameter, std::string(what) + " of point " + std::to_string(out_.size()) +
                                               " must be a number, got " + DescribeValueAt());
      } else {
        Syntax(std::string("expected a number for ") + what + " of point " + std::to_string(out_.size()));
      }
      return false;
    }
    i_ += len;
    return true;
  }

  bool PointsArray() {
    if (Peek() != '[') {
      if (Peek() == '\0') { Syntax("the body ends early"); return false; }
      Fail(ErrorCode::kInvalidParameter, "\"points\" must be an array of [x, z] pairs, got " + DescribeValueAt());
      return false;
    }
    ++i_;
    SkipSpace();
    if (Peek() == ']') { ++i_; return true; }
    while (true) {
      SkipSpace();
      if (!parts_.empty() && i_ == parts_.front().begin && TakeParts()) {
        return Expect(']', "expected ',' or ']' in \"points\"");
      }
      if (i_ >= compact_retry_at_ && Peek() == '[') {
        CompactRun(parts_.empty() ? std::string_view::npos : parts_.front().begin);
      }
      if (out_.size() >= max_points_) {
        Fail(ErrorCode::kTooManyPoints, "more than " + std::to_string(max_points_) +
                                            " points in one request (--max-points); split the batch");
        return false;
      }
      if (!Point()) return false;
      SkipSpace();
      if (Peek() == ',') { ++i_; continue; }
      return Expect(']', "expected ',' or ']' in \"points\"");
    }
  }

  bool Point() {
    const char c = Peek();
    if (c == '[') return PairPoint();
    if (c == '{') return LatLonPoint();
    if (!IsValueStart(c)) {
      Syntax(c == '\0' ? "the body ends early" : "expected a point, [x, z] or {\"lat\": .., \"lon\": ..}");
      return false;
    }
    Fail(ErrorCode::kInvalidParameter, "point " + std::to_string(out_.size()) +
                                           " must be [x, z] or {\"lat\": .., \"lon\": ..}, got " + DescribeValueAt());
    return false;
  }

  bool PairPoint() {
    if (!Form(false)) return false;
    if (CompactPair()) return true;
    ++i_;  // '['
    Point2 p;
    SkipSpace();
    if (Peek() == ']') return Arity();  // [] is valid JSON, but not a point
    if (!Number(&p.x, "x")) return false;
    SkipSpace();
    if (Peek() != ',') return Arity();
    ++i_;
    SkipSpace();
    if (!Number(&p.z, "z")) return false;
    SkipSpace();
    if (Peek() != ']') return Arity();
    ++i_;
    out_.push_back(p);
    return true;
  }

  // "[x,z]" with no spaces, the form clients write, at i_: PairPoint's steps
  // without the space skipping and the Number wrapper (the whole parser runs
  // 12 % fewer instructions). Takes the pair only when every step succeeds; else it
  // leaves i_ alone and PairPoint decides, errors included.
  bool CompactPair() {
    const char* const end = s_.data() + s_.size();
    const char* p = s_.data() + i_ + 1;  // past the '['
    double x, z;
    const size_t x_length = ParseJsonNumberPrefix({p, size_t(end - p)}, &x);
    if (x_length == 0 || end - p <= ptrdiff_t(x_length) || p[x_length] != ',') return false;
    p += x_length + 1;
    const size_t z_length = ParseJsonNumberPrefix({p, size_t(end - p)}, &z);
    if (z_length == 0 || end - p <= ptrdiff_t(z_length) || p[z_length] != ']') return false;
    out_.push_back(Point2{x, z});
    i_ = size_t(p + z_length + 1 - s_.data());
    return true;
  }

  // Compact pairs "[x,z]," from i_ (a '['), many at once, also with one
  // space after each comma ("[x, z], [x, z]", as Python's json.dumps writes
  // them). The places of each pair's brackets and comma come from a bitmap
  // of the separator bytes, 64 bytes at a time, so each number is parsed
  // from a known start and end and the parses do not wait for one another
  // (in CompactPair, where a number starts depends on where the one before
  // ended). A pair is taken only when its numbers fill exactly the spans
  // between its separators and the next pair follows at once, before
  // `limit`. It stops at the first pair that is anything else (the last
  // one, other spacing, an error, the point limit) with i_ at that pair's
  // '[', and the scanner goes on from there: errors and their offsets are
  // the scanner's own. A body of another layout would pay for a bitmap a
  // pair, so after a run that takes nothing the callers wait a while
  // (compact_retry_at_) before they try again.
  void CompactRun(size_t limit) {
#if TERRAIN_X86_SIMD
    if (lat_lon_ && !out_.empty()) return;  // Form's error is the scanner's to give
    // Separator blocks (64 bytes from a block start up to `limit`) stay
    // inside the body; number windows end where their numbers end.
    constexpr size_t kBlock = 64;
    if (s_.size() < kBlock) return;
    limit = std::min(limit, s_.size() - kBlock);
    if (i_ >= limit) return;
    const char* const s = s_.data();
    size_t block = i_;
    uint64_t bits = SeparatorBits(s + block);
    const auto next = [&]() -> size_t {  // the next separator's index, or npos past `limit`
      while (bits == 0) {
        block += kBlock;
        if (block > limit) return std::string_view::npos;
        bits = SeparatorBits(s + block);
      }
      const size_t at = block + size_t(std::countr_zero(bits));
      bits &= bits - 1;
      return at;
    };
    const size_t start = i_;
    size_t open = next();  // i_ itself
    while (out_.size() < max_points_) {
      const size_t comma = next(), close = next(), after = next(), following = next();
      if (following >= limit) break;  // (npos too)
      if (s[comma] != ',' || s[close] != ']' || after != close + 1 || s[after] != ',' || s[following] != '[') break;
      const size_t gap = following - after;  // "],[" or "], ["
      if (gap != 1 && !(gap == 2 && s[after + 1] == ' ')) break;
      const size_t z_first = comma + 1 + (s[comma + 1] == ' ');
      double x, z;
      if (!ParseJsonNumberSpans(s_, open + 1, comma, z_first, close, &x, &z, &vector_misses_)) break;
      out_.push_back(Point2{x, z});
      lat_lon_ = false;
      open = following;
    }
    i_ = open;
    if (open == start) compact_retry_at_ = start + 16 * kBlock;
#else
    (void)limit;
#endif
  }

  bool Arity() {
    if (Peek() == ',' || Peek() == ']') {
      Fail(ErrorCode::kInvalidParameter, "point " + std::to_string(out_.size()) + " must have exactly two numbers [x, z]");
    } else {
      Syntax("expected ',' or ']' in point " + std::to_string(out_.size()));
    }
    return false;
  }

  bool LatLonPoint() {
    if (!Form(true)) return false;
    ++i_;  // '{'
    std::optional<double> lat, lon;
    SkipSpace();
    while (Peek() != '}') {
      std::string_view key;
      if (!String(&key)) return false;
      SkipSpace();
      if (!Expect(':', "expected ':' after an object key")) return false;
      SkipSpace();
      double v;
      if (key == "lat" || key == "lon") {
        if (!Number(&v, key == "lat" ? "lat" : "lon")) return false;
        (key == "lat" ? lat : lon) = v;
      } else {
        Fail(ErrorCode::kInvalidParameter, "unknown field " + JsonQuote(key) + " in point " +
                                               std::to_string(out_.size()) + "; expected \"lat\" and \"lon\"");
        return false;
      }
      SkipSpace();
      if (Peek() == ',') {
        ++i_;
        SkipSpace();
        if (Peek() != '"') {
          Syntax("expected a key after ',' in point " + std::to_string(out_.size()));
          return false;
        }
        continue;
      }
      if (Peek() != '}') { Syntax("expected ',' or '}' in point " + std::to_string(out_.size())); return false; }
    }
    ++i_;
    if (!lat || !lon) {
      Fail(ErrorCode::kMissingParameter, "point " + std::to_string(out_.size()) + " needs both \"lat\" and \"lon\"");
      return false;
    }
    out_.push_back(Point2{*lon, *lat});
    return true;
  }

  // Appends the parts' points and moves to the array's ']' when every part
  // parsed whole and the sum is within the limit; else the caller goes on
  // from here sequentially, as if there were no parts.
  bool TakeParts() {
    parts_done_->wait();
    size_t total = out_.size();
    bool whole = !lat_lon_;
    for (const Part& part : parts_) {
      whole = whole && part.ok;
      total += part.points.size();
    }
    if (!whole || total > max_points_) {
      parts_ = {};  // the rest is the scanner's, compact runs included
      return false;
    }
    for (const Part& part : parts_) out_.insert(out_.end(), part.points.begin(), part.points.end());
    i_ = parts_.back().end;
    parts_taken_ = unsigned(parts_.size());
    return true;
  }

  // All points of one request take one form.
  bool Form(bool lat_lon) {
    if (out_.empty()) { lat_lon_ = lat_lon; return true; }
    if (lat_lon_ == lat_lon) return true;
    Fail(ErrorCode::kInvalidParameter, "point " + std::to_string(out_.size()) +
                                           " mixes [x, z] and {\"lat\", \"lon\"} forms; use one form per request");
    return false;
  }

  std::string_view s_;
  size_t i_ = 0;
  size_t max_points_;
  std::vector<Point2>& out_;
  bool lat_lon_ = false;
  std::string key_buffer_;
  std::optional<ApiError> error_;
  std::span<Part> parts_;
  std::latch* parts_done_ = nullptr;
  unsigned parts_taken_ = 0;
  size_t compact_retry_at_ = 0;  // CompactRun waits until here after a run that took nothing
  unsigned vector_misses_ = 0;   // pairs ParseJsonNumberSpans' vector steps could not read
};

// The first '[' in [from, limit) that follows "]," (spaces allowed around the
// comma): in a body of [x, z] pairs, where a pair begins. Elsewhere (inside a
// string, another array) the scanner never reaches it as a point's start, or
// the part starting there does not parse as pairs; both fall back.
size_t FindPairStart(std::string_view s, size_t from, size_t limit) {
  for (size_t p = s.find('[', from); p < limit; p = s.find('[', p + 1)) {
    size_t q = p;
    const auto previous = [&] {
      while (q > 0 && IsJsonSpace(s[q - 1])) --q;
      return q > 0 ? s[--q] : '\0';
    };
    if (previous() == ',' && previous() == ']') return p;
  }
  return std::string_view::npos;
}

// Where parts 1.. of `parts` begin: one pair start near each 1/parts of the body.
std::vector<Scanner::Part> CutAtPairs(std::string_view body, unsigned parts) {
  std::vector<Scanner::Part> cuts;
  size_t from = 0;
  for (unsigned k = 1; k < parts; ++k) {
    const size_t at = FindPairStart(body, std::max(from, body.size() * k / parts), body.size() * (k + 1) / parts);
    if (at == std::string_view::npos) continue;
    Scanner::Part part;
    part.begin = at;
    cuts.push_back(std::move(part));
    from = at + 1;
  }
  return cuts;
}

}  // namespace

std::optional<ApiError> ParsePointsJson(std::string_view body, size_t max_points, std::vector<Point2>& out,
                                        ParsedPoints* info, unsigned parts) {
  out.clear();
  // The smallest point, "[0,0]," is 6 bytes: reserving for that bounds the
  // vector to one allocation without over-reserving for padded JSON.
  out.reserve(std::min(max_points, body.size() / 6 + 1));
  Scanner scanner(body, max_points, out);
  std::vector<Scanner::Part> rest = parts > 1 ? CutAtPairs(body, parts) : std::vector<Scanner::Part>{};
  if (rest.empty()) return scanner.Run(info);

  std::latch done(std::ptrdiff_t(rest.size()));
  scanner.JoinParts(rest, &done);
  std::optional<ApiError> result;
  ParallelParts(unsigned(rest.size() + 1), [&](unsigned part) {
    if (part == 0) {
      result = scanner.Run(info);
      return;
    }
    Scanner::Part& p = rest[part - 1];
    const size_t stop = part < rest.size() ? rest[part].begin : std::string_view::npos;
    try {
      p.points.reserve(std::min(max_points, (std::min(stop, body.size()) - p.begin) / 6 + 1));
      p.ok = Scanner(body, max_points, p.points).Pairs(p.begin, stop, &p.end);
    } catch (...) {  // (out of memory) this part is parsed again on the caller's thread
      p.ok = false;
    }
    done.count_down();
  });
  return result;
}

std::optional<ApiError> ViewPointsBinary(std::string_view body, size_t max_points, std::vector<Point2>& scratch,
                                         std::span<const Point2>* points) {
  static_assert(std::endian::native == std::endian::little, "the binary protocol is little-endian");
  if (body.size() % sizeof(Point2) != 0) {
    return ApiError{ErrorCode::kInvalidParameter,
                    "a binary body must be whole (x, z) pairs of little-endian float64, 16 bytes each; got " +
                        std::to_string(body.size()) + " bytes"};
  }
  const size_t n = body.size() / sizeof(Point2);
  if (n > max_points) {
    return ApiError{ErrorCode::kTooManyPoints, std::to_string(n) + " points is more than the " +
                                                   std::to_string(max_points) +
                                                   " allowed in one request (--max-points); split the batch"};
  }
  if (n == 0) {
    *points = {};  // (memcpy from a null body would be undefined, even of 0 bytes)
  } else if (reinterpret_cast<uintptr_t>(body.data()) % alignof(Point2) == 0) {
    *points = {reinterpret_cast<const Point2*>(body.data()), n};
  } else {
    scratch.resize(n);
    std::memcpy(scratch.data(), body.data(), body.size());
    *points = scratch;
  }
  return std::nullopt;
}

}  // namespace terrain::api
