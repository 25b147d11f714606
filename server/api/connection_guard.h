// ConnectionGuard: the worker pool behind the HTTP server, made safe against
// slow and silent clients.
//
// A thread-per-connection server (cpp-httplib) gives every accepted socket a
// worker until it closes, and bounds only each single read. So a client that
// connects and sends nothing holds a worker for the read timeout, and one that
// sends its headers a byte a second holds it for as long as it likes. Both
// starve everyone else once there are as many of them as workers.
//
// The guard changes two things:
//   - A new connection waits in an epoll "waiting room" (one thread, no worker)
//     until its first byte arrives; silent ones are closed there after
//     `first_byte`.
//   - Once on a worker, a connection has `headers` to finish each request's
//     headers, counted from its first byte and, between keep-alive requests,
//     from the end of the previous answer plus `keep_alive`. A watchdog shuts
//     down the socket of a connection past its deadline, which wakes the
//     worker with end-of-file. A request body must then arrive at
//     `min_body_rate` on average, after the same grace, and the answer must
//     be taken at `min_answer_rate` (a client reading a little every few
//     seconds would otherwise hold a worker for as long as it likes: the
//     write timeout bounds only each single stall).
// Stopping closes waiting and idle keep-alive connections at once and lets
// requests in flight finish.
//
// This file knows nothing of HTTP: the server tells it when a request's
// headers are parsed and when its answer is written (the two hooks below,
// called on the worker serving the connection).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_set>
#include <vector>

namespace terrain::api {

class ConnectionGuard {
 public:
  struct Limits {
    int workers = 64;
    std::chrono::milliseconds first_byte{5000};  // silent new connection: closed after this
    std::chrono::milliseconds headers{5000};     // first byte (or idle end) to headers parsed
    std::chrono::milliseconds keep_alive{5000};  // the idle wait between keep-alive requests
    // A request body must arrive at least this fast on average (bytes/s),
    // after a grace of `headers`; 0: no limit.
    size_t min_body_rate = 16 * 1024;
    // The answer must be taken at least this fast on average (bytes/s),
    // after the same grace; 0: no limit.
    size_t min_answer_rate = 16 * 1024;
  };

  // What the guard has done, for metrics and tests. Shared so the counts
  // outlive a guard (the HTTP library makes one per Serve()).
  struct Counters {
    std::atomic<uint64_t> admitted{0};
    std::atomic<uint64_t> closed_silent{0};        // never sent a byte within first_byte
    std::atomic<uint64_t> closed_slow_headers{0};  // past the headers deadline
    std::atomic<uint64_t> closed_slow_body{0};     // body slower than min_body_rate
    std::atomic<uint64_t> closed_slow_answer{0};   // answer taken slower than min_answer_rate
    std::atomic<uint64_t> closed_at_stop{0};       // waiting or idle when the server stopped
    // Requests from headers parsed to answer written (or their connection's
    // end): how busy the server is, for work that may spread over the cores.
    std::atomic<int64_t> requests_in_progress{0};
  };

  explicit ConnectionGuard(Limits limits, std::shared_ptr<Counters> counters = nullptr);
  ~ConnectionGuard();  // Shutdown()
  ConnectionGuard(const ConnectionGuard&) = delete;
  ConnectionGuard& operator=(const ConnectionGuard&) = delete;

  // Takes an accepted connection. `serve` runs on a worker once the client has
  // sent something; it owns `socket` and closes it. A socket of -1 (unknown)
  // runs `serve` on a worker unguarded.
  void Admit(int socket, std::function<void()> serve);

  // Closes waiting and idle connections, lets requests in flight finish, and
  // joins every thread. Safe to call more than once, from any threads.
  void Shutdown();

  const Counters& counts() const { return *counters_; }

  // The counters in Prometheus text format.
  static std::string RenderMetrics(const Counters& counters);

  // Called on the worker serving a connection (no-ops elsewhere).
  static void OnRequestHeaders();  // the request's headers are parsed
  static void OnBodyProgress(size_t received);  // `received` bytes of its body read so far
  static void OnBodyDone();         // its body is read
  static void OnAnswerReady(size_t bytes);  // its answer, `bytes` long, is about to be written
  static void OnResponseWritten();  // its answer is written
  // The connection closes once this answer is written (the request could not
  // be parsed, so the rest of the stream cannot be trusted).
  static void CloseAfterAnswer();

 private:
  // kIdle: waiting for the next keep-alive request after an answer.
  enum class Phase : uint8_t { kQueued, kHeaders, kHandling, kBody, kAnswer, kIdle };
  struct Connection;
  static thread_local Connection* current_;  // the connection this worker serves
  using Clock = std::chrono::steady_clock;

  static int64_t Now();
  void WaitingRoomLoop();
  void WorkerLoop();
  void Dispatch(Connection* c);
  void Finish(Connection* c);
  void CheckDeadlines(int64_t now);
  void StopAndJoin();  // Shutdown's work, run once

  const Limits limits_;
  int epoll_fd_ = -1;
  int wake_fd_ = -1;  // eventfd: wakes the waiting room for Shutdown()

  std::mutex mutex_;  // connections_, queue_ and the flags below; never held on a request's path
  std::condition_variable queue_cv_;
  std::unordered_set<Connection*> connections_;
  std::deque<Connection*> queue_;
  std::once_flag shutdown_once_;
  bool stopping_ = false;
  bool shut_down_ = false;
  bool swept_ = false;          // the waiting room has closed what stopping closes
  bool watchdog_done_ = false;  // the workers are joined: the waiting room's thread leaves

  const std::shared_ptr<Counters> counters_;

  std::thread waiting_room_;
  std::vector<std::thread> workers_;
};

}  // namespace terrain::api
