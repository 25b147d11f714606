// The batch request bodies of POST .../heights, parsed without a JSON DOM.
//
// JSON: {"points": [[x, z], ...]} or {"points": [{"lat": .., "lon": ..}, ...]}
// is scanned in one pass straight into a vector of Point2, numbers through
// the strict JSON number rules of json_number.h. Runs of pairs written
// without spaces, "[x,z],[x,z]", or with one after each comma, are read from
// a bitmap of their separators (SSE2), which gives every number's span
// before it is parsed. Binary: N little-endian
// float64 (x, z) pairs, viewed in place when the buffer is aligned.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "api/errors.h"
#include "core/surface.h"

namespace terrain::api {

struct ParsedPoints {
  // lat/lon points are stored as Point2{x = lon_deg, z = lat_deg}.
  bool lat_lon = false;
  // Ranges parsed on other threads and taken in (0: parsed on one thread).
  unsigned parts_taken = 0;
};

// Parses a JSON points body into `out` (cleared first). Fails with
// invalid_json (with the byte offset) for malformed JSON, invalid_parameter
// for a well-formed body of the wrong shape or an unknown field,
// missing_parameter without "points", and too_many_points past `max_points`.
// A coordinate too large for a double becomes infinity (that point has no
// height); it does not fail the request.
//
// With `parts` > 1, a large [x, z] body is cut into that many byte ranges at
// pair boundaries and they are parsed at once, one a thread (ParallelParts).
// The result, points or error, is the sequential one: a range that does not
// parse as whole pairs ending where the next range begins is parsed again by
// the sequential scanner, which then gives the exact error.
std::optional<ApiError> ParsePointsJson(std::string_view body, size_t max_points,
                                        std::vector<Point2>& out, ParsedPoints* info, unsigned parts = 1);

// Views a binary points body as Point2s: in place when `body` is 8-byte
// aligned (and the host little-endian), else copied into `scratch`. Fails with
// invalid_parameter when the length is not a multiple of 16 and
// too_many_points past `max_points`.
std::optional<ApiError> ViewPointsBinary(std::string_view body, size_t max_points,
                                         std::vector<Point2>& scratch, std::span<const Point2>* points);

}  // namespace terrain::api
