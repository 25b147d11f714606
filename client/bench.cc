// terrain-client bench: a closed-loop load generator that knows the API.
//
// N keep-alive connections, each with one request in flight, send for --duration seconds (or
// until --requests are done) a mix of single-point GETs (/height?x=..&z=..) and, with
// --batch-ratio R (1 when only --points is given), batch POSTs of --points K points (/heights,
// binary or JSON). The epoll engine (the default for http://) drives the connections from a few
// threads, non-blocking, as wrk does; the httplib engine (https://) runs one thread and one
// keep-alive httplib::Client a connection. The points are random and inside the terrain's bounds
// (GET /v1/terrains/{name}); every request text is made before the clock starts, so the client's
// own cost is the HTTP exchange. Latencies go into a log-linear histogram (relative error
// < 0.4 %), errors are counted by status.
#include <httplib.h>

#include <nlohmann/json.hpp>

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <map>
#include <random>
#include <thread>

#include "cli.h"

namespace tc {

namespace {

using Clock = std::chrono::steady_clock;

// Log-linear histogram of nanoseconds: exact below 512, then 256 sub-buckets per power of two.
class Histogram {
 public:
  static constexpr int kSubBits = 8;
  static constexpr uint64_t kSub = 1u << kSubBits;
  Histogram() : counts_(2 * kSub + (64 - kSubBits) * kSub, 0) {}

  void Add(uint64_t ns) {
    ++counts_[Index(ns)];
    ++count_;
    sum_ += ns;
    max_ = std::max(max_, ns);
  }
  void Merge(const Histogram& o) {
    for (size_t i = 0; i < counts_.size(); ++i) counts_[i] += o.counts_[i];
    count_ += o.count_;
    sum_ += o.sum_;
    max_ = std::max(max_, o.max_);
  }
  uint64_t count() const { return count_; }
  uint64_t max() const { return max_; }
  double mean() const { return count_ ? double(sum_) / double(count_) : NAN; }
  // The smallest recorded value v such that at least p % of the values are <= v (bucket upper end).
  uint64_t Percentile(double p) const {
    if (!count_) return 0;
    uint64_t rank = uint64_t(std::ceil(p / 100.0 * double(count_)));
    rank = std::clamp<uint64_t>(rank, 1, count_);
    uint64_t seen = 0;
    for (size_t i = 0; i < counts_.size(); ++i) {
      seen += counts_[i];
      if (seen >= rank) return std::min(UpperEnd(i), max_);
    }
    return max_;
  }

 private:
  static size_t Index(uint64_t v) {
    if (v < 2 * kSub) return size_t(v);
    const int msb = 63 - std::countl_zero(v);
    const int shift = msb - kSubBits;  // >= 1
    return size_t(2 * kSub + uint64_t(shift - 1) * kSub + ((v >> shift) - kSub));
  }
  static uint64_t UpperEnd(size_t i) {
    if (i < 2 * kSub) return i;
    const uint64_t k = i - 2 * kSub;
    const int shift = int(k / kSub) + 1;
    const uint64_t low = (kSub + k % kSub) << shift;
    return low + (uint64_t(1) << shift) - 1;
  }
  std::vector<uint64_t> counts_;
  uint64_t count_ = 0, sum_ = 0, max_ = 0;
};

struct alignas(64) Live {
  std::atomic<uint64_t> requests{0}, errors{0};
};

struct Worker {
  Histogram single, batch;
  uint64_t single_ok = 0, batch_ok = 0, points = 0;
  std::map<std::string, uint64_t> errors;       // "404", "connection", ...
  std::map<std::string, std::string> examples;  // first message of each
};

struct Range {
  double lo, hi;
};

// Random in-bounds decimals: integers in [ceil(lo*10^d)+1, floor(hi*10^d)-1] printed with d
// decimals, so the text, read back, is inside the bounds.
class DecimalSampler {
 public:
  DecimalSampler(Range r) {
    for (decimals_ = 3; decimals_ < 12; ++decimals_) {
      scale_ = std::pow(10.0, decimals_);
      lo_ = int64_t(std::ceil(r.lo * scale_)) + 1;
      hi_ = int64_t(std::floor(r.hi * scale_)) - 1;
      if (hi_ - lo_ >= 10000) break;
    }
    if (hi_ < lo_) hi_ = lo_;
  }
  template <class Rng>
  void Append(std::string& out, Rng& rng, double* value) const {
    const int64_t k = std::uniform_int_distribution<int64_t>(lo_, hi_)(rng);
    char buf[48];
    const int64_t a = k < 0 ? -k : k;
    const int64_t p = int64_t(scale_);
    const int n = std::snprintf(buf, sizeof buf, "%s%lld.%0*lld", k < 0 ? "-" : "", (long long)(a / p), decimals_,
                                (long long)(a % p));
    out.append(buf, size_t(n));
    if (value) *value = double(k) / scale_;
  }

 private:
  int decimals_ = 3;
  double scale_ = 1000;
  int64_t lo_ = 0, hi_ = 0;
};

Range Bounds(const nlohmann::json& meta, const char* lo, const char* hi, const nlohmann::json& b) {
  if (!b.contains(lo) || !b.contains(hi) || !b[lo].is_number() || !b[hi].is_number()) {
    throw Failure("the terrain's metadata has no bounds." + std::string(lo) + "/" + hi + ": " + meta.dump().substr(0, 200));
  }
  return {b[lo].get<double>(), b[hi].get<double>()};
}

std::string Thousands(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  std::string s = buf, out;
  const size_t start = s[0] == '-' ? 1 : 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i > start && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

nlohmann::json LatencyJson(const Histogram& h) {
  nlohmann::json j;
  auto ms = [](uint64_t ns) { return double(ns) / 1e6; };
  j["p50"] = ms(h.Percentile(50));
  j["p90"] = ms(h.Percentile(90));
  j["p99"] = ms(h.Percentile(99));
  j["p99.9"] = ms(h.Percentile(99.9));
  j["max"] = ms(h.max());
  j["mean"] = h.count() ? h.mean() / 1e6 : 0.0;
  return j;
}

std::string LatencyRow(const char* label, const Histogram& h) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-10s %10.3f %10.3f %10.3f %10.3f %10.3f %10.3f\n", label, h.Percentile(50) / 1e6,
                h.Percentile(90) / 1e6, h.Percentile(99) / 1e6, h.Percentile(99.9) / 1e6, h.max() / 1e6,
                h.count() ? h.mean() / 1e6 : 0.0);
  return buf;
}


// ---- the epoll engine: few threads, many non-blocking keep-alive connections each (as wrk) ----

struct EngineSpec {
  bool by_count = false;
  uint64_t total = 0;
  double batch_ratio = 0;
  size_t points = 0;
  bool binary = false;
  std::string url;
  sockaddr_storage addr{};
  socklen_t addr_len = 0;
  std::atomic<bool>* stop = nullptr;
  std::atomic<uint64_t>* issued = nullptr;
  const std::vector<std::string>* batch_requests = nullptr;  // whole requests (head + body)
};

struct Conn {
  enum State { kIdle, kConnecting, kWriting, kReading, kRetry, kDone } state = kIdle;
  int fd = -1;
  uint32_t events = 0;
  const std::string* req = nullptr;
  size_t sent = 0;
  bool batch = false;
  Clock::time_point t0, retry_at;
  std::string buf;
  size_t header_end = std::string::npos;
  size_t content_length = 0;
  int status = 0;
  bool close_after = false;
};

class EngineThread {
 public:
  EngineThread(const EngineSpec& spec, int connections, std::vector<std::string> gets, uint64_t seed, Worker& w,
               Live& l)
      : spec_(spec), gets_(std::move(gets)), rng_(seed), w_(w), l_(l), conns_(size_t(connections)) {
    next_get_ = size_t(seed % 4096);
    next_batch_ = size_t(seed);
  }

  void Run() {
    ep_ = epoll_create1(EPOLL_CLOEXEC);
    if (ep_ < 0) throw Failure(std::string("epoll_create1: ") + std::strerror(errno));
    for (size_t i = 0; i < conns_.size(); ++i) Connect(i);
    epoll_event evs[256];
    for (;;) {
      if (!spec_.by_count && spec_.stop->load(std::memory_order_relaxed)) break;
      if (spec_.by_count && done_ == conns_.size()) break;
      const int k = epoll_wait(ep_, evs, 256, 10);
      for (int e = 0; e < k; ++e) {
        const size_t i = evs[e].data.u32;
        Conn& c = conns_[i];
        switch (c.state) {
          case Conn::kConnecting: {
            int err = 0;
            socklen_t len = sizeof err;
            getsockopt(c.fd, SOL_SOCKET, SO_ERROR, &err, &len);
            if (err) ConnectFailed(i);
            else StartRequest(i);
            break;
          }
          case Conn::kWriting: Write(i); break;
          case Conn::kReading: Read(i); break;
          default: break;
        }
      }
      const auto now = Clock::now();
      for (size_t i = 0; i < conns_.size(); ++i)
        if (conns_[i].state == Conn::kRetry && now >= conns_[i].retry_at) Connect(i);
    }
    for (auto& c : conns_)
      if (c.fd >= 0) close(c.fd);
    close(ep_);
  }

 private:
  void SetEvents(size_t i, uint32_t ev) {
    Conn& c = conns_[i];
    if (c.events == ev) return;
    epoll_event e{};
    e.events = ev;
    e.data.u32 = uint32_t(i);
    epoll_ctl(ep_, c.events ? EPOLL_CTL_MOD : EPOLL_CTL_ADD, c.fd, &e);
    c.events = ev;
  }

  void CloseConn(Conn& c) {
    if (c.fd >= 0) close(c.fd);  // also leaves the epoll set
    c.fd = -1;
    c.events = 0;
  }

  bool TakeToken(size_t i) {
    if (!spec_.by_count) return true;
    if (spec_.issued->fetch_add(1, std::memory_order_relaxed) < spec_.total) return true;
    CloseConn(conns_[i]);
    conns_[i].state = Conn::kDone;
    ++done_;
    return false;
  }

  void Connect(size_t i) {
    Conn& c = conns_[i];
    CloseConn(c);
    c.fd = socket(spec_.addr.ss_family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (c.fd < 0) throw Failure(std::string("socket: ") + std::strerror(errno));
    const int one = 1;
    setsockopt(c.fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    c.t0 = Clock::now();
    const int r = connect(c.fd, reinterpret_cast<const sockaddr*>(&spec_.addr), spec_.addr_len);
    if (r == 0) {
      StartRequest(i);
    } else if (errno == EINPROGRESS) {
      c.state = Conn::kConnecting;
      SetEvents(i, EPOLLOUT);
    } else {
      ConnectFailed(i);
    }
  }

  void ConnectFailed(size_t i) {
    Conn& c = conns_[i];
    c.batch = false;
    // A failed connection counts as one failed request (and takes a token of --requests).
    if (spec_.by_count && spec_.issued->fetch_add(1, std::memory_order_relaxed) >= spec_.total) {
      CloseConn(c);
      c.state = Conn::kDone;
      ++done_;
      return;
    }
    Record(c, "connection", TransportError(int(httplib::Error::Connection), spec_.url));
    CloseConn(c);
    c.state = Conn::kRetry;
    c.retry_at = Clock::now() + std::chrono::milliseconds(100);
  }

  void StartRequest(size_t i) {
    if (!TakeToken(i)) return;
    Conn& c = conns_[i];
    c.batch = spec_.batch_ratio >= 1 || (spec_.batch_ratio > 0 && coin_(rng_) < spec_.batch_ratio);
    c.req = c.batch ? &(*spec_.batch_requests)[next_batch_++ % spec_.batch_requests->size()]
                    : &gets_[next_get_++ % gets_.size()];
    c.sent = 0;
    c.buf.clear();
    c.header_end = std::string::npos;
    c.content_length = 0;
    c.status = 0;
    c.close_after = false;
    c.state = Conn::kWriting;
    c.t0 = Clock::now();
    Write(i);
  }

  void Write(size_t i) {
    Conn& c = conns_[i];
    while (c.sent < c.req->size()) {
      const ssize_t n = send(c.fd, c.req->data() + c.sent, c.req->size() - c.sent, MSG_NOSIGNAL);
      if (n > 0) {
        c.sent += size_t(n);
      } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        SetEvents(i, EPOLLOUT);
        return;
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        TransportFailed(i, "write", TransportError(int(httplib::Error::Write), spec_.url));
        return;
      }
    }
    c.state = Conn::kReading;
    SetEvents(i, EPOLLIN);
  }

  void Read(size_t i) {
    Conn& c = conns_[i];
    char tmp[65536];
    for (;;) {
      const ssize_t n = recv(c.fd, tmp, sizeof tmp, 0);
      if (n > 0) {
        const size_t old = c.buf.size();
        c.buf.append(tmp, size_t(n));
        if (c.header_end == std::string::npos && !ParseHead(c, old)) {
          TransportFailed(i, "bad_answer", "the server's answer is not HTTP/1.1 with a Content-Length");
          return;
        }
        if (c.header_end != std::string::npos && c.buf.size() >= c.header_end + c.content_length) {
          Complete(i);
          return;
        }
      } else if (n == 0) {
        TransportFailed(i, "read", TransportError(int(httplib::Error::Read), spec_.url));
        return;
      } else if (errno == EAGAIN || errno == EWOULDBLOCK) {
        return;
      } else if (errno != EINTR) {
        TransportFailed(i, "read", TransportError(int(httplib::Error::Read), spec_.url));
        return;
      }
    }
  }

  // Finds the end of the head; parses the status, Content-Length and Connection. False: not HTTP.
  static bool ParseHead(Conn& c, size_t old) {
    const size_t from = old >= 3 ? old - 3 : 0;
    const size_t end = c.buf.find("\r\n\r\n", from);
    if (end == std::string::npos) return c.buf.size() < 65536;
    if (c.buf.compare(0, 5, "HTTP/") != 0) return false;
    const size_t sp = c.buf.find(' ');
    if (sp == std::string::npos || sp > end) return false;
    c.status = std::atoi(c.buf.c_str() + sp + 1);
    bool have_length = false;
    size_t pos = c.buf.find("\r\n") + 2;
    while (pos < end) {
      const size_t eol = c.buf.find("\r\n", pos);
      const std::string_view line(c.buf.data() + pos, eol - pos);
      const size_t colon = line.find(':');
      if (colon != std::string_view::npos) {
        std::string name(line.substr(0, colon));
        for (char& ch : name) ch = char(std::tolower((unsigned char)ch));
        std::string_view value = line.substr(colon + 1);
        while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
        if (name == "content-length") {
          c.content_length = size_t(std::strtoull(std::string(value).c_str(), nullptr, 10));
          have_length = true;
        } else if (name == "connection" && (value.find("close") != std::string_view::npos)) {
          c.close_after = true;
        } else if (name == "transfer-encoding") {
          return false;
        }
      }
      pos = eol + 2;
    }
    c.header_end = end + 4;
    if (!have_length) c.content_length = 0;
    return true;
  }

  void Record(Conn& c, const std::string& key, const std::string& example) {
    const uint64_t ns = uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - c.t0).count());
    (c.batch ? w_.batch : w_.single).Add(ns);
    if (key.empty()) {
      if (c.batch) ++w_.batch_ok, w_.points += spec_.points;
      else ++w_.single_ok, ++w_.points;
    } else {
      if (w_.errors[key]++ == 0) w_.examples[key] = example;
      l_.errors.fetch_add(1, std::memory_order_relaxed);
    }
    l_.requests.fetch_add(1, std::memory_order_relaxed);
  }

  void TransportFailed(size_t i, const char* key, const std::string& example) {
    Conn& c = conns_[i];
    if (!(!spec_.by_count && spec_.stop->load(std::memory_order_relaxed))) Record(c, key, example);
    Connect(i);
  }

  void Complete(size_t i) {
    Conn& c = conns_[i];
    if (!spec_.by_count && spec_.stop->load(std::memory_order_relaxed)) return;  // outside the window
    const size_t body_size = c.buf.size() - c.header_end;
    if (c.status == 200 && !(c.batch && spec_.binary && body_size != spec_.points * 8)) {
      Record(c, "", "");
    } else if (c.status == 200) {
      Record(c, "bad_answer", "binary answer of " + std::to_string(body_size) + " bytes for " +
                                  std::to_string(spec_.points) + " points");
    } else {
      const std::string key = std::to_string(c.status);
      std::string example;
      if (!w_.errors.count(key)) example = DescribeError(Response{c.status, c.buf.substr(c.header_end), ""}, spec_.url);
      Record(c, key, example);
    }
    if (c.close_after) Connect(i);
    else StartRequest(i);
  }

  const EngineSpec& spec_;
  std::vector<std::string> gets_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> coin_{0, 1};
  Worker& w_;
  Live& l_;
  std::vector<Conn> conns_;
  size_t next_get_ = 0, next_batch_ = 0, done_ = 0;
  int ep_ = -1;
};

}  // namespace

int RunBench(const Options& o) {
  if (!o.args.empty()) throw UsageError("bench takes no arguments, only options");
  if (o.connections <= 0) throw UsageError("--connections must be > 0");
  if (o.points == 0) throw UsageError("--points must be > 0");
  if (!(o.batch_ratio >= 0 && o.batch_ratio <= 1)) throw UsageError("--batch-ratio must be between 0 and 1");
  if (o.batch_format != "binary" && o.batch_format != "json") throw UsageError("--batch-format is binary or json");
  if (o.duration_s < 0) throw UsageError("--duration must be > 0");
  const double duration = o.duration_s > 0 ? o.duration_s : (o.requests ? 0 : 10);
  const bool by_count = o.requests > 0 && o.duration_s <= 0;

  // The terrain and its bounds.
  auto meta_conn = std::make_unique<Http>(o);
  Http& meta_http = *meta_conn;
  const std::string terrain = ResolveTerrain(meta_http, o);
  Response mr = meta_http.Get(TerrainPath(terrain));
  Expect200(mr, meta_http.url());
  const std::string server_url = meta_http.url(), scheme = meta_http.scheme(), host = meta_http.host();
  const int port = meta_http.port();
  const std::string prefix = meta_http.prefix();
  // Close it: an idle keep-alive connection holds a server worker (--threads) until it times out.
  meta_conn.reset();
  const std::string engine = o.engine.empty() ? (scheme == "http" ? "epoll" : "httplib") : o.engine;
  if (engine != "epoll" && engine != "httplib") throw UsageError("--engine is epoll or httplib");
  if (engine == "epoll" && scheme != "http") throw UsageError("--engine epoll takes http:// servers only");
  const auto meta = nlohmann::json::parse(mr.body, nullptr, false);
  if (meta.is_discarded() || !meta.is_object()) throw Failure("the terrain's metadata is not JSON");
  Range rx, rz;
  if (o.lat_lon) {
    if (!meta.contains("geo") || !meta["geo"].contains("bounds")) {
      throw Failure("terrain \"" + terrain + "\" is not geo-referenced; run bench without --lat-lon");
    }
    const auto& b = meta["geo"]["bounds"];
    rx = Bounds(meta, "min_lat", "max_lat", b);
    rz = Bounds(meta, "min_lon", "max_lon", b);
  } else {
    if (!meta.contains("bounds")) throw Failure("the terrain's metadata has no bounds");
    const auto& b = meta["bounds"];
    rx = Bounds(meta, "min_x", "max_x", b);
    rz = Bounds(meta, "min_z", "max_z", b);
  }
  const DecimalSampler sx(rx), sz(rz);

  // Requests made before the clock starts: 4096 GET targets a connection, a pool of batch bodies.
  const std::string base = prefix + TerrainPath(terrain);
  const std::string heights_path = base + "/heights";
  const bool binary = o.batch_format == "binary" && !o.lat_lon;
  const std::string content_type = binary ? "application/octet-stream" : "application/json";
  static_assert(std::endian::native == std::endian::little, "the binary protocol is little-endian");
  std::vector<std::string> bodies;
  if (o.batch_ratio > 0) {
    const size_t pool = std::clamp<size_t>(size_t(4'000'000 / o.points), 1, 64);
    std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 17);
    for (size_t b = 0; b < pool; ++b) {
      std::string body, tx, tz;
      if (binary) {
        body.resize(o.points * 16);
        for (size_t i = 0; i < o.points; ++i) {
          double xz[2];
          tx.clear();
          sx.Append(tx, rng, &xz[0]);
          sz.Append(tx, rng, &xz[1]);
          std::memcpy(body.data() + 16 * i, xz, 16);
        }
      } else {
        body = "{\"points\":[";
        for (size_t i = 0; i < o.points; ++i) {
          if (i) body += ',';
          if (o.lat_lon) {
            body += "{\"lat\":";
            sx.Append(body, rng, nullptr);
            body += ",\"lon\":";
            sz.Append(body, rng, nullptr);
            body += '}';
          } else {
            body += '[';
            sx.Append(body, rng, nullptr);
            body += ',';
            sz.Append(body, rng, nullptr);
            body += ']';
          }
        }
        body += "]}";
      }
      bodies.push_back(std::move(body));
    }
  }

  const int n = o.connections;
  const int nthreads = engine == "httplib" ? n
                       : std::clamp(o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency())), 1, n);
  std::vector<Worker> workers(static_cast<size_t>(nthreads));
  std::vector<Live> live(static_cast<size_t>(nthreads));
  std::atomic<bool> stop{false}, go{false};
  std::atomic<int> ready{0};
  std::atomic<uint64_t> issued{0};
  std::vector<std::thread> threads;
  std::atomic<bool> setup_failed{false};
  auto make_targets = [&](std::mt19937_64& rng) {
    std::vector<std::string> targets;
    if (o.batch_ratio < 1) {
      targets.reserve(4096);
      for (int i = 0; i < 4096; ++i) {
        std::string p = base + (o.lat_lon ? "/height?lat=" : "/height?x=");
        sx.Append(p, rng, nullptr);
        p += o.lat_lon ? "&lon=" : "&z=";
        sz.Append(p, rng, nullptr);
        targets.push_back(std::move(p));
      }
    }
    return targets;
  };

  EngineSpec spec;
  std::vector<std::string> batch_requests;
  if (engine == "epoll") {
    addrinfo hints{}, *res = nullptr;
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    const int gai = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res);
    if (gai != 0 || !res) throw Failure("cannot resolve " + host + ": " + gai_strerror(gai));
    std::memcpy(&spec.addr, res->ai_addr, res->ai_addrlen);
    spec.addr_len = socklen_t(res->ai_addrlen);
    freeaddrinfo(res);
    const std::string host_header = "Host: " + (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
                                    std::to_string(port) + "\r\nAccept-Encoding: identity\r\n";
    for (const auto& b : bodies) {
      std::string r = "POST " + heights_path + " HTTP/1.1\r\n" + host_header + "Content-Type: " + content_type +
                      "\r\nContent-Length: " + std::to_string(b.size()) + "\r\n\r\n";
      r += b;
      batch_requests.push_back(std::move(r));
    }
    bodies.clear();
    spec.by_count = by_count;
    spec.total = o.requests;
    spec.batch_ratio = o.batch_ratio;
    spec.points = o.points;
    spec.binary = binary;
    spec.url = server_url;
    spec.stop = &stop;
    spec.issued = &issued;
    spec.batch_requests = &batch_requests;
    for (int t = 0; t < nthreads; ++t) {
      const int conns = n / nthreads + (t < n % nthreads ? 1 : 0);
      threads.emplace_back([&, t, conns, host_header] {
        std::mt19937_64 rng(o.seed * 1000003u + uint64_t(t));
        std::vector<std::string> gets;
        for (auto& target : make_targets(rng)) gets.push_back("GET " + target + " HTTP/1.1\r\n" + host_header + "\r\n");
        EngineThread engine_thread(spec, conns, std::move(gets), o.seed * 7919u + uint64_t(t), workers[size_t(t)],
                                   live[size_t(t)]);
        ready.fetch_add(1);
        while (!go.load()) std::this_thread::yield();
        try {
          engine_thread.Run();
        } catch (...) {
          setup_failed = true;
        }
      });
    }
  } else {
  for (int t = 0; t < n; ++t) {
    threads.emplace_back([&, t] {
      Worker& w = workers[size_t(t)];
      Live& l = live[size_t(t)];
      std::mt19937_64 rng(o.seed * 1000003u + uint64_t(t));
      std::vector<std::string> targets = make_targets(rng);
      std::unique_ptr<Http> http;
      try {
        http = std::make_unique<Http>(o);
      } catch (...) {
        setup_failed = true;
      }
      std::uniform_real_distribution<double> coin(0, 1);
      size_t next_target = size_t(t) * 613, next_body = size_t(t);
      ready.fetch_add(1);
      while (!go.load()) std::this_thread::yield();
      if (!http) return;
      auto& cli = http->client();
      const std::string& url = http->url();
      for (;;) {
        if (by_count) {
          if (issued.fetch_add(1, std::memory_order_relaxed) >= o.requests) break;
        } else if (stop.load(std::memory_order_relaxed)) {
          break;
        }
        const bool batch = o.batch_ratio >= 1 || (o.batch_ratio > 0 && coin(rng) < o.batch_ratio);
        const auto t0 = Clock::now();
        httplib::Result res =
            batch ? cli.Post(heights_path.c_str(), bodies[next_body++ % bodies.size()], content_type.c_str())
                  : cli.Get(targets[next_target++ % targets.size()].c_str());
        const auto t1 = Clock::now();
        if (!by_count && stop.load(std::memory_order_relaxed)) break;  // only requests finished inside the window
        const uint64_t ns = uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
        (batch ? w.batch : w.single).Add(ns);
        bool ok = res && res->status == 200;
        if (ok && batch && binary && res->body.size() != o.points * 8) ok = false;
        if (ok) {
          if (batch) ++w.batch_ok, w.points += o.points;
          else ++w.single_ok, ++w.points;
        } else {
          std::string key, example;
          if (!res) {
            key = httplib::to_string(res.error());
            for (char& c : key) c = char(std::tolower((unsigned char)c));
            example = TransportError(int(res.error()), url);
          } else if (res->status == 200) {
            key = "bad_answer";
            example = "binary answer of " + std::to_string(res->body.size()) + " bytes for " +
                      std::to_string(o.points) + " points";
          } else {
            key = std::to_string(res->status);
            Response r{res->status, res->body, ""};
            example = DescribeError(r, url);
          }
          if (w.errors[key]++ == 0) w.examples[key] = example;
          l.errors.fetch_add(1, std::memory_order_relaxed);
        }
        l.requests.fetch_add(1, std::memory_order_relaxed);
      }
    });
  }
  }
  while (ready.load() < nthreads) std::this_thread::sleep_for(std::chrono::milliseconds(1));

  const bool tty = isatty(2);
  const auto start = Clock::now();
  go.store(true);
  uint64_t last_requests = 0;
  auto last_t = start;
  auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration));
  auto total = [&] {
    uint64_t r = 0, e = 0;
    for (auto& l : live) r += l.requests.load(std::memory_order_relaxed), e += l.errors.load(std::memory_order_relaxed);
    return std::pair{r, e};
  };
  for (int tick = 1;; ++tick) {
    auto next = start + std::chrono::seconds(tick);
    if (!by_count && next > deadline) next = deadline;
    // Sleep in small steps so a --requests run ends promptly.
    while (Clock::now() < next) {
      std::this_thread::sleep_for(std::chrono::milliseconds(by_count ? 5 : 20));
      if (by_count && issued.load() >= o.requests + uint64_t(n)) break;
    }
    const auto now = Clock::now();
    auto [r, e] = total();
    const bool done = by_count ? issued.load() >= o.requests + uint64_t(n) : now >= deadline;
    if (!o.quiet && !done) {
      const double dt = std::chrono::duration<double>(now - last_t).count();
      const double elapsed = std::chrono::duration<double>(now - start).count();
      char line[256];
      if (by_count) {
        std::snprintf(line, sizeof line, "bench: %5.1fs  %s/%s requests  %s req/s  %s errors", elapsed,
                      Thousands(double(r)).c_str(), Thousands(double(o.requests)).c_str(),
                      Thousands(double(r - last_requests) / dt).c_str(), Thousands(double(e)).c_str());
      } else {
        std::snprintf(line, sizeof line, "bench: %5.1fs/%.0fs  %s requests  %s req/s  %s errors", elapsed, duration,
                      Thousands(double(r)).c_str(), Thousands(double(r - last_requests) / dt).c_str(),
                      Thousands(double(e)).c_str());
      }
      std::fprintf(stderr, tty ? "\r%s\033[K" : "%s\n", line);
      last_requests = r;
      last_t = now;
    }
    if (done) break;
  }
  stop.store(true);
  // by-count: the clock stops when the last request finishes.
  for (auto& t : threads) t.join();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  if (!o.quiet && tty) std::fprintf(stderr, "\r\033[K");
  if (setup_failed) throw Failure("could not set up the connections");

  Histogram all, single, batch;
  uint64_t single_ok = 0, batch_ok = 0, points = 0;
  std::map<std::string, uint64_t> errors;
  std::map<std::string, std::string> examples;
  for (auto& w : workers) {
    single.Merge(w.single);
    batch.Merge(w.batch);
    single_ok += w.single_ok;
    batch_ok += w.batch_ok;
    points += w.points;
    for (auto& [k, v] : w.errors) {
      errors[k] += v;
      if (!examples.count(k)) examples[k] = w.examples[k];
    }
  }
  all.Merge(single);
  all.Merge(batch);
  const uint64_t requests = all.count();
  uint64_t error_count = 0;
  for (auto& [k, v] : errors) error_count += v;
  // rps: ok requests a second (requests_per_s, as before); all_rps counts the failed ones too.
  const double rps = double(requests - error_count) / elapsed, pps = double(points) / elapsed;
  const double all_rps = double(requests) / elapsed;

  if (o.json) {
    nlohmann::json j;
    j["server"] = server_url;
    j["engine"] = engine;
    j["terrain"] = terrain;
    j["connections"] = n;
    j["seconds"] = elapsed;
    j["batch_ratio"] = o.batch_ratio;
    j["points_per_batch"] = o.points;
    j["batch_format"] = binary ? "binary" : "json";
    j["lat_lon"] = o.lat_lon;
    j["requests"] = requests;
    j["ok"] = requests - error_count;
    j["errors"] = error_count;
    j["errors_by_status"] = errors;
    j["error_examples"] = examples;
    j["requests_per_s"] = rps;
    j["ok_requests_per_s"] = rps;
    j["total_requests_per_s"] = all_rps;
    j["points_per_s"] = pps;
    j["latency_ms"] = LatencyJson(all);
    j["single"] = {{"requests", single.count()}, {"ok", single_ok}, {"latency_ms", LatencyJson(single)}};
    j["batch"] = {{"requests", batch.count()}, {"ok", batch_ok}, {"latency_ms", LatencyJson(batch)}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::string out;
    char buf[512];
    std::snprintf(buf, sizeof buf, "terrain-client bench: %s, terrain %s, %d connection%s (%s), %.2f s",
                  server_url.c_str(), terrain.c_str(), n, n == 1 ? "" : "s", engine.c_str(), elapsed);
    out += buf;
    if (o.batch_ratio > 0) {
      std::snprintf(buf, sizeof buf, ", batch ratio %g (%zu points, %s)", o.batch_ratio, o.points,
                    binary ? "binary" : "json");
      out += buf;
    }
    out += "\n";
    std::snprintf(buf, sizeof buf, "requests   %s (%s ok)   %s req/s, %s ok req/s\n",
                  Thousands(double(requests)).c_str(), Thousands(double(requests - error_count)).c_str(),
                  Thousands(all_rps).c_str(), Thousands(rps).c_str());
    out += buf;
    std::snprintf(buf, sizeof buf, "points     %s   %s points/s\n", Thousands(double(points)).c_str(),
                  Thousands(pps).c_str());
    out += buf;
    out += "latency ms        p50        p90        p99      p99.9        max       mean\n";
    out += LatencyRow("all", all);
    if (single.count() && batch.count()) {
      out += LatencyRow("single", single);
      out += LatencyRow("batch", batch);
    }
    if (errors.empty()) {
      out += "errors     none\n";
    } else {
      for (auto& [k, v] : errors) {
        std::snprintf(buf, sizeof buf, "errors     %-11s %s   e.g. %s\n", k.c_str(), Thousands(double(v)).c_str(),
                      examples[k].substr(0, 300).c_str());
        out += buf;
      }
    }
    std::fputs(out.c_str(), stdout);
  }
  std::fflush(stdout);
  if (requests == 0) throw Failure("no request finished in the run");
  if (error_count) {
    auto first = errors.begin();
    throw Failure(std::to_string(error_count) + " of " + std::to_string(requests) + " requests failed (" + first->first +
                  ": " + examples[first->first] + ")");
  }
  return 0;
}

}  // namespace tc
