-- wrk -t2 -c16 -d10s -s client/loadtest/height.lua http://127.0.0.1:8080
-- Single-point GET /v1/terrains/$TERRAIN/height at 4096 random in-bounds points.
package.path = (debug.getinfo(1, "S").source:match("@?(.*/)") or "./") .. "?.lua;" .. package.path
local common = require("common")

init, request = common.cycling(common.points, function(p)
  return wrk.format("GET", string.format("/v1/terrains/%s/height?x=%.3f&z=%.3f", common.terrain, p[1], p[2]))
end)

done = common.done
