-- POINTS=1000 wrk -t2 -c8 -d10s -s client/loadtest/heights_json.lua http://127.0.0.1:8080
-- Batch POST /v1/terrains/$TERRAIN/heights, JSON {"points": [[x, z], ...]} of $POINTS points.
package.path = (debug.getinfo(1, "S").source:match("@?(.*/)") or "./") .. "?.lua;" .. package.path
local common = require("common")
local body

function init(args)
  local parts = {}
  for k, p in ipairs(common.points(tonumber(os.getenv("POINTS") or "1000"))) do
    parts[k] = string.format("[%.3f,%.3f]", p[1], p[2])
  end
  body = '{"points":[' .. table.concat(parts, ",") .. "]}"
end

function request()
  return wrk.format("POST", "/v1/terrains/" .. common.terrain .. "/heights",
                    { ["Content-Type"] = "application/json" }, body)
end

done = common.done
