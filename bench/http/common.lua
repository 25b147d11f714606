-- Shared by the wrk scripts: random in-bounds points and a machine-readable done().
-- Environment: BENCH_BOUNDS="MIN_X,MAX_X,MIN_Z,MAX_Z" (default: terrain "demo"),
-- BENCH_SEED (default 1), BENCH_LABEL (printed with the result).
-- The points come from the load-test scripts' module (client/loadtest/common.lua).
local here = debug.getinfo(1, "S").source:match("@?(.*/)") or "./"
local loadtest = dofile(here .. "../../client/loadtest/common.lua")
local M = {}

-- n random points, the same list in every wrk thread and every run (seeded).
function M.points(n)
  return loadtest.random_points(n, os.getenv("BENCH_BOUNDS") or loadtest.demo_bounds,
                                tonumber(os.getenv("BENCH_SEED") or "1"))
end

-- init() and request() over 4096 of these points (see client/loadtest/common.lua).
function M.cycling(make)
  return loadtest.cycling(M.points, make)
end

function M.done(summary, latency, requests)
  local e = summary.errors
  local secs = summary.duration / 1e6
  io.write(string.format(
    "RESULT label=%s requests=%d seconds=%.2f req_per_s=%.1f p50_ms=%.3f p90_ms=%.3f p99_ms=%.3f max_ms=%.3f " ..
    "errors_connect=%d errors_read=%d errors_write=%d errors_status=%d errors_timeout=%d\n",
    os.getenv("BENCH_LABEL") or "-", summary.requests, secs, summary.requests / secs,
    latency:percentile(50) / 1000, latency:percentile(90) / 1000, latency:percentile(99) / 1000,
    latency.max / 1000, e.connect, e.read, e.write, e.status, e.timeout))
end

return M
