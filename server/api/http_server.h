// HttpServer: binds a Service to cpp-httplib. The only file that includes
// httplib.h on the server side.
//
// Every request reaches Service::Handle: body-less methods through the
// pre-routing hook (no regex routing cost), methods with bodies through one
// catch-all route each once httplib has read the body. Answers the library
// makes on its own (413 past --max-body-mb, 400 for a malformed request line)
// get the API's JSON error body in the error hook. Connections are served by
// a ConnectionGuard (api/connection_guard.h): silent and slowloris clients
// cannot hold the workers, and Stop() closes idle keep-alive connections.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "api/service.h"

namespace terrain::api {

struct HttpConfig {
  std::string host = "127.0.0.1";
  int port = 8080;            // 0 picks a free port
  int threads = 64;           // worker pool; a connection holds one from its first byte to its close
  int read_timeout_s = 5;     // a client that sends nothing this long, or is this slow to send its headers, is dropped
  int write_timeout_s = 5;    // a client that reads nothing this long is dropped
  int keep_alive_timeout_s = 5;
  int listen_backlog = 1024;
};

class HttpServer {
 public:
  HttpServer(Service& service, HttpConfig config);
  ~HttpServer();

  // Binds the port; returns the port bound (> 0), or -1 with `error` set.
  int Bind(std::string* error);

  // Serves until Stop(); requests in flight finish before it returns.
  bool Serve();

  // Safe from any thread (not from a signal handler).
  void Stop();
  // True once Serve's accept loop runs (Stop before that does nothing).
  bool IsRunning() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace terrain::api
