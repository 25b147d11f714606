// ConnectionGuard over socket pairs: the "server" end is admitted with a serve
// function that reads like an HTTP worker would; the test plays the client.
//
// Timing: these tests also run under ThreadSanitizer (scripts/sanitize.sh)
// on loaded two-core machines, where a thread may be late by hundreds of
// milliseconds. So the limits are around a second, every "not before" and
// "soon after" bound keeps several hundred milliseconds (at least 3x what a
// quiet machine needs) from the behaviour it separates, and a wait for
// something that must happen (kWait) costs time only when the test fails.
// The watchdog's own resolution is its 100 ms tick.
#include "api/connection_guard.h"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace terrain::api {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct Pair {
  int server = -1;
  int client = -1;
  Pair() {
    int fds[2];
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds), 0);
    server = fds[0];
    client = fds[1];
  }
  ~Pair() {
    if (client >= 0) close(client);
  }
};

// Reads until "\n\n" or end-of-file; returns what it read (a worker's header read).
std::string ReadHeaders(int fd) {
  std::string got;
  char c;
  while (recv(fd, &c, 1, 0) == 1) {
    got += c;
    if (got.ends_with("\n\n")) break;
  }
  return got;
}

// True once `fd` reads end-of-file (or an error) within `limit`.
bool ClosedWithin(int fd, std::chrono::milliseconds limit) {
  timeval tv{};
  tv.tv_sec = long(limit / 1s);
  tv.tv_usec = long(std::chrono::duration_cast<std::chrono::microseconds>(limit % 1s).count());
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  char c;
  const ssize_t n = recv(fd, &c, 1, 0);
  return n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK);
}

constexpr std::chrono::milliseconds kFirstByte = 1500ms;
constexpr std::chrono::milliseconds kHeaders = 1000ms;
constexpr std::chrono::milliseconds kKeepAlive = 500ms;
// For what must happen soon: only a failing test waits this long.
constexpr std::chrono::milliseconds kWait = 10s;

ConnectionGuard::Limits Short(int workers) {
  ConnectionGuard::Limits l;
  l.workers = workers;
  l.first_byte = kFirstByte;
  l.headers = kHeaders;
  l.keep_alive = kKeepAlive;
  return l;
}

TEST(ConnectionGuard, ServesAConnectionOnceItSendsAndNotBefore) {
  ConnectionGuard guard(Short(1));
  Pair p;
  std::promise<std::string> served;
  std::atomic<bool> started{false};
  guard.Admit(p.server, [&, fd = p.server] {
    started = true;
    served.set_value(ReadHeaders(fd));
    close(fd);
  });
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(started) << "a worker was given to a connection that sent nothing";
  ASSERT_EQ(send(p.client, "GET /\n\n", 7, 0), 7);
  auto f = served.get_future();
  ASSERT_EQ(f.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(f.get(), "GET /\n\n");
  EXPECT_EQ(guard.counts().closed_silent.load(), 0u);
}

TEST(ConnectionGuard, SilentConnectionsHoldNoWorkerAndAreClosed) {
  ConnectionGuard guard(Short(1));  // one worker only
  Pair silent[8];
  for (auto& p : silent) {
    guard.Admit(p.server, [fd = p.server] {
      ReadHeaders(fd);
      close(fd);
    });
  }
  // A live client behind them is served at once.
  Pair live;
  std::promise<void> served;
  guard.Admit(live.server, [&, fd = live.server] {
    ReadHeaders(fd);
    served.set_value();
    close(fd);
  });
  const auto start = Clock::now();
  ASSERT_EQ(send(live.client, "x\n\n", 3, 0), 3);
  ASSERT_EQ(served.get_future().wait_for(kWait), std::future_status::ready);
  // At once (milliseconds), not after the silent ones ahead of it are closed
  // at first_byte and free the worker.
  EXPECT_LT(Clock::now() - start, kFirstByte - 600ms);
  // The silent ones are closed after first_byte, not before (they were
  // admitted just before `start`), and soon after it.
  for (auto& p : silent) EXPECT_TRUE(ClosedWithin(p.client, kFirstByte + 3s));
  const auto waited = Clock::now() - start;
  EXPECT_GE(waited, kFirstByte - 200ms);
  EXPECT_LT(waited, kFirstByte + 3s);
  EXPECT_EQ(guard.counts().closed_silent.load(), 8u);
  EXPECT_EQ(guard.counts().admitted.load(), 9u);
}

TEST(ConnectionGuard, SlowHeadersAreCutAtTheDeadline) {
  ConnectionGuard guard(Short(1));
  Pair p;
  std::promise<std::string> got;
  guard.Admit(p.server, [&, fd = p.server] {
    got.set_value(ReadHeaders(fd));
    close(fd);
  });
  // A byte every 50 ms: each read is quick, the headers never end.
  const auto start = Clock::now();
  auto f = got.get_future();
  int sent = 0;
  while (f.wait_for(50ms) != std::future_status::ready && Clock::now() - start < kHeaders + 4s) {
    if (send(p.client, "a", 1, MSG_NOSIGNAL) == 1) ++sent;
  }
  ASSERT_EQ(f.wait_for(0s), std::future_status::ready) << "slow headers were never cut";
  // The deadline runs from the first byte, sent after `start`: the cut
  // cannot come sooner than `headers`; it comes within a tick or so after.
  const auto waited = Clock::now() - start;
  EXPECT_GE(waited, kHeaders - 50ms);
  EXPECT_LT(waited, kHeaders + 1500ms);
  EXPECT_GT(sent, 3);
  EXPECT_EQ(guard.counts().closed_slow_headers.load(), 1u);
}

TEST(ConnectionGuard, HandledRequestIsNotCutAndIdleAllowanceFollowsTheAnswer) {
  // The idle allowance after an answer is keep_alive + headers = 1500 ms,
  // counted from the answer. The client idles 900 ms: 400 ms longer than
  // keep_alive alone and 600 ms short of the allowance; the handler's 1500
  // ms plus the idle are far past an allowance counted from the request.
  ConnectionGuard::Limits limits = Short(1);
  limits.headers = 1000ms;
  limits.keep_alive = 500ms;
  constexpr auto kIdle = 900ms;
  ConnectionGuard guard(limits);
  Pair p;
  std::promise<std::string> second;
  guard.Admit(p.server, [&, fd = p.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    std::this_thread::sleep_for(limits.headers + 500ms);  // a long handler: past the headers deadline
    send(fd, "ok", 2, MSG_NOSIGNAL);
    ConnectionGuard::OnResponseWritten();
    second.set_value(ReadHeaders(fd));  // keep-alive: the next request
    close(fd);
  });
  ASSERT_EQ(send(p.client, "1\n\n", 3, 0), 3);
  char answer[2];
  ASSERT_EQ(recv(p.client, answer, 2, MSG_WAITALL), 2) << "the handled request was cut";
  // Idle (< keep_alive + headers, > keep_alive), then the next request.
  std::this_thread::sleep_for(kIdle);
  ASSERT_EQ(send(p.client, "2\n\n", 3, MSG_NOSIGNAL), 3) << "the idle connection was closed";
  auto f = second.get_future();
  ASSERT_EQ(f.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(f.get(), "2\n\n");
  EXPECT_EQ(guard.counts().closed_slow_headers.load(), 0u);
}

// requests_in_progress counts a request from its headers to its answer, and
// one whose connection ends before an answer is written (the worker gave up
// on it) is counted out when the connection finishes, or the gauge, and with
// it the batch splitting that needs it at 0 or 1, would stay off for good.
TEST(ConnectionGuard, RequestsInProgressCountsToTheAnswerOrTheConnectionsEnd) {
  ConnectionGuard guard(Short(2));
  auto in_progress = [&] { return guard.counts().requests_in_progress.load(); };
  Pair answered, abandoned;
  std::promise<void> answered_headers, abandoned_headers;
  std::promise<void> answer_now, abandon_now;
  std::promise<void> answered_done, abandoned_done;
  guard.Admit(answered.server, [&, fd = answered.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    answered_headers.set_value();
    answer_now.get_future().wait();
    send(fd, "ok", 2, MSG_NOSIGNAL);
    ConnectionGuard::OnResponseWritten();
    answered_done.set_value();
    ReadHeaders(fd);  // idle keep-alive until the client closes
    close(fd);
  });
  guard.Admit(abandoned.server, [&, fd = abandoned.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    abandoned_headers.set_value();
    abandon_now.get_future().wait();
    close(fd);  // no answer, no OnResponseWritten
    abandoned_done.set_value();
  });
  EXPECT_EQ(in_progress(), 0);
  ASSERT_EQ(send(answered.client, "1\n\n", 3, 0), 3);
  ASSERT_EQ(answered_headers.get_future().wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(in_progress(), 1);
  ASSERT_EQ(send(abandoned.client, "1\n\n", 3, 0), 3);
  ASSERT_EQ(abandoned_headers.get_future().wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(in_progress(), 2);

  answer_now.set_value();
  ASSERT_EQ(answered_done.get_future().wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(in_progress(), 1) << "an answered request still counted";

  abandon_now.set_value();
  ASSERT_EQ(abandoned_done.get_future().wait_for(kWait), std::future_status::ready);
  // Finish() runs on the worker right after `serve` returns.
  const auto deadline = Clock::now() + kWait;
  while (in_progress() != 0 && Clock::now() < deadline) std::this_thread::sleep_for(5ms);
  EXPECT_EQ(in_progress(), 0) << "a request whose connection ended without an answer still counted";
}

TEST(ConnectionGuard, ShutdownClosesWaitingAndIdleAndFinishesInFlight) {
  ConnectionGuard::Limits limits = Short(4);
  limits.first_byte = limits.headers = limits.keep_alive = 60s;  // only the stop closes anything
  auto guard = std::make_unique<ConnectionGuard>(limits);
  Pair waiting, idle, busy;
  guard->Admit(waiting.server, [fd = waiting.server] {
    ReadHeaders(fd);
    close(fd);
  });
  std::promise<void> idle_ready, busy_started;
  guard->Admit(idle.server, [&, fd = idle.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnResponseWritten();
    idle_ready.set_value();
    ReadHeaders(fd);  // the keep-alive wait
    close(fd);
  });
  std::atomic<bool> busy_finished{false};
  guard->Admit(busy.server, [&, fd = busy.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    busy_started.set_value();
    std::this_thread::sleep_for(300ms);
    send(fd, "done", 4, MSG_NOSIGNAL);
    busy_finished = true;
    close(fd);
  });
  ASSERT_EQ(send(idle.client, "i\n\n", 3, 0), 3);
  ASSERT_EQ(send(busy.client, "b\n\n", 3, 0), 3);
  ASSERT_EQ(idle_ready.get_future().wait_for(kWait), std::future_status::ready);
  ASSERT_EQ(busy_started.get_future().wait_for(kWait), std::future_status::ready);

  const auto start = Clock::now();
  guard->Shutdown();
  EXPECT_LT(Clock::now() - start, 10s) << "Shutdown waited for a timeout (60 s)";
  EXPECT_TRUE(busy_finished) << "Shutdown returned before the request in flight finished";
  char answer[4];
  EXPECT_EQ(recv(busy.client, answer, 4, MSG_WAITALL), 4);
  EXPECT_TRUE(ClosedWithin(waiting.client, 5s));
  EXPECT_TRUE(ClosedWithin(idle.client, 5s));
  EXPECT_EQ(guard->counts().closed_at_stop.load(), 2u);
  guard->Shutdown();  // a second call is harmless
}

TEST(ConnectionGuard, ShutdownFromTwoThreadsAtOnceWaitsForTheRequestInFlight) {
  // A signal handler's thread and a destructor may both stop the server:
  // before, both joined the same threads (std::terminate or a hang).
  auto guard = std::make_unique<ConnectionGuard>(Short(2));
  Pair busy;
  std::promise<void> started;
  std::atomic<bool> finished{false};
  guard->Admit(busy.server, [&, fd = busy.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    started.set_value();
    std::this_thread::sleep_for(300ms);
    finished = true;
    close(fd);
  });
  ASSERT_EQ(send(busy.client, "b\n\n", 3, 0), 3);
  ASSERT_EQ(started.get_future().wait_for(kWait), std::future_status::ready);
  std::atomic<int> returned_before_finished{0};
  auto stop = [&] {
    guard->Shutdown();
    if (!finished) returned_before_finished.fetch_add(1);
  };
  std::thread first(stop), second(stop);
  first.join();
  second.join();
  EXPECT_TRUE(finished);
  EXPECT_EQ(returned_before_finished.load(), 0) << "a Shutdown returned with the request still in flight";
}

TEST(ConnectionGuard, TimeQueuedForABusyWorkerIsNotTheClients) {
  ConnectionGuard guard(Short(1));
  Pair busy, queued;
  guard.Admit(busy.server, [fd = busy.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    std::this_thread::sleep_for(kHeaders + 600ms);  // the only worker, well past the headers deadline
    send(fd, "1", 1, MSG_NOSIGNAL);
    close(fd);
  });
  std::promise<std::string> got;
  guard.Admit(queued.server, [&, fd = queued.server] {
    got.set_value(ReadHeaders(fd));
    send(fd, "2", 1, MSG_NOSIGNAL);
    close(fd);
  });
  ASSERT_EQ(send(busy.client, "b\n\n", 3, 0), 3);
  std::this_thread::sleep_for(50ms);
  // All but the last byte at once, then queued ~1550 ms (past `headers`);
  // the last byte 300 ms after the worker is free, well within `headers` of
  // that. Had the queued time counted, the connection would be cut on the
  // watchdog's first tick after the worker took it, before that byte.
  ASSERT_EQ(send(queued.client, "q\n", 2, 0), 2);
  char first = 0;
  ASSERT_EQ(recv(busy.client, &first, 1, MSG_WAITALL), 1);  // the busy worker's answer: it is free
  EXPECT_EQ(first, '1');
  std::this_thread::sleep_for(300ms);
  ASSERT_EQ(send(queued.client, "\n", 1, MSG_NOSIGNAL), 1) << "the queued connection was closed";
  auto f = got.get_future();
  ASSERT_EQ(f.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(f.get(), "q\n\n");
  char c = 0;
  EXPECT_EQ(recv(queued.client, &c, 1, MSG_WAITALL), 1);
  EXPECT_EQ(c, '2');
  EXPECT_EQ(guard.counts().closed_slow_headers.load(), 0u);
}

// Reads a body of `length` bytes as the HTTP layer does, reporting progress.
bool ReadBody(int fd, size_t length) {
  ConnectionGuard::OnBodyProgress(0);
  size_t received = 0;
  char buf[65536];
  while (received < length) {
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return false;
    received += size_t(n);
    ConnectionGuard::OnBodyProgress(received);
  }
  ConnectionGuard::OnBodyDone();
  return true;
}

// Admits two connections whose workers read the headers and then run their
// transfer (a body read or an answer written) on the socket; the fast one
// first spends 600 ms handling, which is the server's time, not the client's.
void AdmitSlowAndFast(ConnectionGuard& guard, Pair& slow, Pair& fast, std::promise<bool>& slow_done,
                      std::promise<bool>& fast_done, std::function<bool(int)> slow_transfer,
                      std::function<bool(int)> fast_transfer) {
  guard.Admit(slow.server, [&slow_done, slow_transfer, fd = slow.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    slow_done.set_value(slow_transfer(fd));
    close(fd);
  });
  guard.Admit(fast.server, [&fast_done, fast_transfer, fd = fast.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    std::this_thread::sleep_for(600ms);
    fast_done.set_value(fast_transfer(fd));
    close(fd);
  });
}

TEST(ConnectionGuard, SlowBodyIsCutFastBodyIsNot) {
  ConnectionGuard::Limits limits = Short(2);
  limits.min_body_rate = 1000;  // bytes/s, after the grace of `headers`
  ConnectionGuard guard(limits);
  Pair slow, fast;
  std::promise<bool> slow_done, fast_done;
  constexpr size_t kFastBody = 1 << 20;
  AdmitSlowAndFast(guard, slow, fast, slow_done, fast_done, [](int fd) { return ReadBody(fd, 1000); },
                   [](int fd) { return ReadBody(fd, kFastBody); });
  ASSERT_EQ(send(fast.client, "f\n\n", 3, 0), 3);
  std::thread fast_sender([&] {
    const std::string body(kFastBody, 'x');  // 1 MiB at socket speed: far above 1000 B/s
    size_t sent = 0;
    while (sent < body.size()) {
      const ssize_t n = send(fast.client, body.data() + sent, body.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) break;
      sent += size_t(n);
    }
  });
  ASSERT_EQ(send(slow.client, "s\n\n", 3, 0), 3);
  const auto start = Clock::now();
  auto f = slow_done.get_future();
  while (f.wait_for(50ms) != std::future_status::ready && Clock::now() - start < kHeaders + 4s) {
    send(slow.client, "b", 1, MSG_NOSIGNAL);  // 20 bytes/s
  }
  ASSERT_EQ(f.wait_for(0s), std::future_status::ready) << "the slow body was never cut";
  EXPECT_FALSE(f.get());
  // Its deadline: grace + received / rate, about headers + 25 ms here.
  EXPECT_LT(Clock::now() - start, kHeaders + 1500ms);
  fast_sender.join();
  auto g = fast_done.get_future();
  ASSERT_EQ(g.wait_for(kWait), std::future_status::ready);
  EXPECT_TRUE(g.get()) << "a fast body was cut";
  EXPECT_EQ(guard.counts().closed_slow_body.load(), 1u);
  EXPECT_EQ(guard.counts().closed_slow_headers.load(), 0u);
}

// Writes `length` bytes as httplib writes an answer, after telling the guard.
bool WriteAnswer(int fd, size_t length) {
  ConnectionGuard::OnAnswerReady(length);
  const std::string answer(length, 'a');
  size_t sent = 0;
  while (sent < length) {
    const ssize_t n = send(fd, answer.data() + sent, length - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += size_t(n);
  }
  ConnectionGuard::OnResponseWritten();
  return true;
}

// Reads `length` bytes, `step` at a time with `pause` between (0: at once);
// returns how many arrived before end-of-file.
size_t ReadAnswer(int fd, size_t length, size_t step, std::chrono::milliseconds pause) {
  std::string buf(step, '\0');
  size_t got = 0;
  while (got < length) {
    const ssize_t n = recv(fd, buf.data(), std::min(step, length - got), 0);
    if (n <= 0) break;
    got += size_t(n);
    if (pause > 0ms) std::this_thread::sleep_for(pause);
  }
  return got;
}

TEST(ConnectionGuard, SlowReaderOfTheAnswerIsCutFastReaderIsNot) {
  // The write timeout bounds one stall only: a client taking 4 KB every
  // 20 ms never stalls a write that long, yet would hold the worker for
  // minutes. 1 MiB at 1 MiB/s after the grace of `headers`: 2 s allowed; the
  // slow reader (~200 KB/s) would need 5 s for it all.
  ConnectionGuard::Limits limits = Short(2);
  limits.min_answer_rate = 1 << 20;
  ConnectionGuard guard(limits);
  constexpr size_t kAnswer = 1 << 20;
  const auto allowed = kHeaders + 1s;
  Pair slow, fast;
  for (int fd : {slow.server, fast.server, slow.client, fast.client}) {
    const int small = 16 * 1024;  // so the socket buffers cannot take the answer at once
    setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  }
  std::promise<bool> slow_done, fast_done;
  const auto write_answer = [](int fd) { return WriteAnswer(fd, kAnswer); };
  AdmitSlowAndFast(guard, slow, fast, slow_done, fast_done, write_answer, write_answer);
  ASSERT_EQ(send(fast.client, "f\n\n", 3, 0), 3);
  ASSERT_EQ(send(slow.client, "s\n\n", 3, 0), 3);
  const auto start = Clock::now();
  auto fast_read = std::async(std::launch::async, [&] { return ReadAnswer(fast.client, kAnswer, 65536, 0ms); });
  const size_t slow_got = ReadAnswer(slow.client, kAnswer, 4096, 20ms);  // ~200 KB/s: 5 s for it all
  const auto slow_took = Clock::now() - start;
  auto f = slow_done.get_future();
  ASSERT_EQ(f.wait_for(kWait), std::future_status::ready);
  EXPECT_FALSE(f.get()) << "the slow reader's answer was written whole";
  EXPECT_LT(slow_got, kAnswer);
  EXPECT_GT(slow_took, allowed - 400ms);  // not before its allowance
  EXPECT_LT(slow_took, allowed + 2500ms);  // and soon after it (then the socket buffers drain)
  EXPECT_EQ(fast_read.get(), kAnswer) << "a fast reader was cut";
  auto g = fast_done.get_future();
  ASSERT_EQ(g.wait_for(kWait), std::future_status::ready);
  EXPECT_TRUE(g.get());
  EXPECT_EQ(guard.counts().closed_slow_answer.load(), 1u);
  EXPECT_EQ(guard.counts().closed_slow_headers.load(), 0u);
}

TEST(ConnectionGuard, ShutdownStillCutsASlowBody) {
  // Requests in flight finish at a stop, but within their deadlines: a body
  // trickling in must not hold Shutdown back for as long as the client likes.
  ConnectionGuard::Limits limits = Short(2);
  limits.min_body_rate = 1000;  // bytes/s, after the grace of `headers`
  auto guard = std::make_unique<ConnectionGuard>(limits);
  Pair slow;
  std::promise<void> body_started;
  guard->Admit(slow.server, [&, fd = slow.server] {
    ReadHeaders(fd);
    ConnectionGuard::OnRequestHeaders();
    body_started.set_value();
    ReadBody(fd, 1 << 20);
    close(fd);
  });
  ASSERT_EQ(send(slow.client, "s\n\n", 3, 0), 3);
  ASSERT_EQ(body_started.get_future().wait_for(kWait), std::future_status::ready);
  std::atomic<bool> stop_sending{false};
  // For 7 s at most (past the bound below), so a failing guard fails this
  // test rather than hangs it.
  std::thread trickle([&] {
    const auto begin = Clock::now();
    while (!stop_sending && Clock::now() - begin < kHeaders + 6s && send(slow.client, "b", 1, MSG_NOSIGNAL) == 1) {
      std::this_thread::sleep_for(50ms);
    }
    ::shutdown(slow.client, SHUT_WR);
  });
  const auto start = Clock::now();
  guard->Shutdown();
  const auto took = Clock::now() - start;
  stop_sending = true;
  trickle.join();
  // The body's deadline is about headers + 25 ms from its start.
  EXPECT_LT(took, kHeaders + 2500ms) << "Shutdown waited on a body arriving at 20 bytes/s";
  EXPECT_EQ(guard->counts().closed_slow_body.load(), 1u);
}

TEST(ConnectionGuard, UnknownSocketIsServedUnguarded) {
  ConnectionGuard guard(Short(1));
  std::promise<void> ran;
  guard.Admit(-1, [&] { ran.set_value(); });
  EXPECT_EQ(ran.get_future().wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(guard.counts().admitted.load(), 0u);
}

TEST(ConnectionGuard, ManyConnectionsAllServed) {
  ConnectionGuard guard(Short(3));
  constexpr int kConnections = 200;
  std::atomic<int> served{0};
  std::vector<Pair> pairs(kConnections);
  for (auto& p : pairs) {
    guard.Admit(p.server, [&, fd = p.server] {
      if (ReadHeaders(fd) == "q\n\n") send(fd, "a", 1, MSG_NOSIGNAL);
      served.fetch_add(1);
      close(fd);
    });
  }
  for (auto& p : pairs) ASSERT_EQ(send(p.client, "q\n\n", 3, 0), 3);
  for (auto& p : pairs) {
    char c = 0;
    ASSERT_EQ(recv(p.client, &c, 1, MSG_WAITALL), 1);
    EXPECT_EQ(c, 'a');
  }
  guard.Shutdown();  // joins the workers: every serve has returned
  EXPECT_EQ(served.load(), kConnections);
}

}  // namespace
}  // namespace terrain::api
