-- wrk -s point_get.lua: GET {BENCH_PATH}?x=X&z=Z over 4096 random in-bounds points
-- (default path /v1/terrains/demo/height). The baseline server gets the same requests.
package.path = (os.getenv("BENCH_HTTP_DIR") or ".") .. "/?.lua;" .. package.path
local common = require("common")

local path = os.getenv("BENCH_PATH") or "/v1/terrains/demo/height"

init, request = common.cycling(function(p)
  return wrk.format("GET", string.format("%s?x=%.3f&z=%.3f", path, p[1], p[2]))
end)

done = common.done
