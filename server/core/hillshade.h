// Shaded relief: a surface's heights on a pixel grid, lit by a distant light.
//
// The geometry behind GET /v1/terrains/{name}/hillshade.png (API.md section
// 6): the HTTP layer parses the query and encodes the PNG; this lays out the
// samples, takes the gradients and shades them. No HTTP, JSON or image library.
#pragma once

#include <cstdint>
#include <vector>

#include "core/surface.h"

namespace terrain {

// A light at infinity, in degrees: azimuth clockwise from north (0 north,
// 90 east), altitude above the horizon (0 to 90).
struct Light {
  double azimuth_deg = 315;
  double altitude_deg = 45;
};

// width x height pixels covering `box`, row 0 along its north edge (max_z),
// column 0 along its west edge (min_x), each pixel sampled at its centre.
// Returns width * height * 4 bytes of RGBA with straight alpha, row-major.
//
// Per pixel: the unit normal from central differences of the heights one
// pixel apart (one-sided next to a missing neighbour, level when both are
// missing), in metres (`metric`: metres per local unit, (1, 1) outside
// geographic grids); shade = max(0, normal . light direction). Grey is
// round(255 * shade); with `tint`, the elevation colour of the height's place
// between the surface's min and max height, times 0.3 + 0.7 * shade. A pixel
// with no height (outside the terrain, on a hole) is transparent black
// (0, 0, 0, 0); every other pixel is opaque.
std::vector<uint8_t> ShadeRelief(const Surface& surface, const Bounds& box, int width, int height, const Light& light,
                                 const MetricScale& metric, bool tint);

}  // namespace terrain
