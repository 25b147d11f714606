#include "core/hillshade.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>

namespace terrain {
namespace {

// The elevation tint: green lowlands, tan and brown slopes, white tops.
void Tint(double t, double rgb[3]) {
  static constexpr double kStops[][4] = {{0.00, 58, 110, 64},   {0.25, 122, 158, 84}, {0.50, 201, 184, 121},
                                         {0.75, 150, 112, 80},  {0.92, 205, 200, 195}, {1.00, 250, 250, 250}};
  t = std::clamp(t, 0.0, 1.0);
  for (size_t k = 1; k < std::size(kStops); ++k) {
    if (t <= kStops[k][0]) {
      const double u = (t - kStops[k - 1][0]) / (kStops[k][0] - kStops[k - 1][0]);
      for (int c = 0; c < 3; ++c) rgb[c] = kStops[k - 1][c + 1] + u * (kStops[k][c + 1] - kStops[k - 1][c + 1]);
      return;
    }
  }
  for (int c = 0; c < 3; ++c) rgb[c] = kStops[std::size(kStops) - 1][c + 1];
}

// The unit vector towards the light: x east, y up, z north.
std::array<double, 3> LightDirection(const Light& light) {
  const double az = light.azimuth_deg * M_PI / 180, alt = light.altitude_deg * M_PI / 180;
  return {std::sin(az) * std::cos(alt), std::sin(alt), std::cos(az) * std::cos(alt)};
}

// The heights at the pixel centres plus a one-pixel border (for the
// gradient): (cols + 2) x (rows + 2), row-major, row 0 north of the box;
// pixels are px x pz local units.
std::vector<double> SampleGrid(const Surface& surface, const Bounds& box, int64_t cols, int64_t rows, double px,
                               double pz) {
  const int64_t gw = cols + 2, gh = rows + 2;
  std::vector<Point2> points(size_t(gw * gh));
  for (int64_t r = 0; r < gh; ++r) {
    const double z = box.max_z - (double(r - 1) + 0.5) * pz;
    for (int64_t c = 0; c < gw; ++c) points[size_t(r * gw + c)] = {box.min_x + (double(c - 1) + 0.5) * px, z};
  }
  std::vector<double> h(points.size());
  surface.Heights(points, h);
  return h;
}

// The slope from the heights one step either side of h0: central
// differences, one-sided next to a missing neighbour, 0 when both are.
double Slope(double minus, double h0, double plus, double step) {
  if (std::isfinite(minus) && std::isfinite(plus)) return (plus - minus) / (2 * step);
  if (std::isfinite(plus)) return (plus - h0) / step;
  if (std::isfinite(minus)) return (h0 - minus) / step;
  return 0.0;
}

}  // namespace

std::vector<uint8_t> ShadeRelief(const Surface& surface, const Bounds& box, int width, int height, const Light& light,
                                 const MetricScale& metric, bool tint) {
  const int64_t cols = width, rows = height;
  const double px = (box.max_x - box.min_x) / double(cols), pz = (box.max_z - box.min_z) / double(rows);
  const int64_t gw = cols + 2;  // the sample grid's row length
  const std::vector<double> h = SampleGrid(surface, box, cols, rows, px, pz);

  const std::array<double, 3> to_light = LightDirection(light);
  const double hmin = surface.min_height(), hmax = surface.max_height();
  const double hspan = std::isfinite(hmax - hmin) && hmax > hmin ? hmax - hmin : 1.0;
  const double dx_m = px * metric.x, dz_m = pz * metric.z;  // the pixel in metres

  std::vector<uint8_t> rgba(size_t(cols * rows) * 4, 0);
  for (int64_t r = 0; r < rows; ++r) {
    for (int64_t c = 0; c < cols; ++c) {
      const size_t g = size_t((r + 1) * gw + (c + 1));
      const double h0 = h[g];
      if (!std::isfinite(h0)) continue;  // outside the terrain or a hole: transparent
      const double dhdx = Slope(h[g - 1], h0, h[g + 1], dx_m);
      // Rows run south: the row above (g - gw) is north, +z.
      const double dhdz = Slope(h[g + size_t(gw)], h0, h[g - size_t(gw)], dz_m);
      const double nx = -dhdx, ny = 1, nz = -dhdz;
      const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
      const double shade = std::max(0.0, (nx * to_light[0] + ny * to_light[1] + nz * to_light[2]) / len);
      uint8_t* out = &rgba[size_t(r * cols + c) * 4];
      if (tint) {
        double rgb[3];
        Tint((h0 - hmin) / hspan, rgb);
        const double k = 0.3 + 0.7 * shade;
        for (int i = 0; i < 3; ++i) out[i] = uint8_t(std::clamp(std::lround(rgb[i] * k), 0L, 255L));
      } else {
        const uint8_t v = uint8_t(std::clamp(std::lround(255 * shade), 0L, 255L));
        out[0] = out[1] = out[2] = v;
      }
      out[3] = 255;
    }
  }
  return rgba;
}

}  // namespace terrain
