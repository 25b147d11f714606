#include "api/connection_guard.h"

#include <fcntl.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>

namespace terrain::api {

struct ConnectionGuard::Connection {
  const ConnectionGuard* guard = nullptr;
  // A duplicate of the served socket. The watchdog shuts the connection down
  // through it; since the guard closes it only after `serve` has returned, it
  // can never name a newer connection that reused the descriptor number.
  int socket = -1;
  std::function<void()> serve;
  int64_t admitted_at = 0;
  int64_t idle_allowance = 0;  // ns from an answer written to the next request's headers
  bool waiting = true;  // in the waiting room; guarded by mutex_
  bool close_after_answer = false;  // only its worker touches it
  bool in_request = false;          // counted in requests_in_progress; only its worker touches it
  int64_t body_started_at = 0;      // only its worker touches it
  // What the connection is doing, and when that must be done (0: no
  // deadline, while a request is handled and its answer written; those are
  // the server's time, bounded for the client by the write timeout).
  std::atomic<Phase> phase{Phase::kQueued};
  std::atomic<int64_t> deadline{0};
};

thread_local ConnectionGuard::Connection* ConnectionGuard::current_ = nullptr;

ConnectionGuard::ConnectionGuard(Limits limits, std::shared_ptr<Counters> counters)
    : limits_(limits), counters_(counters ? std::move(counters) : std::make_shared<Counters>()) {
  epoll_fd_ = epoll_create1(EPOLL_CLOEXEC);
  wake_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (epoll_fd_ >= 0 && wake_fd_ >= 0) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.ptr = nullptr;  // the wake-up
    epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, wake_fd_, &ev);
    waiting_room_ = std::thread([this] { WaitingRoomLoop(); });
  }
  const int workers = limits_.workers > 0 ? limits_.workers : 1;
  workers_.reserve(size_t(workers));
  for (int i = 0; i < workers; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

ConnectionGuard::~ConnectionGuard() {
  Shutdown();
  if (epoll_fd_ >= 0) close(epoll_fd_);
  if (wake_fd_ >= 0) close(wake_fd_);
}

int64_t ConnectionGuard::Now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

void ConnectionGuard::Admit(int socket, std::function<void()> serve) {
  auto* c = new Connection;
  c->guard = this;
  c->serve = std::move(serve);
  c->admitted_at = Now();
  c->idle_allowance = std::chrono::nanoseconds(limits_.keep_alive + limits_.headers).count();
  if (socket >= 0 && waiting_room_.joinable()) {
    c->socket = fcntl(socket, F_DUPFD_CLOEXEC, 0);
    // No descriptor for the guard (the process is out of them): the
    // connection is refused rather than served without deadlines.
    if (c->socket < 0) ::shutdown(socket, SHUT_RDWR);
  }
  if (c->socket < 0) {  // unguarded: straight to a worker
    std::lock_guard lock(mutex_);
    c->waiting = false;
    connections_.insert(c);
    queue_.push_back(c);
    queue_cv_.notify_one();
    return;
  }
  counters_->admitted.fetch_add(1, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    connections_.insert(c);
    if (stopping_) {
      ::shutdown(c->socket, SHUT_RDWR);
      c->waiting = false;
      queue_.push_back(c);
      queue_cv_.notify_one();
      return;
    }
  }
  epoll_event ev{};
  ev.events = EPOLLIN | EPOLLRDHUP | EPOLLONESHOT;
  ev.data.ptr = c;
  if (epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, c->socket, &ev) != 0) Dispatch(c);
}

void ConnectionGuard::Dispatch(Connection* c) {
  std::lock_guard lock(mutex_);
  if (!c->waiting) return;  // the watchdog got there first
  c->waiting = false;
  queue_.push_back(c);
  queue_cv_.notify_one();
}

void ConnectionGuard::WaitingRoomLoop() {
  epoll_event events[64];
  while (true) {
    // The 100 ms tick is the watchdog's resolution; deadlines are seconds.
    const int n = epoll_wait(epoll_fd_, events, 64, 100);
    for (int i = 0; i < n; ++i) {
      auto* c = static_cast<Connection*>(events[i].data.ptr);
      if (c == nullptr) {
        uint64_t ignored;
        [[maybe_unused]] ssize_t r = read(wake_fd_, &ignored, sizeof ignored);
        continue;
      }
      epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->socket, nullptr);
      Dispatch(c);
    }
    std::lock_guard lock(mutex_);
    if (watchdog_done_) return;
    if (stopping_ && !swept_) {
      swept_ = true;
      // Closed now: connections that have sent nothing (waiting) and idle
      // keep-alive ones, unless a request has begun to arrive on them. The
      // rest are requests in flight: they finish.
      for (Connection* c : connections_) {
        if (c->socket < 0) continue;
        const Phase phase = c->phase.load(std::memory_order_relaxed);
        if (!c->waiting && phase != Phase::kIdle) continue;
        int pending = 0;
        if (ioctl(c->socket, FIONREAD, &pending) == 0 && pending > 0) {
          if (c->waiting) {
            epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->socket, nullptr);
            c->waiting = false;
            queue_.push_back(c);
          }
          continue;
        }
        counters_->closed_at_stop.fetch_add(1, std::memory_order_relaxed);  // counted first: the client may look
        ::shutdown(c->socket, SHUT_RDWR);
        if (c->waiting) {
          epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->socket, nullptr);
          c->waiting = false;
          queue_.push_back(c);
        }
      }
      queue_cv_.notify_all();
    }
    // Also while stopping: a request in flight still has its deadlines, so a
    // slow client cannot hold the stop back.
    CheckDeadlines(Now());
  }
}

void ConnectionGuard::CheckDeadlines(int64_t now) {  // mutex_ held
  const int64_t first_byte = std::chrono::nanoseconds(limits_.first_byte).count();
  for (Connection* c : connections_) {
    if (c->socket < 0) continue;
    if (c->waiting) {
      if (now - c->admitted_at <= first_byte) continue;
      counters_->closed_silent.fetch_add(1, std::memory_order_relaxed);
      ::shutdown(c->socket, SHUT_RDWR);
      epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->socket, nullptr);
      c->waiting = false;
      queue_.push_back(c);
      queue_cv_.notify_one();
      continue;
    }
    int64_t deadline = c->deadline.load(std::memory_order_relaxed);
    if (deadline == 0 || now <= deadline) continue;
    // The worker's next read returns end-of-file and it closes the connection.
    // The exchange fails if the worker moved on meanwhile (a new deadline or none).
    if (c->deadline.compare_exchange_strong(deadline, 0, std::memory_order_relaxed)) {
      const Phase phase = c->phase.load(std::memory_order_relaxed);
      auto& counter = phase == Phase::kBody     ? counters_->closed_slow_body
                      : phase == Phase::kAnswer ? counters_->closed_slow_answer
                                                : counters_->closed_slow_headers;
      counter.fetch_add(1, std::memory_order_relaxed);
      ::shutdown(c->socket, SHUT_RDWR);
    }
  }
}

void ConnectionGuard::WorkerLoop() {
  while (true) {
    Connection* c = nullptr;
    {
      std::unique_lock lock(mutex_);
      queue_cv_.wait(lock, [&] { return !queue_.empty() || shut_down_; });
      if (queue_.empty()) return;  // shut down and nothing left to serve
      c = queue_.front();
      queue_.pop_front();
    }
    // The headers deadline starts on the worker: time spent queued for one
    // (all busy) is the server's, not the client's.
    if (c->socket >= 0) {
      c->phase.store(Phase::kHeaders, std::memory_order_relaxed);
      c->deadline.store(Now() + std::chrono::nanoseconds(limits_.headers).count(), std::memory_order_relaxed);
    }
    current_ = c;
    try {
      c->serve();
    } catch (...) {
      std::fputs("terrain-server: a connection's handler threw; connection closed\n", stderr);
    }
    current_ = nullptr;
    Finish(c);
  }
}

void ConnectionGuard::Finish(Connection* c) {
  // httplib logs (OnResponseWritten) every answer it tries to write, even to
  // a client gone away; this covers a connection that ends without one.
  if (c->in_request) counters_->requests_in_progress.fetch_sub(1, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    connections_.erase(c);
  }
  if (c->socket >= 0) close(c->socket);
  delete c;
}

void ConnectionGuard::Shutdown() {
  // Once; a caller racing the first waits for it to finish.
  std::call_once(shutdown_once_, [this] { StopAndJoin(); });
}

void ConnectionGuard::StopAndJoin() {
  const uint64_t one = 1;
  {
    std::unique_lock lock(mutex_);
    stopping_ = true;
    if (waiting_room_.joinable()) {
      [[maybe_unused]] ssize_t w = write(wake_fd_, &one, sizeof one);
      // The sweep first: it queues the waiting connections, which the
      // workers must still finish before they leave.
      queue_cv_.wait(lock, [&] { return swept_; });
    }
    shut_down_ = true;  // workers drain the queue, then leave
  }
  queue_cv_.notify_all();
  for (auto& t : workers_) t.join();
  workers_.clear();
  if (waiting_room_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      watchdog_done_ = true;
    }
    [[maybe_unused]] ssize_t w = write(wake_fd_, &one, sizeof one);
    waiting_room_.join();
  }
}

std::string ConnectionGuard::RenderMetrics(const Counters& c) {
  auto n = [](const std::atomic<uint64_t>& v) { return std::to_string(v.load(std::memory_order_relaxed)); };
  return "# HELP terrain_connections_accepted_total Connections accepted.\n"
         "# TYPE terrain_connections_accepted_total counter\n"
         "terrain_connections_accepted_total " + n(c.admitted) + "\n"
         "# HELP terrain_connections_closed_total Connections closed by the server before their answer was written: silent "
         "(no byte within the read timeout), slow_headers (headers not complete in time), slow_body (a body "
         "slower than 16 KiB/s on average after that grace), slow_answer (an answer taken slower than "
         "16 KiB/s on average after that grace), stop (waiting or idle at shutdown).\n"
         "# TYPE terrain_connections_closed_total counter\n"
         "terrain_connections_closed_total{reason=\"silent\"} " + n(c.closed_silent) + "\n"
         "terrain_connections_closed_total{reason=\"slow_headers\"} " + n(c.closed_slow_headers) + "\n"
         "terrain_connections_closed_total{reason=\"slow_body\"} " + n(c.closed_slow_body) + "\n"
         "terrain_connections_closed_total{reason=\"slow_answer\"} " + n(c.closed_slow_answer) + "\n"
         "terrain_connections_closed_total{reason=\"stop\"} " + n(c.closed_at_stop) + "\n"
         "# HELP terrain_requests_in_progress Requests between their headers and their answer written.\n"
         "# TYPE terrain_requests_in_progress gauge\n"
         "terrain_requests_in_progress " + std::to_string(c.requests_in_progress.load(std::memory_order_relaxed)) + "\n";
}

void ConnectionGuard::OnRequestHeaders() {
  if (Connection* c = current_) {
    c->phase.store(Phase::kHandling, std::memory_order_relaxed);
    c->deadline.store(0, std::memory_order_relaxed);
    if (!c->in_request && c->guard != nullptr) {
      c->in_request = true;
      c->guard->counters_->requests_in_progress.fetch_add(1, std::memory_order_relaxed);
    }
  }
}

void ConnectionGuard::OnBodyProgress(size_t received) {
  Connection* c = current_;
  if (c == nullptr || c->socket < 0 || c->guard == nullptr) return;
  const int64_t now = Now();
  if (c->phase.load(std::memory_order_relaxed) != Phase::kBody) {
    c->body_started_at = now;
    c->phase.store(Phase::kBody, std::memory_order_relaxed);
  }
  const Limits& l = c->guard->limits_;
  const double allowed_s = l.min_body_rate > 0 ? double(received) / double(l.min_body_rate) : 1e6;
  c->deadline.store(c->body_started_at + std::chrono::nanoseconds(l.headers).count() + int64_t(allowed_s * 1e9),
                    std::memory_order_relaxed);
}

void ConnectionGuard::OnBodyDone() { OnRequestHeaders(); }

void ConnectionGuard::OnAnswerReady(size_t bytes) {
  Connection* c = current_;
  if (c == nullptr || c->socket < 0 || c->guard == nullptr) return;
  const Limits& l = c->guard->limits_;
  c->phase.store(Phase::kAnswer, std::memory_order_relaxed);
  if (l.min_answer_rate == 0) {
    c->deadline.store(0, std::memory_order_relaxed);
    return;
  }
  const double allowed_s = double(bytes) / double(l.min_answer_rate);
  c->deadline.store(Now() + std::chrono::nanoseconds(l.headers).count() + int64_t(allowed_s * 1e9),
                    std::memory_order_relaxed);
}

void ConnectionGuard::CloseAfterAnswer() {
  if (Connection* c = current_) c->close_after_answer = true;
}

void ConnectionGuard::OnResponseWritten() {
  Connection* c = current_;
  if (c == nullptr) return;
  if (c->in_request) {
    c->in_request = false;
    c->guard->counters_->requests_in_progress.fetch_sub(1, std::memory_order_relaxed);
  }
  if (c->socket < 0) return;
  if (c->close_after_answer) {
    // Drop what the client has sent beyond the bad request, so closing does
    // not reset the connection before it has read the answer; the answer
    // itself is already queued, and the FIN follows it.
    char discard[4096];
    for (int k = 0; k < 16 && recv(c->socket, discard, sizeof discard, MSG_DONTWAIT) > 0; ++k) {
    }
    ::shutdown(c->socket, SHUT_RDWR);
    c->deadline.store(0, std::memory_order_relaxed);
    return;
  }
  c->phase.store(Phase::kIdle, std::memory_order_relaxed);
  c->deadline.store(Now() + c->idle_allowance, std::memory_order_relaxed);
}

}  // namespace terrain::api
