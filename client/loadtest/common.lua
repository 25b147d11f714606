-- Shared by the load-test scripts: the terrain, its bounds and random points.
-- Environment: TERRAIN (default demo), BOUNDS="MIN_X,MAX_X,MIN_Z,MAX_Z" (default: demo's; needed
-- for any other terrain), SEED (default 1). Read the bounds of your terrain from
-- GET /v1/terrains/NAME.
-- bench/http/common.lua builds on this file with its own variable names.
local M = {}

M.terrain = os.getenv("TERRAIN") or "demo"
M.demo_bounds = "-14304,14304,-14800,14800"

-- "MIN_X,MAX_X,MIN_Z,MAX_Z" as four numbers.
function M.parse_bounds(text)
  local v = {}
  for n in string.gmatch(text, "[^,]+") do v[#v + 1] = tonumber(n) end
  return v[1], v[2], v[3], v[4]
end

-- n random points within `bounds` (text as above), the same list in every wrk
-- thread and every run for one seed.
function M.random_points(n, bounds, seed)
  local min_x, max_x, min_z, max_z = M.parse_bounds(bounds)
  math.randomseed(seed)
  local pts = {}
  for i = 1, n do
    pts[i] = { min_x + math.random() * (max_x - min_x), min_z + math.random() * (max_z - min_z) }
  end
  return pts
end

function M.points(n)
  local bounds = os.getenv("BOUNDS")
  if not bounds and M.terrain ~= "demo" then
    -- demo's bounds on another terrain would make every request a 404: stop wrk instead.
    io.stderr:write(string.format("client/loadtest: TERRAIN=%s needs BOUNDS=MIN_X,MAX_X,MIN_Z,MAX_Z " ..
      "(the default bounds are demo's); read them from GET /v1/terrains/%s\n", M.terrain, M.terrain))
    os.exit(1)
  end
  return M.random_points(n, bounds or M.demo_bounds, tonumber(os.getenv("SEED") or "1"))
end

-- wrk's init() and request() for requests made once per point of points(4096)
-- by make(point) and then sent in turn: init, request = common.cycling(common.points, make).
function M.cycling(points, make)
  local reqs, i = {}, 0
  local function init()
    for k, p in ipairs(points(4096)) do reqs[k] = make(p) end
  end
  local function request()
    i = i % #reqs + 1
    return reqs[i]
  end
  return init, request
end

-- summary.errors.status is wrk's count of answers with a status > 399 (4xx and 5xx).
function M.done(summary, latency, requests)
  io.write(string.format("requests/s %.0f, p50 %.3f ms, p99 %.3f ms, max %.3f ms, status>399 %d\n",
    summary.requests / (summary.duration / 1e6), latency:percentile(50) / 1000,
    latency:percentile(99) / 1000, latency.max / 1000, summary.errors.status))
end

return M
