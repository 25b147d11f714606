// The API's error codes and the one table that maps them to HTTP statuses
// (../shared/spec/API.md section 4). Nothing else in the server picks a status
// for an error: the compatibility routes write their errors in the shapes of
// the services they imitate, with statuses from this table too.
#pragma once

#include <string>
#include <string_view>

#include "api/api_types.h"

namespace terrain {
class TileFailureScope;  // core/tile_cache.h
}  // namespace terrain

namespace terrain::api {

enum class ErrorCode {
  kInvalidJson,
  kInvalidParameter,
  kMissingParameter,
  kUnknownTerrain,
  kNotFound,
  kOutOfBounds,
  kNoData,
  kMethodNotAllowed,
  kTooManyPoints,
  kBodyTooLarge,
  kUnsupportedMediaType,
  kUnauthorized,
  kForbidden,
  kReloadFailed,
  kInternal,
  kTileUnavailable,  // 503: a lazily loaded tile could not be read or decoded now (retried next request)
};

struct ApiError {
  ErrorCode code;
  std::string message;  // a sentence a person can act on
};

int HttpStatusFor(ErrorCode code);
std::string_view ErrorCodeName(ErrorCode code);  // "invalid_json", ...

// {"error": {"code": ..., "message": ...}} with the table's status.
ApiResponse ErrorResponse(const ApiError& error);

// The error a bare HTTP status produced by the HTTP library itself stands for
// (413 from the body limit, 400 from a malformed request line, ...).
ApiError ErrorForLibraryStatus(int status, size_t max_body_bytes);

// 503 tile_unavailable for the tile loads `failures` recorded: the message
// names the first failed file and says how many lookups failed.
ApiError TileUnavailableError(const TileFailureScope& failures);

// `s` quoted as a JSON string (with escapes), for messages and answers.
std::string JsonQuote(std::string_view s);

// Appends `text` to out[*length..capacity) with control bytes, DEL and '\'
// as \xNN, stopping (never splitting an escape) where the next would not fit.
// For log lines: request paths arrive percent-decoded, methods the library
// refused are whatever the client sent, and file names and manifest strings
// are anyone's; "%0A" or "%1B[31m" would forge a line or reach a terminal.
void AppendLogText(std::string_view text, char* out, size_t capacity, size_t* length);

// `text` escaped as AppendLogText does, whole: one printable line.
std::string PrintableText(std::string_view text);

// ASCII case-insensitive equality (header values, media types).
bool EqualsIgnoreCase(std::string_view a, std::string_view b);

// A Content-Type's media type: before any ';' parameters, spaces trimmed.
std::string_view MediaType(std::string_view content_type);

// A body the JSON routes take: application/json in any case, with any
// parameters, or no Content-Type at all (curl -d without -H).
bool IsJsonMediaType(std::string_view content_type);

// The length of the well-formed UTF-8 sequence starting at s[at] (Unicode
// table 3-7: no overlong forms, no surrogates, nothing past U+10FFFF), or 0.
size_t Utf8SequenceLength(std::string_view s, size_t at);

}  // namespace terrain::api
