#include "api/http_server.h"

#include <sys/socket.h>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <httplib.h>

#include "api/connection_guard.h"
#include "api/errors.h"

namespace {
// cpp-httplib 0.11 hands each accepted socket straight to a closure for its
// task queue, so the queue cannot tell which socket a task serves. The
// library calls accept() through the dynamic linker, so this definition in the
// executable takes its place and notes the socket; TaskQueue::enqueue, called
// next on the same (listening) thread, picks it up.
thread_local int last_accepted_socket = -1;
}  // namespace

extern "C" int accept(int fd, sockaddr* __restrict address, socklen_t* __restrict length) {
  const int socket = accept4(fd, address, length, 0);
  last_accepted_socket = socket;
  return socket;
}

namespace terrain::api {
namespace {

// httplib's worker pool replaced by the ConnectionGuard (slow and silent
// clients cannot hold the workers; stop closes idle keep-alive connections).
class GuardedTaskQueue final : public httplib::TaskQueue {
 public:
  GuardedTaskQueue(ConnectionGuard::Limits limits, std::shared_ptr<ConnectionGuard::Counters> counters)
      : guard_(limits, std::move(counters)) {}
  void enqueue(std::function<void()> serve) override {
    guard_.Admit(std::exchange(last_accepted_socket, -1), std::move(serve));
  }
  void shutdown() override { guard_.Shutdown(); }

 private:
  ConnectionGuard guard_;
};

// httplib copies a header's value from a const std::string&: the usual
// types as constants spare building one for every answer.
const std::string& ContentTypeValue(std::string_view type, std::string& other) {
  static const std::string json = std::string(ApiResponse{}.content_type), binary = "application/octet-stream";
  if (type == json) return json;
  if (type == binary) return binary;
  other.assign(type);
  return other;
}

// httplib listens with a backlog of 5 (compiled into Debian's library),
// which drops SYNs when dozens of load-test connections open at once.
// listen() on a listening socket only updates the backlog, so this subclass
// raises it after binding; svr_sock_ is protected for exactly such needs.
class TunedServer : public httplib::Server {
 public:
  void RaiseBacklog(int backlog) {
    const auto sock = svr_sock_.load();
    if (sock != INVALID_SOCKET) ::listen(sock, backlog);
  }
};

bool ExpectsBody(const std::string& method) {
  // The methods httplib reads a body for (detail::expect_content), but PRI:
  // it has no route of ours, so httplib would read its body itself, chunked
  // ones without any limit.
  return method == "POST" || method == "PUT" || method == "PATCH" || method == "DELETE";
}

bool IsDecimal(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

// Framing httplib would read in a way a proxy in front may not (RFC 9112
// sections 6.1 and 6.3): it lets Transfer-Encoding win over Content-Length,
// reads any Transfer-Encoding but "chunked" as none, takes the first of
// several Content-Lengths and reads "+5" or "5x" as 5. Refused, so that no
// two readers of one stream disagree on where a request ends.
std::optional<std::string> FramingError(const httplib::Request& req) {
  const size_t lengths = req.get_header_value_count("Content-Length");
  const size_t encodings = req.get_header_value_count("Transfer-Encoding");
  if (lengths > 0 && encodings > 0) return "a request may not have both Content-Length and Transfer-Encoding";
  if (encodings > 1) return "a request may have one Transfer-Encoding header";
  if (encodings == 1) {
    const std::string te = req.get_header_value("Transfer-Encoding");
    if (!EqualsIgnoreCase(te, "chunked")) return "Transfer-Encoding " + JsonQuote(te) + " is not supported; send chunked or a Content-Length";
  }
  for (size_t k = 0; k < lengths; ++k) {
    const std::string value = req.get_header_value("Content-Length", k);
    if (!IsDecimal(value)) return "Content-Length must be a number of bytes, got " + JsonQuote(value);
    if (value != req.get_header_value("Content-Length", 0)) return "the request has two different Content-Lengths";
  }
  return std::nullopt;
}

// A body past --max-body-mb is still read, and dropped, up to this much.
size_t DrainCap(size_t max_body_bytes) { return max_body_bytes + (size_t(64) << 20); }

// httplib 0.11 closes a connection only when the request asked to; the guard
// closes it once the answer is written.
void CloseAfterAnswer(httplib::Response& res) {
  res.set_header("Connection", "close");
  ConnectionGuard::CloseAfterAnswer();
}

}  // namespace

class HttpServer::Impl {
 public:
  Impl(Service& service, HttpConfig config) : service_(service), config_(std::move(config)) {
    service_.SetTransportMetrics([counters = connection_counters_] { return ConnectionGuard::RenderMetrics(*counters); });
    server_.new_task_queue = [c = config_, counters = connection_counters_] {
      ConnectionGuard::Limits limits;
      limits.workers = c.threads;
      limits.first_byte = std::chrono::seconds(c.read_timeout_s);
      limits.headers = std::chrono::seconds(c.read_timeout_s);
      limits.keep_alive = std::chrono::seconds(c.keep_alive_timeout_s);
      return new GuardedTaskQueue(limits, counters);
    };
    // Runs after each answer is written (httplib's access-log hook).
    server_.set_logger([](const httplib::Request&, const httplib::Response&) { ConnectionGuard::OnResponseWritten(); });
    server_.set_tcp_nodelay(true);  // Nagle + delayed ACK costs ~40 ms a small answer
    // httplib's default sets SO_REUSEPORT, so a second server on a port in
    // use started and took half its connections. SO_REUSEADDR alone still
    // lets a restart bind while the old connections are in TIME_WAIT.
    server_.set_socket_options([](socket_t sock) {
      const int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    // httplib closes a connection after this many requests (default 5): make that rare.
    server_.set_keep_alive_max_count(1000000);
    server_.set_keep_alive_timeout(config_.keep_alive_timeout_s);
    server_.set_read_timeout(config_.read_timeout_s, 0);
    server_.set_write_timeout(config_.write_timeout_s, 0);
    // httplib drains a Content-Length past its own limit without calling
    // back, so the guard could not hold that drain to the body rate (a byte
    // every few seconds would keep it going). Its limit is the drain cap;
    // ReadAndAnswer enforces --max-body-mb while it sees every byte.
    server_.set_payload_max_length(DrainCap(service_.config().max_body_bytes));

    server_.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      ConnectionGuard::OnRequestHeaders();
      if (const auto error = FramingError(req)) {
        RefuseAndClose(req, res, {ErrorCode::kInvalidParameter, *error});
        return httplib::Server::HandlerResponse::Handled;
      }
      // httplib would inflate a gzip or br body before we see a byte, so the
      // body rate would count inflated bytes (a trickle of compressed zeros
      // earning an hour) and 64 KB on the wire could cost 64 MB of work.
      if (const std::string coding = req.get_header_value("Content-Encoding");
          !coding.empty() && !EqualsIgnoreCase(coding, "identity")) {
        RefuseAndClose(req, res, {ErrorCode::kUnsupportedMediaType, "request bodies are taken uncompressed; "
                                                                    "Content-Encoding " + JsonQuote(coding) +
                                                                    " is not supported"});
        return httplib::Server::HandlerResponse::Handled;
      }
      // A request without Content-Length or Transfer-Encoding has no body
      // (RFC 9112 section 6.3): answer it now instead of letting httplib wait
      // for a body until the read timeout.
      const bool has_body = req.get_header_value_count("Transfer-Encoding") > 0 ||
                            (req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0");
      if (ExpectsBody(req.method) && has_body) return httplib::Server::HandlerResponse::Unhandled;
      Answer(req, res, {});
      // A body no route reads (a GET with one) would be read as the next request.
      if (has_body) CloseAfterAnswer(res);
      return httplib::Server::HandlerResponse::Handled;
    });
    // Bodies are read through a ContentReader so the --max-body-mb limit
    // holds for chunked bodies too (httplib enforces its payload limit only
    // for Content-Length ones).
    auto with_body = [this](const httplib::Request& req, httplib::Response& res,
                            const httplib::ContentReader& reader) { ReadAndAnswer(req, res, reader); };
    server_.Post(".*", with_body);
    server_.Put(".*", with_body);
    server_.Patch(".*", with_body);
    server_.Delete(".*", with_body);

    // Only answers the library made itself arrive here with an empty body.
    server_.set_error_handler(httplib::Server::HandlerWithResponse(
        [this](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
      const ApiError error = ErrorForLibraryStatus(res.status, service_.config().max_body_bytes);
      ApiResponse api = ErrorResponse(error);
      res.set_content(api.body, std::string(api.content_type));
      // After a request the library could not parse (400, 414, 431) the
      // stream is out of step: the rest would be read as another request.
      // httplib 0.11 would keep reading it, so the guard closes it.
      if (res.status != 413) CloseAfterAnswer(res);
      service_.RecordLibraryAnswer(req.method, req.path, res.status);
      return httplib::Server::HandlerResponse::Handled;
    }));
    server_.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
      ApiResponse api = ErrorResponse({ErrorCode::kInternal, "internal error"});
      res.status = api.status;
      res.set_content(api.body, std::string(api.content_type));
      CloseAfterAnswer(res);  // the stream is wherever the exception left it
    });
    // Runs just before each answer is written: from here the client must
    // take it at the guard's minimum rate.
    server_.set_post_routing_handler([](const httplib::Request&, httplib::Response& res) {
      ConnectionGuard::OnAnswerReady(res.body.size());
    });
  }

  void ReadAndAnswer(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    const size_t limit = service_.config().max_body_bytes;
    if (req.is_multipart_form_data()) {
      // No route takes form uploads; httplib's multipart reader needs
      // callbacks we do not give, so the body is refused unread.
      Answer(req, res, {});
      CloseAfterAnswer(res);
      return;
    }
    // Past the limit the rest is read and dropped, up to the drain cap, so
    // the 413 reaches the client and the connection stays in step; beyond
    // the cap the read is abandoned and the connection closed.
    const size_t drain_cap = DrainCap(limit);
    const size_t declared = req.get_header_value<uint64_t>("Content-Length");  // 0 when chunked
    std::string body;
    if (declared > 0 && declared <= limit) body.reserve(declared);  // one allocation for the whole body
    size_t received = 0;
    ConnectionGuard::OnBodyProgress(0);
    const bool complete = reader([&](const char* data, size_t length) {
      received += length;
      ConnectionGuard::OnBodyProgress(received);
      if (received <= limit) {
        body.append(data, length);
        return true;
      }
      body.clear();
      return received <= drain_cap;
    });
    ConnectionGuard::OnBodyDone();
    // httplib refuses a Content-Length past the drain cap itself, with 413.
    const bool too_large = received > limit || (!complete && res.status == 413);
    if (too_large || !complete) {
      RefuseAndClose(req, res, too_large ? ErrorForLibraryStatus(413, limit)
                                         : ApiError{ErrorCode::kInvalidParameter, "the request body could not be read"});
      return;
    }
    Answer(req, res, body);
  }

  // Answers `error` and closes the connection: the request's body (if any)
  // is not read, or not all of it, so the stream is out of step.
  void RefuseAndClose(const httplib::Request& req, httplib::Response& res, const ApiError& error) {
    const ApiResponse api = ErrorResponse(error);
    res.status = api.status;
    res.set_content(api.body, std::string(api.content_type));
    CloseAfterAnswer(res);
    service_.RecordLibraryAnswer(req.method, req.path, res.status);
  }

  void Answer(const httplib::Request& req, httplib::Response& res, std::string_view body) {
    ApiRequest api_req;
    api_req.method = req.method;
    api_req.path = req.path;
    api_req.query = &req.params;
    const auto ct = req.headers.find("Content-Type");
    if (ct != req.headers.end()) api_req.content_type = ct->second;
    api_req.body = body;
    if (const auto auth = req.headers.find("Authorization"); auth != req.headers.end()) {
      api_req.authorization = auth->second;
    }
    const std::string& peer = req.remote_addr;
    api_req.from_loopback = peer.starts_with("127.") || peer == "::1" || peer.starts_with("::ffff:127.");
    api_req.requests_in_progress = &connection_counters_->requests_in_progress;
    ApiResponse api = service_.Handle(api_req);
    res.status = api.status;
    if (!api.allow.empty()) res.set_header("Allow", api.allow);
    // Moved, not copied: batch answers can be tens of megabytes.
    res.body = std::move(api.body);
    std::string other;
    res.set_header("Content-Type", ContentTypeValue(api.content_type, other));
  }

  Service& service_;
  HttpConfig config_;
  std::shared_ptr<ConnectionGuard::Counters> connection_counters_ = std::make_shared<ConnectionGuard::Counters>();
  TunedServer server_;
};

HttpServer::HttpServer(Service& service, HttpConfig config)
    : impl_(std::make_unique<Impl>(service, std::move(config))) {}
HttpServer::~HttpServer() = default;

int HttpServer::Bind(std::string* error) {
  auto& s = impl_->server_;
  const auto& c = impl_->config_;
  int port = c.port;
  if (c.port == 0) {
    port = s.bind_to_any_port(c.host);
    if (port <= 0) port = -1;
  } else if (!s.bind_to_port(c.host, c.port)) {
    port = -1;
  }
  if (port < 0) {
    *error = "cannot listen on " + c.host + ":" + std::to_string(c.port) +
             " (address in use, not a local address, or not permitted)";
    return -1;
  }
  s.RaiseBacklog(c.listen_backlog);
  return port;
}

bool HttpServer::Serve() { return impl_->server_.listen_after_bind(); }

void HttpServer::Stop() { impl_->server_.stop(); }
bool HttpServer::IsRunning() const { return impl_->server_.is_running(); }

}  // namespace terrain::api
