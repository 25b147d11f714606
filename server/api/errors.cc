#include "api/errors.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "core/tile_cache.h"

namespace terrain::api {

namespace {
struct ErrorRow {
  ErrorCode code;
  int status;
  std::string_view name;
};

// The spec's table (API.md section 4), in one place.
constexpr ErrorRow kErrorTable[] = {
    {ErrorCode::kInvalidJson, 400, "invalid_json"},
    {ErrorCode::kInvalidParameter, 400, "invalid_parameter"},
    {ErrorCode::kMissingParameter, 400, "missing_parameter"},
    {ErrorCode::kUnknownTerrain, 404, "unknown_terrain"},
    {ErrorCode::kNotFound, 404, "not_found"},
    {ErrorCode::kOutOfBounds, 404, "out_of_bounds"},
    {ErrorCode::kNoData, 404, "no_data"},
    {ErrorCode::kMethodNotAllowed, 405, "method_not_allowed"},
    {ErrorCode::kTooManyPoints, 413, "too_many_points"},
    {ErrorCode::kBodyTooLarge, 413, "body_too_large"},
    {ErrorCode::kUnsupportedMediaType, 415, "unsupported_media_type"},
    {ErrorCode::kUnauthorized, 401, "unauthorized"},
    {ErrorCode::kForbidden, 403, "forbidden"},
    {ErrorCode::kReloadFailed, 500, "reload_failed"},
    {ErrorCode::kTileUnavailable, 503, "tile_unavailable"},
    {ErrorCode::kInternal, 500, "internal_error"},
};

const ErrorRow& RowFor(ErrorCode code) {
  for (const ErrorRow& row : kErrorTable) {
    if (row.code == code) return row;
  }
  return kErrorTable[std::size(kErrorTable) - 1];
}
}  // namespace

int HttpStatusFor(ErrorCode code) { return RowFor(code).status; }
std::string_view ErrorCodeName(ErrorCode code) { return RowFor(code).name; }

size_t Utf8SequenceLength(std::string_view s, size_t at) {
  auto byte = [&](size_t k) { return at + k < s.size() ? static_cast<unsigned char>(s[at + k]) : 0u; };
  auto continuation = [&](size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) { return byte(k) >= lo && byte(k) <= hi; };
  const unsigned b0 = byte(0);
  if (b0 >= 0xC2 && b0 <= 0xDF) return continuation(1) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const unsigned lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
    return continuation(1, lo, hi) && continuation(2) ? 3 : 0;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const unsigned lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
    return continuation(1, lo, hi) && continuation(2) && continuation(3) ? 4 : 0;
  }
  return 0;
}

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string JsonQuote(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      if (const size_t n = Utf8SequenceLength(s, i)) {  // well-formed: as it is
        out.append(s.data() + i, n);
        i += n - 1;
        continue;
      }
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c >= 0x80) {
          // Control bytes and bytes that are not UTF-8 are escaped one by
          // one, so a message quoting a bad request is still valid JSON.
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += char(c);
        }
    }
  }
  out += '"';
  return out;
}

void AppendLogText(std::string_view text, char* out, size_t capacity, size_t* length) {
  static constexpr char kHex[] = "0123456789abcdef";
  size_t n = *length;
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f && c != '\\') {
      if (n + 1 > capacity) break;
      out[n++] = ch;
    } else {
      if (n + 4 > capacity) break;
      out[n++] = '\\';
      out[n++] = 'x';
      out[n++] = kHex[c >> 4];
      out[n++] = kHex[c & 15];
    }
  }
  *length = n;
}

std::string PrintableText(std::string_view text) {
  std::string out(text.size() * 4, '\0');
  size_t length = 0;
  AppendLogText(text, out.data(), out.size(), &length);
  out.resize(length);
  return out;
}

std::string_view MediaType(std::string_view content_type) {
  std::string_view t = content_type.substr(0, content_type.find(';'));
  while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
  while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
  return t;
}

bool IsJsonMediaType(std::string_view content_type) {
  const std::string_view media = MediaType(content_type);
  return media.empty() || EqualsIgnoreCase(media, "application/json");
}

ApiError TileUnavailableError(const TileFailureScope& failures) {
  // No failure recorded: the query met a tile whose load failed before this
  // request began (the cache keeps the failure for a while).
  std::string m = "a tile this request needs could not be loaded now (the request may be retried): " +
                  (failures.failed() ? failures.first().message() : std::string("the tile under this point"));
  if (failures.count() > 1) m += " (" + std::to_string(failures.count()) + " failed tile lookups in this request)";
  return {ErrorCode::kTileUnavailable, std::move(m)};
}

ApiResponse ErrorResponse(const ApiError& error) {
  ApiResponse r;
  r.status = HttpStatusFor(error.code);
  r.body = "{\"error\":{\"code\":\"";
  r.body += ErrorCodeName(error.code);
  r.body += "\",\"message\":";
  r.body += JsonQuote(error.message);
  r.body += "}}";
  return r;
}

ApiError ErrorForLibraryStatus(int status, size_t max_body_bytes) {
  switch (status) {
    case 413:
      return {ErrorCode::kBodyTooLarge, "the request body is larger than the server's limit of " +
                                            std::to_string(max_body_bytes / (1024 * 1024)) +
                                            " MiB (--max-body-mb); send the points in smaller batches"};
    case 414:
      return {ErrorCode::kInvalidParameter, "the request URI is too long; send many points with POST .../heights"};
    case 404: return {ErrorCode::kNotFound, "no such route; see /openapi.json for the API"};
    case 405: return {ErrorCode::kMethodNotAllowed, "method not allowed on this route"};
    default:
      return {ErrorCode::kInvalidParameter, "the HTTP request could not be parsed (status " +
                                                std::to_string(status) + ")"};
  }
}

}  // namespace terrain::api
