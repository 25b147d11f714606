// terrain-client: command-line client and load generator of terrain-server.
//
//   terrain-client [--server URL] [--terrain NAME] COMMAND [ARGS] [--format csv|json]
//
// Options may come before or after the command. Every failure exits non-zero with one line on
// stderr ("terrain-client: ..."), carrying the server's error message when there is one.
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>

#include "cli.h"

namespace {

const char* kMainHelp = R"(usage: terrain-client [--server URL] [--terrain NAME] COMMAND [ARGS] [--format csv|json]

Queries a terrain-server (see its /openapi.json).

commands:
  height X Z            height of one point (--lat-lon: height LAT LON)
  heights FILE|-        heights of many points, CSV (x,z or lat,lon) or JSON {"points": ...}
  place FILE|-          POST /place: {"objects": [...]} in, placements out
  profile FILE|-        POST /profile: {"path": [...], "spacing"|"samples": ..} in, samples out
  raycast FILE|-        POST /raycast: {"rays": [...]} in, hits out
  info                  the terrain's metadata (GET /v1/terrains/NAME)
  terrains              the server's terrain names (--format json: the full list)
  bench                 load generator: requests/s, points/s, latency percentiles
  help [COMMAND]        this text, or a command's

options (any command):
  --server URL          the server (default http://127.0.0.1:8080; a path prefix is kept)
  --terrain NAME        the terrain (default: the server's only terrain)
  --lat-lon             points are latitude/longitude (geo-referenced terrains)
  --timeout SECONDS     read/write timeout of one request (default 120)
  --verbose             log every request (route, size, status, time) to stderr
  -h, --help            help (after a command: that command's help)

Exit status: 0 on success, 1 on a failure (no server, an error answer, bad input), 2 on a usage
error. A failure prints one line on stderr with the server's error message when there is one.
)";

const std::map<std::string, std::string> kHelp = {
    {"height", R"(usage: terrain-client [--server URL] [--terrain NAME] height X Z [--format text|csv|json]
       terrain-client [--server URL] [--terrain NAME] --lat-lon height LAT LON

Prints the height of the surface at one point (GET /v1/terrains/NAME/height?x=X&z=Z, or ?lat=&lon=).
  --format text   the height alone (default)
  --format csv    a header x,z,height (lat,lon,height) and one line
  --format json   the server's answer as is
A point outside the terrain or over no-data is a failure (404 out_of_bounds / no_data).
)"},
    {"heights", R"(usage: terrain-client [--server URL] [--terrain NAME] heights FILE|- [--format csv|json] [--chunk N]

Reads points from FILE (- = standard input):
  CSV with a header naming columns x and z (or lat and lon; other columns are ignored; with no
  header the two first columns are x,z, or lat,lon with --lat-lon), or
  JSON {"points": [[x, z], ...]} or {"points": [{"lat": .., "lon": ..}, ...]} (or a bare array).
Prints, in input order:
  --format csv    (default) a header x,z,height (lat,lon,height), one line per point, the height
                  empty where the point has none
  --format json   the route's JSON: {"heights": [h or null, ...]}
Up to 1000 x/z points go in one JSON request; more go as binary (little-endian float64 pairs)
in chunks of --chunk points (default 250000); lat/lon points go as JSON in chunks. An answer
413 (too_many_points, body_too_large) halves the chunk and resends it. Numbers are printed in
the shortest form that reads back as the same double.
)"},
    {"place", R"(usage: terrain-client [--server URL] [--terrain NAME] place FILE|-

POSTs FILE (JSON: {"objects": [{"id", "x", "z", "offset", "align", "radius", "max_slope_deg"}, ...]})
to /v1/terrains/NAME/place and prints the answer ({"placements": [...]}).
)"},
    {"profile", R"(usage: terrain-client [--server URL] [--terrain NAME] profile FILE|-

POSTs FILE (JSON: {"path": [[x, z], ...] or [{"lat", "lon"}, ...], "spacing": S or "samples": N})
to /v1/terrains/NAME/profile and prints the answer ({"samples": [...]}).
)"},
    {"raycast", R"(usage: terrain-client [--server URL] [--terrain NAME] raycast FILE|-

POSTs FILE (JSON: {"rays": [{"origin": [x, y, z], "direction": [dx, dy, dz], "max_distance": D}, ...]})
to /v1/terrains/NAME/raycast and prints the answer ({"hits": [...]}).
)"},
    {"info", R"(usage: terrain-client [--server URL] [--terrain NAME] info

Prints the terrain's metadata (GET /v1/terrains/NAME): size, bounds, heights, tiles, geo.
)"},
    {"terrains", R"(usage: terrain-client [--server URL] terrains [--format json]

Prints the names of the server's terrains, one a line (--format json: GET /v1/terrains as is).
)"},
    {"bench", R"(usage: terrain-client [--server URL] [--terrain NAME] bench [--duration SECONDS | --requests N]
           [--connections N] [--batch-ratio R] [--points K] [--batch-format binary|json]
           [--lat-lon] [--seed N] [--json] [--quiet] [--engine epoll|httplib] [--threads T]

A closed-loop load generator: N keep-alive connections, each with one request in flight, send
single-point GETs (/height?x=..&z=..) and, a fraction R of the time, batch POSTs of K points
(/heights), with random points inside the terrain's bounds (from its metadata). With neither
--points nor --batch-ratio every request is a single point; --points K alone makes every
request a batch of K. Every request is made before the clock starts. A progress line goes to
stderr once a second.
  --duration SECONDS   how long (default 10, unless --requests is given)
  --requests N         stop after N requests instead
  --connections N      concurrent connections (default 16)
  --batch-ratio R      fraction of batch requests, 0 to 1 (default 1 with --points, else 0:
                       single points only)
  --points K           points per batch (default 100)
  --batch-format F     binary (default) or json batches (lat/lon batches are always JSON)
  --lat-lon            GET ?lat=&lon= and lat/lon batches (geo-referenced terrains)
  --seed N             random seed (default 1)
  --json               print the results as JSON (for CI) instead of a table
  --quiet              no progress line
  --engine epoll       (default for http://) T threads, each driving its share of the
                       connections with epoll and pre-formatted requests, as wrk does
  --engine httplib     (default for https://) one thread and one httplib::Client a connection
  --threads T          epoll engine threads (default: the number of cores, at most N)
Latency is from the first byte sent to the last byte received (connecting included when a
connection is opened or reopened for the request).
Prints requests/s (all, and ok only), points/s, latency p50/p90/p99/p99.9/max/mean in ms (all
requests, and single and batch apart when mixed) and errors by status (or transport error).
Exit status 1 if any request failed.
)"},
};

[[noreturn]] void Usage(const std::string& msg, const std::string& command) {
  std::fprintf(stderr, "terrain-client: %s (see terrain-client %s--help)\n", msg.c_str(),
               command.empty() ? "" : (command + " ").c_str());
  std::exit(2);
}

bool LooksNumeric(const char* s) {
  double v;
  return tc::ParseNumber(s, v);
}

template <class T>
T ParseInt(const std::string& opt, const std::string& v, const std::string& command) {
  T out{};
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || p != v.data() + v.size()) Usage(opt + " needs a whole number, got \"" + v + "\"", command);
  return out;
}

double ParseDouble(const std::string& opt, const std::string& v, const std::string& command) {
  double out;
  if (!tc::ParseNumber(v, out)) Usage(opt + " needs a number, got \"" + v + "\"", command);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  tc::Options o;
  bool help = false, positional_only = false;
  bool points_given = false, batch_ratio_given = false;  // bench: --points K alone means batches of K
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (positional_only || arg == "-" || arg.size() < 2 || arg[0] != '-' || LooksNumeric(arg.c_str())) {
      pos.push_back(arg);
      continue;
    }
    if (arg == "--") {
      positional_only = true;
      continue;
    }
    std::string value;
    bool has_value = false;
    if (const size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_value = true;
    }
    const std::string command = pos.empty() ? "" : pos[0];
    auto take = [&]() -> std::string {
      if (has_value) return value;
      if (i + 1 >= argc) Usage(arg + " needs a value", command);
      return argv[++i];
    };
    auto flag = [&] {
      if (has_value) Usage(arg + " takes no value", command);
    };
    if (arg == "-h" || arg == "--help") flag(), help = true;
    else if (arg == "--lat-lon") flag(), o.lat_lon = true;
    else if (arg == "--verbose" || arg == "-v") flag(), o.verbose = true;
    else if (arg == "--json") flag(), o.json = true;
    else if (arg == "--quiet" || arg == "-q") flag(), o.quiet = true;
    else if (arg == "--server") o.server = take();
    else if (arg == "--terrain") o.terrain = take();
    else if (arg == "--format") o.format = take();
    else if (arg == "--timeout") o.timeout_s = ParseDouble(arg, take(), command);
    else if (arg == "--chunk") o.chunk = ParseInt<size_t>(arg, take(), command);
    else if (arg == "--duration") o.duration_s = ParseDouble(arg, take(), command);
    else if (arg == "--requests") o.requests = ParseInt<uint64_t>(arg, take(), command);
    else if (arg == "--connections" || arg == "-c") o.connections = ParseInt<int>(arg, take(), command);
    else if (arg == "--points") o.points = ParseInt<size_t>(arg, take(), command), points_given = true;
    else if (arg == "--batch-ratio") o.batch_ratio = ParseDouble(arg, take(), command), batch_ratio_given = true;
    else if (arg == "--batch-format") o.batch_format = take();
    else if (arg == "--engine") o.engine = take();
    else if (arg == "--threads") o.threads = ParseInt<int>(arg, take(), command);
    else if (arg == "--seed") o.seed = ParseInt<uint64_t>(arg, take(), command);
    else Usage("unknown option " + arg, command);
  }
  if (pos.empty()) {
    if (help) {
      std::fputs(kMainHelp, stdout);
      return 0;
    }
    std::fputs(kMainHelp, stderr);
    return 2;
  }
  if (points_given && !batch_ratio_given) o.batch_ratio = 1;
  o.command = pos[0];
  o.args.assign(pos.begin() + 1, pos.end());
  if (o.command == "help") {
    if (o.args.empty()) {
      std::fputs(kMainHelp, stdout);
      return 0;
    }
    auto it = kHelp.find(o.args[0]);
    if (it == kHelp.end()) Usage("no command \"" + o.args[0] + "\"", "");
    std::fputs(it->second.c_str(), stdout);
    return 0;
  }
  auto it = kHelp.find(o.command);
  if (it == kHelp.end()) Usage("unknown command \"" + o.command + "\"", "");
  if (help) {
    std::fputs(it->second.c_str(), stdout);
    return 0;
  }
  if (o.timeout_s <= 0) Usage("--timeout must be > 0", o.command);
  if (o.chunk == 0) Usage("--chunk must be > 0", o.command);
  if (!o.format.empty() && o.format != "csv" && o.format != "json" && o.format != "text") {
    Usage("--format is text, csv or json, got \"" + o.format + "\"", o.command);
  }
  try {
    if (o.command == "height") return tc::RunHeight(o);
    if (o.command == "heights") return tc::RunHeights(o);
    if (o.command == "place" || o.command == "profile" || o.command == "raycast") return tc::RunJsonRoute(o, o.command);
    if (o.command == "info") return tc::RunInfo(o);
    if (o.command == "terrains") return tc::RunTerrains(o);
    if (o.command == "bench") return tc::RunBench(o);
  } catch (const tc::UsageError& e) {
    Usage(e.what(), o.command);
  } catch (const tc::Failure& e) {
    std::fprintf(stderr, "terrain-client: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "terrain-client: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "terrain-client: %s\n", e.what());
    return 1;
  }
  return 1;
}
