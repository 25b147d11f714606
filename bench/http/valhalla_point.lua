-- wrk -s valhalla_point.lua: POST /height {"shape":[{"lat":..,"lon":..}]}, one random
-- in-bounds point per request (4096 of them). BENCH_BOUNDS is MIN_LON,MAX_LON,MIN_LAT,MAX_LAT.
package.path = (os.getenv("BENCH_HTTP_DIR") or ".") .. "/?.lua;" .. package.path
local common = require("common")

local threads = {}

function setup(thread)
  threads[#threads + 1] = thread
end

local headers = { ["Content-Type"] = "application/json" }
init, request = common.cycling(function(p)
  return wrk.format("POST", "/height", headers, string.format('{"shape":[{"lat":%.6f,"lon":%.6f}]}', p[2], p[1]))
end)

function response(status, headers, body)
  -- A tile Valhalla cannot read answers 200 with null heights: count that as an error.
  if status == 200 and string.find(body, "null", 1, true) then
    wrk.thread:set("nulls", (wrk.thread:get("nulls") or 0) + 1)
  end
end

function done(summary, latency, requests)
  local nulls = 0
  for _, t in ipairs(threads) do nulls = nulls + (t:get("nulls") or 0) end
  io.write(string.format("NULLS %d\n", nulls))
  common.done(summary, latency, requests)
end
