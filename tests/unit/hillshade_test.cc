// core/hillshade.h on planes, against values worked out by hand.
//
// The surface: 5 x 5 samples one unit apart, centred, so x and z run from -2
// to 2 and sample (i, j) is at x = -2 + j, z = 2 - i (row 0 north). A plane's
// heights are reproduced exactly by any triangulation, so every pixel centre
// has the plane's height. Over the surface's own bounds a 4 x 4 image has
// one-unit pixels (centres at -1.5, -0.5, 0.5, 1.5) and central differences
// give the plane's gradient exactly; the border pixels' outer neighbours fall
// outside the terrain and their one-sided differences give it too.
//
// The shading rule: normal n = (-dh/dx, 1, -dh/dz) / |.|, light direction
// L = (sin az cos alt, sin alt, cos az cos alt) (x east, z north), shade =
// max(0, n . L); grey = round(255 * shade).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/hillshade.h"
#include "core/surface.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

Surface MakePlane(const std::function<double(double x, double z)>& h) {
  std::vector<double> heights;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) heights.push_back(h(-2.0 + j, 2.0 - i));
  }
  SurfaceSpec spec;
  spec.layout = Layout(1, 1, 5, 5);
  spec.frame = CentredFrame(5, 5, 1.0, 1.0);
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kF32, 5, 5, heights, "plane.r32"));
  Result<Surface> s = Surface::Create(spec, std::move(tiles));
  EXPECT_TRUE(s.ok()) << s.status().message();
  return std::move(s).value();
}

struct Rgba {
  int r, g, b, a;
  bool operator==(const Rgba&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Rgba& p) {
  return os << "(" << p.r << ", " << p.g << ", " << p.b << ", " << p.a << ")";
}

Rgba At(const std::vector<uint8_t>& rgba, int width, int row, int col) {
  const uint8_t* p = &rgba[size_t(row * width + col) * 4];
  return {p[0], p[1], p[2], p[3]};
}

// Every pixel of a width x height image is `want`.
void ExpectAll(const std::vector<uint8_t>& rgba, int width, int height, Rgba want) {
  ASSERT_EQ(rgba.size(), size_t(width * height) * 4);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) EXPECT_EQ(At(rgba, width, r, c), want) << "pixel row " << r << " col " << c;
  }
}

std::vector<uint8_t> Shade(const Surface& s, Light light, bool tint = false, MetricScale metric = {}) {
  return ShadeRelief(s, s.bounds(), 4, 4, light, metric, tint);
}

TEST(Hillshade, LevelPlaneIsLitBySinAltitude) {
  const Surface s = MakePlane([](double, double) { return 3.0; });
  // n = (0, 1, 0): shade = sin(alt), whatever the azimuth.
  ExpectAll(Shade(s, {315, 90}), 4, 4, {255, 255, 255, 255});
  // 255 * sin 45 = 255 * 0.70711 = 180.31
  ExpectAll(Shade(s, {315, 45}), 4, 4, {180, 180, 180, 255});
  ExpectAll(Shade(s, {123, 45}), 4, 4, {180, 180, 180, 255});
  // A light on the horizon leaves a level plane black, but still opaque.
  ExpectAll(Shade(s, {315, 0}), 4, 4, {0, 0, 0, 255});
}

TEST(Hillshade, PlaneFacingTheLightIsBrighterThanOneFacingAway) {
  // h = x rises to the east: n = (-1, 1, 0) / sqrt 2, facing west.
  const Surface east_up = MakePlane([](double x, double) { return x; });
  const Surface west_up = MakePlane([](double x, double) { return -x; });
  // Light from the west at 45 degrees: L = (-1, 1, 0) / sqrt 2 = n, shade 1.
  ExpectAll(Shade(east_up, {270, 45}), 4, 4, {255, 255, 255, 255});
  // The other plane's n = (1, 1, 0) / sqrt 2 is at right angles to L: 0.
  ExpectAll(Shade(west_up, {270, 45}), 4, 4, {0, 0, 0, 255});
  // From the east it is the other way round.
  ExpectAll(Shade(east_up, {90, 45}), 4, 4, {0, 0, 0, 255});
  ExpectAll(Shade(west_up, {90, 45}), 4, 4, {255, 255, 255, 255});
  // From the north-west (the default): L = (-1/2, sqrt 2/2, 1/2);
  // n . L = (1/2 + sqrt 2/2) / sqrt 2 = 0.85355 -> 217.66 facing west,
  //         (-1/2 + sqrt 2/2) / sqrt 2 = 0.14645 -> 37.34 facing east.
  ExpectAll(Shade(east_up, {315, 45}), 4, 4, {218, 218, 218, 255});
  ExpectAll(Shade(west_up, {315, 45}), 4, 4, {37, 37, 37, 255});
}

TEST(Hillshade, RowsRunSouthAndZIsNorth) {
  // h = -z rises to the south, so it faces north: n = (0, 1, 1) / sqrt 2.
  const Surface south_up = MakePlane([](double, double z) { return -z; });
  const Surface north_up = MakePlane([](double, double z) { return z; });
  // Light from the north at 45 degrees: L = (0, 1, 1) / sqrt 2.
  ExpectAll(Shade(south_up, {0, 45}), 4, 4, {255, 255, 255, 255});
  ExpectAll(Shade(north_up, {0, 45}), 4, 4, {0, 0, 0, 255});
  ExpectAll(Shade(north_up, {180, 45}), 4, 4, {255, 255, 255, 255});
}

TEST(Hillshade, GradientsAreInMetres) {
  // h = 2x: slope 2 per local unit. n = (-2, 1, 0) / sqrt 5; with light from
  // the west at 45 degrees n . L = 3 / sqrt 10 = 0.94868 -> 241.91.
  const Surface s = MakePlane([](double x, double) { return 2 * x; });
  ExpectAll(Shade(s, {270, 45}), 4, 4, {242, 242, 242, 255});
  // Two metres per unit along x: slope 1 per metre, n = L, shade 1.
  ExpectAll(Shade(s, {270, 45}, false, MetricScale{2.0, 1.0}), 4, 4, {255, 255, 255, 255});
  // The z scale does not matter to a plane with no z slope.
  ExpectAll(Shade(s, {270, 45}, false, MetricScale{1.0, 7.0}), 4, 4, {242, 242, 242, 255});
}

TEST(Hillshade, NoNeighboursMeansLevel) {
  // A 1 x 1 image of the whole terrain: its pixel centre (0, 0) has height,
  // its neighbours (4 units away) are outside, so the pixel is shaded as if
  // level: 255 * sin 45 -> 180, not the 255 the slope would give.
  const Surface s = MakePlane([](double x, double) { return x; });
  ExpectAll(ShadeRelief(s, s.bounds(), 1, 1, {270, 45}, {}, false), 1, 1, {180, 180, 180, 255});
}

TEST(Hillshade, TransparentWhereThereIsNoData) {
  const Surface s = MakePlane([](double, double) { return 1.0; });
  // An 8 x 8 image of x, z in [-4, 4]: pixel centres at -3.5 ... 3.5, so the
  // middle four rows and columns (centres within +-1.5) are on the terrain.
  const std::vector<uint8_t> rgba = ShadeRelief(s, Bounds{-4, 4, -4, 4}, 8, 8, {315, 90}, {}, false);
  ASSERT_EQ(rgba.size(), size_t(8 * 8 * 4));
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) {
      const bool on = r >= 2 && r < 6 && c >= 2 && c < 6;
      const Rgba want = on ? Rgba{255, 255, 255, 255} : Rgba{0, 0, 0, 0};
      EXPECT_EQ(At(rgba, 8, r, c), want) << "row " << r << " col " << c;
    }
  }
  // Nothing of the terrain at all: all transparent.
  ExpectAll(ShadeRelief(s, Bounds{10, 11, 10, 11}, 3, 2, {315, 45}, {}, true), 3, 2, {0, 0, 0, 0});
}

TEST(Hillshade, ElevationTint) {
  // A level plane: min = max height, t = 0, the lowest stop (58, 110, 64);
  // light from overhead, shade 1, k = 0.3 + 0.7 = 1.
  const Surface level = MakePlane([](double, double) { return 5.0; });
  ExpectAll(Shade(level, {315, 90}, true), 4, 4, {58, 110, 64, 255});
  // Light on the horizon: k = 0.3 -> (17.4, 33, 19.2).
  ExpectAll(Shade(level, {315, 0}, true), 4, 4, {17, 33, 19, 255});

  // h = x + 2, from 0 to 4: overhead light on slope 1, shade = 1 / sqrt 2,
  // k = 0.3 + 0.7 / sqrt 2 = 0.794975.
  const Surface ramp = MakePlane([](double x, double) { return x + 2; });
  const std::vector<uint8_t> rgba = Shade(ramp, {0, 90}, true);
  for (int r = 0; r < 4; ++r) {
    // Column 0, x = -1.5: h = 0.5, t = 0.125, halfway from (58, 110, 64) to
    // (122, 158, 84): (90, 134, 74) * k = (71.55, 106.53, 58.83).
    EXPECT_EQ(At(rgba, 4, r, 0), (Rgba{72, 107, 59, 255}));
    // Column 3, x = 1.5: h = 3.5, t = 0.875, u = 0.125 / 0.17 = 0.73529 from
    // (150, 112, 80) to (205, 200, 195): (190.44, 176.71, 164.56) * k =
    // (151.40, 140.48, 130.82).
    EXPECT_EQ(At(rgba, 4, r, 3), (Rgba{151, 140, 131, 255}));
  }
}

}  // namespace
}  // namespace terrain::testing
