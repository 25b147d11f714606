-- POINTS=100000 wrk -t2 -c4 -d10s -s client/loadtest/heights_binary.lua http://127.0.0.1:8080
-- Batch POST /v1/terrains/$TERRAIN/heights, binary: $POINTS little-endian float64 (x, z) pairs.
package.path = (debug.getinfo(1, "S").source:match("@?(.*/)") or "./") .. "?.lua;" .. package.path
local common = require("common")
local ffi = require("ffi")  -- wrk runs LuaJIT: ffi packs the doubles
local body

function init(args)
  local pts = common.points(tonumber(os.getenv("POINTS") or "100000"))
  local buf = ffi.new("double[?]", 2 * #pts)
  for k, p in ipairs(pts) do
    buf[2 * k - 2] = p[1]
    buf[2 * k - 1] = p[2]
  end
  body = ffi.string(buf, 16 * #pts)
end

function request()
  return wrk.format("POST", "/v1/terrains/" .. common.terrain .. "/heights",
                    { ["Content-Type"] = "application/octet-stream" }, body)
end

done = common.done
