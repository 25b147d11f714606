// batch-load: a closed-loop load client for batch POST routes.
//
// C connections (one thread and one keep-alive httplib::Client each) POST,
// for a given duration, a batch of N random in-bounds points, and wait for
// the answer before sending the next. Each connection sends its own batch
// (made once, before the clock starts), so the client's cost is the HTTP
// exchange only. Prints one line of key=value results:
//
//   batch-load --port P [--host 127.0.0.1] [--path /v1/terrains/demo/heights]
//              [--format json|binary|valhalla] [--points 1000] [--connections 2]
//              [--duration 10] [--bounds MIN_X,MAX_X,MIN_Z,MAX_Z] [--seed 1]
//              [--probe-port P2] [--accept-encoding VALUE] [--label TEXT]
//
// json:     {"points": [[x, z], ...]}, Content-Type application/json
// binary:   N pairs of little-endian float64 (x, z), application/octet-stream
// valhalla: {"shape": [{"lat": .., "lon": ..}, ...]} (x is lon, z is lat in
//           --bounds), for Valhalla's /height
//
// --probe-port: before the load, send each connection's batch once to the
// server on that port (terrain-server) and note the answer's size; the load
// requests then carry X-Response-Bytes: SIZE, which baseline-server answers
// with a body of exactly that size. So the baseline moves the same bytes in
// both directions as terrain-server, without parsing or computing anything.
//
// The client keeps the memory it frees (mallopt at start): httplib allocates
// each answer's body afresh, and with glibc's defaults the client gave the
// pages back and faulted them in again on every answer of ~1 MB. How often
// depended on the server's timing: against terrain-server it spent half its
// time in page faults and capped binary batches at 0.57 of what the server
// could do, against the baseline almost none (docs/performance.md).
#include <httplib.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Options {
  std::string host = "127.0.0.1";
  int port = 0;
  int probe_port = 0;
  std::string path = "/v1/terrains/demo/heights";
  std::string format = "json";
  std::string accept_encoding = "identity";
  std::string label;
  size_t points = 1000;
  int connections = 2;
  double duration_s = 10;
  double min_x = -14304, max_x = 14304, min_z = -14800, max_z = 14800;
  unsigned seed = 1;
};

[[noreturn]] void Usage(const char* why) {
  std::fprintf(stderr, "batch-load: %s\n", why);
  std::fprintf(stderr,
               "usage: batch-load --port P [--host H] [--path PATH] [--format json|binary|valhalla] [--points N]\n"
               "                  [--connections C] [--duration S] [--bounds MIN_X,MAX_X,MIN_Z,MAX_Z] [--seed N]\n"
               "                  [--probe-port P2] [--accept-encoding VALUE] [--label TEXT]\n");
  std::exit(2);
}

Options Parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) Usage(("missing value for " + arg).c_str());
    const std::string v = argv[++i];
    if (arg == "--host") o.host = v;
    else if (arg == "--port") o.port = std::atoi(v.c_str());
    else if (arg == "--probe-port") o.probe_port = std::atoi(v.c_str());
    else if (arg == "--path") o.path = v;
    else if (arg == "--format") o.format = v;
    else if (arg == "--accept-encoding") o.accept_encoding = v;
    else if (arg == "--label") o.label = v;
    else if (arg == "--points") o.points = std::strtoull(v.c_str(), nullptr, 10);
    else if (arg == "--connections") o.connections = std::atoi(v.c_str());
    else if (arg == "--duration") o.duration_s = std::atof(v.c_str());
    else if (arg == "--seed") o.seed = unsigned(std::atoi(v.c_str()));
    else if (arg == "--bounds") {
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf,%lf", &o.min_x, &o.max_x, &o.min_z, &o.max_z) != 4) Usage("bad --bounds");
    } else {
      Usage(("unknown option " + arg).c_str());
    }
  }
  if (o.port <= 0) Usage("--port is required");
  if (o.format != "json" && o.format != "binary" && o.format != "valhalla") Usage("bad --format");
  if (o.points == 0 || o.connections <= 0 || o.duration_s <= 0) Usage("--points, --connections, --duration must be > 0");
  return o;
}

std::string MakeBody(const Options& o, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(o.min_x, o.max_x), uz(o.min_z, o.max_z);
  std::string body;
  if (o.format == "binary") {
    body.resize(o.points * 16);
    char* p = body.data();
    for (size_t i = 0; i < o.points; ++i) {
      const double xz[2] = {ux(rng), uz(rng)};
      std::memcpy(p + i * 16, xz, 16);  // x86-64: already little-endian
    }
    return body;
  }
  char buf[96];
  const bool valhalla = o.format == "valhalla";
  body.reserve(o.points * (valhalla ? 40 : 22) + 16);
  body += valhalla ? "{\"shape\":[" : "{\"points\":[";
  for (size_t i = 0; i < o.points; ++i) {
    const double x = ux(rng), z = uz(rng);
    const int n = valhalla ? std::snprintf(buf, sizeof buf, "%s{\"lat\":%.6f,\"lon\":%.6f}", i ? "," : "", z, x)
                           : std::snprintf(buf, sizeof buf, "%s[%.3f,%.3f]", i ? "," : "", x, z);
    body.append(buf, size_t(n));
  }
  body += "]}";
  return body;
}

httplib::Headers BaseHeaders(const Options& o) {
  httplib::Headers h;
  h.emplace("Accept-Encoding", o.accept_encoding);
  return h;
}

std::unique_ptr<httplib::Client> Connect(const Options& o, int port) {
  auto c = std::make_unique<httplib::Client>(o.host, port);
  c->set_keep_alive(true);
  c->set_tcp_nodelay(true);
  c->set_decompress(false);
  c->set_connection_timeout(5, 0);
  c->set_read_timeout(120, 0);
  c->set_write_timeout(120, 0);
  return c;
}

struct Worker {
  std::string body;
  size_t probe_bytes = 0;
  uint64_t requests = 0, errors = 0, bytes_in = 0, bytes_out = 0;
  std::vector<uint32_t> latency_us;
  std::string first_error;
};

double Percentile(std::vector<uint32_t>& v, double p) {
  if (v.empty()) return NAN;
  const size_t k = std::min(v.size() - 1, size_t(std::ceil(p / 100.0 * double(v.size()))) - (p > 0 ? 1 : 0));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k] / 1000.0;
}

}  // namespace

int main(int argc, char** argv) {
  // Freed memory stays in the heap (no trim), and blocks up to 32 MiB (the
  // largest threshold glibc takes) come from the heap, not from fresh mmaps.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  const Options o = Parse(argc, argv);
  const char* content_type = o.format == "binary" ? "application/octet-stream" : "application/json";
  std::vector<Worker> workers(size_t(o.connections));
  for (int i = 0; i < o.connections; ++i) workers[size_t(i)].body = MakeBody(o, o.seed * 7919u + unsigned(i));

  if (o.probe_port > 0) {
    auto probe = Connect(o, o.probe_port);
    for (auto& w : workers) {
      auto res = probe->Post(o.path.c_str(), BaseHeaders(o), w.body, content_type);
      if (!res || res->status != 200) {
        std::fprintf(stderr, "batch-load: probe request to port %d failed (%s)\n", o.probe_port,
                     res ? std::to_string(res->status).c_str() : httplib::to_string(res.error()).c_str());
        return 1;
      }
      w.probe_bytes = res->body.size();
    }
  }

  std::atomic<bool> stop{false};
  std::atomic<int> ready{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (auto& w : workers) {
    threads.emplace_back([&, wp = &w] {
      Worker& w = *wp;
      auto cli = Connect(o, o.port);
      httplib::Headers headers = BaseHeaders(o);
      if (w.probe_bytes) headers.emplace("X-Response-Bytes", std::to_string(w.probe_bytes));
      w.latency_us.reserve(1 << 16);
      ready.fetch_add(1);
      while (!go.load()) std::this_thread::yield();
      while (!stop.load(std::memory_order_relaxed)) {
        const auto t0 = std::chrono::steady_clock::now();
        auto res = cli->Post(o.path.c_str(), headers, w.body, content_type);
        const auto t1 = std::chrono::steady_clock::now();
        if (stop.load(std::memory_order_relaxed)) break;  // count only requests finished inside the window
        ++w.requests;
        w.latency_us.push_back(uint32_t(std::chrono::duration_cast<std::chrono::microseconds>(t1 - t0).count()));
        bool ok = res && res->status == 200;
        if (ok && o.format == "binary" && res->body.size() != o.points * 8) ok = false;
        if (ok) {
          w.bytes_in += res->body.size();
          w.bytes_out += w.body.size();
        } else {
          ++w.errors;
          if (w.first_error.empty()) {
            w.first_error = res ? "status " + std::to_string(res->status) + ": " + res->body.substr(0, 200)
                                : httplib::to_string(res.error());
          }
        }
      }
    });
  }
  while (ready.load() < o.connections) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const auto start = std::chrono::steady_clock::now();
  go.store(true);
  std::this_thread::sleep_for(std::chrono::duration<double>(o.duration_s));
  stop.store(true);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (auto& t : threads) t.join();

  uint64_t requests = 0, errors = 0, bytes_in = 0, bytes_out = 0;
  std::vector<uint32_t> lat;
  for (auto& w : workers) {
    requests += w.requests;
    errors += w.errors;
    bytes_in += w.bytes_in;
    bytes_out += w.bytes_out;
    lat.insert(lat.end(), w.latency_us.begin(), w.latency_us.end());
    if (!w.first_error.empty()) std::fprintf(stderr, "batch-load: first error: %s\n", w.first_error.c_str());
  }
  const uint64_t ok = requests - errors;
  std::printf(
      "%s%sformat=%s points=%zu connections=%d seconds=%.2f requests=%" PRIu64 " errors=%" PRIu64
      " req_per_s=%.1f points_per_s=%.0f req_mb_per_s=%.1f resp_mb_per_s=%.1f p50_ms=%.3f p90_ms=%.3f p99_ms=%.3f "
      "max_ms=%.3f body_bytes=%zu\n",
      o.label.empty() ? "" : "label=", o.label.empty() ? "" : (o.label + " ").c_str(), o.format.c_str(), o.points,
      o.connections, elapsed, requests, errors, double(ok) / elapsed, double(ok) * double(o.points) / elapsed,
      double(bytes_out) / elapsed / 1e6, double(bytes_in) / elapsed / 1e6, Percentile(lat, 50), Percentile(lat, 90),
      Percentile(lat, 99), Percentile(lat, 100), workers[0].body.size());
  return errors && !ok ? 1 : 0;
}
