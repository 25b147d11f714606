// Plain request/response structs that handlers work on, so handlers are
// tested without sockets and no HTTP library type leaves http_server.cc.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace terrain::api {

// Decoded query parameters (the same container httplib fills in, so the
// server passes its own map without a copy).
using QueryParams = std::multimap<std::string, std::string>;

struct ApiRequest {
  std::string_view method;        // "GET", "POST", ... (HEAD is answered as GET)
  std::string_view path;          // decoded path, no query string
  const QueryParams* query = nullptr;
  std::string_view content_type;  // the Content-Type header, "" when absent
  std::string_view body;
  std::string_view authorization;  // the Authorization header, "" when absent
  bool from_loopback = true;       // the peer is 127.0.0.0/8 or ::1
  // The transport's live count of requests in progress, this one included
  // (null: unknown). A large batch spreads over the cores only when it is 1.
  const std::atomic<int64_t>* requests_in_progress = nullptr;
};

struct ApiResponse {
  int status = 200;
  // Always a string literal (or other static text): no allocation per answer.
  std::string_view content_type = "application/json; charset=utf-8";
  std::string body;
  std::string allow;   // the Allow header of a 405
  size_t points = 0;   // points answered, for the access log and metrics
};

}  // namespace terrain::api
