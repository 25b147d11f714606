// terrain-server: flags -> config -> load terrains -> serve -> stop on SIGTERM.
//
// The command line of ../shared/spec/API.md section 3. The first line on
// standard output is "listening on http://HOST:PORT"; everything else (load
// messages, the access log) goes to standard error.
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "api/errors.h"
#include "api/http_server.h"
#include "api/service.h"
#include "io/terrain_loader.h"

#ifndef TERRAIN_DEFAULT_DATA_DIR
#define TERRAIN_DEFAULT_DATA_DIR "data"
#endif

namespace {

using terrain::api::PrintableText;

constexpr std::string_view kUsage =
    "usage: terrain-server [--host 127.0.0.1] [--port 8080] [--threads N] [--max-points 1000000]\n"
    "                      [--max-body-mb 64] [--cache-mb 0] [--read-timeout-s 5] [--write-timeout-s 5]\n"
    "                      [--no-access-log] [--admin-token TOKEN] [--trust-manifests]\n"
    "                      [MANIFEST_OR_DIR ...]\n"
    "\n"
    "Serves heightmap terrains over HTTP (see /openapi.json). With no terrain named it serves the\n"
    "sample terrain(s) in the repository's data/ folder.\n"
    "\n"
    "  --host H            address to listen on (default 127.0.0.1)\n"
    "  --port P            port, 0 picks a free one (default 8080)\n"
    "  --threads N         worker threads (default 64); a connection holds one from its first byte\n"
    "                      until it closes (idle keep-alive ones too, for up to 5 s)\n"
    "  --max-points N      most points in one request (default 1000000)\n"
    "  --max-body-mb N     largest request body in MiB (default 64)\n"
    "  --cache-mb N        tile cache budget in MiB for all terrains: tiles load on first use and the\n"
    "                      least recently used are evicted past it; 0 loads every tile at start\n"
    "  --read-timeout-s N  drop a client that sends nothing for N seconds, or takes longer to send a\n"
    "                      request's headers (default 5)\n"
    "  --write-timeout-s N drop a client that reads nothing for N seconds (default 5)\n"
    "  --no-access-log     do not log a line per request to standard error\n"
    "  --trust-manifests   let manifests name tiles outside their own folder (absolute or ../ paths)\n"
    "  --admin-token T     allow POST /admin/reload from any address with 'Authorization: Bearer T'\n"
    "                      (without it, /admin/reload is taken from loopback only)\n"
    "\n"
    "SIGHUP (or POST /admin/reload) re-reads the terrains and swaps them in; a terrain that fails to load\n"
    "leaves the previous set serving. SIGTERM or SIGINT stop the server after requests in flight.\n";

struct Options {
  terrain::api::HttpConfig http;
  terrain::api::ServiceConfig service;
  long cache_mb = 0;
  bool trust_manifests = false;
  bool access_log = true;
  std::vector<std::string> terrains;
};

[[noreturn]] void Fail(const std::string& message) {
  std::fprintf(stderr, "terrain-server: %s\n", message.c_str());
  std::exit(2);
}

long ParseCount(std::string_view flag, std::string_view value, long min, long max) {
  long v = 0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || ptr != value.data() + value.size() || v < min || v > max) {
    Fail(std::string(flag) + " takes a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
         ", got '" + std::string(value) + "'");
  }
  return v;
}

// One command-line flag: its name, whether the next argument is its value,
// and what it does to the options. `value` is empty for flags without one.
struct Flag {
  std::string_view name;
  bool takes_value;
  void (*apply)(std::string_view flag, std::string_view value, Options& o);
};

[[noreturn]] void PrintUsageAndExit(std::string_view, std::string_view, Options&) {
  std::fwrite(kUsage.data(), 1, kUsage.size(), stdout);
  std::exit(0);
}

// Every flag (kUsage describes them).
constexpr Flag kFlags[] = {
    {"--help", false, PrintUsageAndExit},
    {"-h", false, PrintUsageAndExit},
    {"--host", true, [](std::string_view, std::string_view v, Options& o) { o.http.host = std::string(v); }},
    {"--port", true,
     [](std::string_view f, std::string_view v, Options& o) { o.http.port = int(ParseCount(f, v, 0, 65535)); }},
    {"--threads", true,
     [](std::string_view f, std::string_view v, Options& o) { o.http.threads = int(ParseCount(f, v, 1, 4096)); }},
    {"--max-points", true,
     [](std::string_view f, std::string_view v, Options& o) {
       o.service.max_points = size_t(ParseCount(f, v, 1, 1'000'000'000));
     }},
    {"--max-body-mb", true,
     [](std::string_view f, std::string_view v, Options& o) {
       o.service.max_body_bytes = size_t(ParseCount(f, v, 1, 1 << 20)) << 20;
     }},
    {"--cache-mb", true,
     [](std::string_view f, std::string_view v, Options& o) { o.cache_mb = ParseCount(f, v, 0, 1L << 40); }},
    {"--read-timeout-s", true,
     [](std::string_view f, std::string_view v, Options& o) {
       o.http.read_timeout_s = int(ParseCount(f, v, 1, 3600));
     }},
    {"--write-timeout-s", true,
     [](std::string_view f, std::string_view v, Options& o) {
       o.http.write_timeout_s = int(ParseCount(f, v, 1, 3600));
     }},
    {"--admin-token", true,
     [](std::string_view, std::string_view v, Options& o) {
       if (v.empty()) Fail("--admin-token needs a non-empty token");
       o.service.admin_token = std::string(v);
     }},
    {"--trust-manifests", false, [](std::string_view, std::string_view, Options& o) { o.trust_manifests = true; }},
    {"--no-access-log", false, [](std::string_view, std::string_view, Options& o) { o.access_log = false; }},
};

const Flag* FindFlag(std::string_view arg) {
  for (const Flag& flag : kFlags) {
    if (flag.name == arg) return &flag;
  }
  return nullptr;
}

Options ParseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (const Flag* flag = FindFlag(arg)) {
      std::string_view value;
      if (flag->takes_value) {
        if (i + 1 >= argc) Fail(std::string(arg) + " needs a value");
        value = argv[++i];
      }
      flag->apply(arg, value, o);
    } else if (arg.starts_with("-") && arg != "-") {
      Fail("unknown option '" + std::string(arg) + "'; see --help");
    } else {
      o.terrains.emplace_back(arg);
    }
  }
  return o;
}

std::string DefaultDataDir() {
  if (const char* env = std::getenv("TERRAIN_DATA_DIR"); env && *env) return env;
  if (std::filesystem::is_directory(TERRAIN_DEFAULT_DATA_DIR)) return TERRAIN_DEFAULT_DATA_DIR;
  return "data";
}


// Every terrain the command line names, in command-line order; one line on
// failure. Used at start and for each reload.
terrain::Result<std::vector<std::shared_ptr<const terrain::Terrain>>> LoadAll(const std::vector<std::string>& paths,
                                                                              const terrain::LoadOptions& load) {
  std::vector<std::shared_ptr<const terrain::Terrain>> terrains;
  for (const std::string& path : paths) {
    auto loaded = terrain::LoadTerrains(path, load);
    if (!loaded.ok()) return loaded.status();
    for (auto& t : *loaded) {
      for (const auto& other : terrains) {
        if (other->name == t->name) {
          return terrain::InvalidArgument(other->manifest_path + " and " + t->manifest_path +
                                          " both name a terrain '" + t->name + "'");
        }
      }
      terrains.push_back(std::move(t));
    }
  }
  return terrains;
}

// Each connection takes two descriptors (the library's and the connection
// guard's duplicate), and load tests open thousands: lift the soft limit
// (often 1024) to the hard one.
void RaiseOpenFileLimit() {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
    setrlimit(RLIMIT_NOFILE, &limit);
  }
}

// Blocks the stop signals (SIGTERM, SIGINT, SIGHUP) in this thread and
// ignores SIGPIPE; returns the set for sigwait. Call it before anything
// starts a thread: threads inherit the mask, and OpenImageIO's decoding pool
// (TIFF, EXR, colour PNG tiles) starts during the load; a signal delivered to
// one of its threads would kill the process instead of stopping or reloading
// it. signal_thread (ServeUntilStopped) waits for them; a signal sent during
// the load waits for it.
sigset_t BlockStopSignals() {
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  return stop_signals;
}

// --cache-mb > 0: one cache (one budget) for every terrain of the process,
// kept across reloads. Tile load failures are logged here and counted by
// the cache (/metrics); the request that hit one answers 503.
terrain::LoadOptions MakeLoadOptions(const Options& options) {
  terrain::LoadOptions load;
  load.trust_manifest_paths = options.trust_manifests;
  if (options.cache_mb > 0) {
    load.cache = std::make_shared<terrain::TileCache>(size_t(options.cache_mb) << 20);
    load.cache->SetFailureLogger([](const terrain::Status& s) {
      static std::atomic<uint64_t> failures{0};
      std::fprintf(stderr, "terrain-server: tile load failed (%llu so far): %s\n",
                   static_cast<unsigned long long>(failures.fetch_add(1) + 1), PrintableText(s.message()).c_str());
    });
  }
  return load;
}

// One line on standard error per loaded terrain.
void LogLoaded(const std::vector<std::shared_ptr<const terrain::Terrain>>& terrains) {
  for (const auto& t : terrains) {
    std::fprintf(stderr, "loaded terrain '%s' from %s: %lld x %lld samples%s\n", PrintableText(t->name).c_str(),
                 PrintableText(t->manifest_path).c_str(), static_cast<long long>(t->surface.rows()),
                 static_cast<long long>(t->surface.cols()),
                 t->surface.lazy() ? " (tiles validated, loaded on first use)" : "");
  }
}

// The first line on standard output, flushed at once: clients wait for it.
void PrintListening(const std::string& host, int port) {
  // An IPv6 address goes in brackets, as in any URL.
  const bool ipv6 = host.find(':') != std::string::npos;
  std::printf("listening on http://%s%s%s:%d\n", ipv6 ? "[" : "", host.c_str(), ipv6 ? "]" : "", port);
  std::fflush(stdout);
}

// signal_thread's loop: SIGHUP reloads the terrains (and keeps waiting);
// SIGTERM or SIGINT stops the server and returns.
void RunSignalLoop(const sigset_t& stop_signals, terrain::api::Service& service, terrain::api::HttpServer& server,
                   const std::atomic<bool>& serve_returned) {
  while (true) {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    if (sig == SIGHUP) {
      const terrain::Status status = service.Reload();
      if (status.ok()) {
        std::fprintf(stderr, "terrain-server: SIGHUP: terrains reloaded\n");
      } else {
        std::fprintf(stderr, "terrain-server: SIGHUP: reload failed, previous terrains keep serving: %s\n",
                     PrintableText(status.message()).c_str());
      }
      continue;
    }
    std::fprintf(stderr, "terrain-server: %s received, finishing requests in flight\n", strsignal(sig));
    // httplib's stop() does nothing before its accept loop runs, so a
    // signal that came during the load would be lost: wait for the loop.
    while (!server.IsRunning() && !serve_returned.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    server.Stop();
    return;
  }
}

// Serves on the bound server until a stop signal (or a failure of the
// listening socket) ends it; signal_thread handles the signals meanwhile.
void ServeUntilStopped(const sigset_t& stop_signals, terrain::api::Service& service,
                       terrain::api::HttpServer& server) {
  std::atomic<bool> serve_returned{false};
  std::thread signal_thread([&] { RunSignalLoop(stop_signals, service, server, serve_returned); });
  server.Serve();
  serve_returned.store(true);
  // Serve() also returns if the listening socket fails; wake signal_thread then.
  pthread_kill(signal_thread.native_handle(), SIGTERM);
  signal_thread.join();
}

}  // namespace

int main(int argc, char** argv) {
  Options options = ParseOptions(argc, argv);
  if (options.terrains.empty()) options.terrains.push_back(DefaultDataDir());

  const sigset_t stop_signals = BlockStopSignals();
  const terrain::LoadOptions load = MakeLoadOptions(options);

  auto loaded = LoadAll(options.terrains, load);
  if (!loaded.ok()) {
    std::fprintf(stderr, "terrain-server: %s\n", PrintableText(loaded.status().message()).c_str());
    return 1;
  }
  std::vector<std::shared_ptr<const terrain::Terrain>> terrains = std::move(loaded).value();
  LogLoaded(terrains);

  options.service.access_log = options.access_log ? stderr : nullptr;
  terrain::api::Service service(std::move(terrains), options.service);
  service.SetLoader([paths = options.terrains, load] { return LoadAll(paths, load); });
  terrain::api::HttpServer server(service, options.http);

  RaiseOpenFileLimit();

  std::string error;
  const int port = server.Bind(&error);
  if (port < 0) {
    std::fprintf(stderr, "terrain-server: %s\n", PrintableText(error).c_str());
    return 1;
  }
  PrintListening(options.http.host, port);

  ServeUntilStopped(stop_signals, service, server);
  std::fprintf(stderr, "terrain-server: stopped\n");
  return 0;
}
