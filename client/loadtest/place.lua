-- OBJECTS=100 RADIUS=0 wrk -t2 -c8 -d10s -s client/loadtest/place.lua http://127.0.0.1:8080
-- POST /v1/terrains/$TERRAIN/place with $OBJECTS objects (radius $RADIUS, aligned to the normal).
package.path = (debug.getinfo(1, "S").source:match("@?(.*/)") or "./") .. "?.lua;" .. package.path
local common = require("common")
local body

function init(args)
  local radius = tonumber(os.getenv("RADIUS") or "0")
  local parts = {}
  for k, p in ipairs(common.points(tonumber(os.getenv("OBJECTS") or "100"))) do
    parts[k] = string.format('{"id":%d,"x":%.3f,"z":%.3f,"radius":%g,"align":"normal"}', k, p[1], p[2], radius)
  end
  body = '{"objects":[' .. table.concat(parts, ",") .. "]}"
end

function request()
  return wrk.format("POST", "/v1/terrains/" .. common.terrain .. "/place",
                    { ["Content-Type"] = "application/json" }, body)
end

done = common.done
