// Benchmarks of the geometry queries: Place (radius 0, and a disc of 5 cells),
// CastRay (short rays of about 10 cells, and rays across the whole world) and
// Profile (a path across the world, spaced and exact), on a 4097 x 4097 u16
// world of 16 x 16 tiles of 257 (32 MiB) with smooth synthetic relief.
// items/s counts placements, rays or profile samples.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <vector>

#include "core/placement.h"
#include "core/profile.h"
#include "core/raycast.h"
#include "core/surface.h"

namespace {

using terrain::Surface;

constexpr int kTiles = 16, kTileSize = 257;
constexpr double kHalf = 0.5 * kTiles * (kTileSize - 1);  // world half-extent, cells of 1 m

// Rolling hills up to ~600 m: smooth, so rays graze and discs see slopes.
uint16_t Relief(int64_t row, int64_t col) {
  const double x = double(col) / 97.0, z = double(row) / 131.0;
  return uint16_t(30000 + 9000 * std::sin(x) * std::cos(z) + 3000 * std::sin(3.1 * x + 1.7 * z));
}

const Surface& World() {
  static const Surface world = [] {
    terrain::SurfaceSpec spec;
    spec.layout = {kTiles, kTiles, kTileSize, kTileSize};
    spec.frame = {-kHalf, kHalf, 1.0, 1.0};
    spec.encoding.scale = 0.02;  // u16 -> metres
    spec.encoding.normalize = false;
    std::vector<std::optional<terrain::Tile>> tiles;
    for (int tr = 0; tr < kTiles; ++tr) {
      for (int tc = 0; tc < kTiles; ++tc) {
        std::vector<uint16_t> s(size_t(kTileSize) * kTileSize);
        for (int i = 0; i < kTileSize; ++i) {
          for (int j = 0; j < kTileSize; ++j) {
            s[size_t(i) * kTileSize + j] = Relief(int64_t(tr) * (kTileSize - 1) + i, int64_t(tc) * (kTileSize - 1) + j);
          }
        }
        tiles.push_back(terrain::Tile::FromVector(terrain::SampleType::kU16, kTileSize, kTileSize, std::move(s), "relief"));
      }
    }
    auto r = Surface::Create(spec, std::move(tiles));
    if (!r.ok()) {
      std::fprintf(stderr, "%s\n", r.status().message().c_str());
      std::abort();
    }
    return std::move(r).value();
  }();
  return world;
}

void BM_Place(benchmark::State& state) {
  const Surface& world = World();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-kHalf + 10, kHalf - 10);
  std::vector<terrain::PlacementRequest> requests(4096);
  for (auto& r : requests) {
    r.x = u(rng);
    r.z = u(rng);
    r.radius = double(state.range(0));
    r.align_to_normal = true;
  }
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(terrain::Place(world, requests[i++ % requests.size()]));
  }
  state.SetItemsProcessed(int64_t(state.iterations()));
}
BENCHMARK(BM_Place)->Arg(0)->Arg(5)->ArgName("radius_cells");

void BM_Raycast(benchmark::State& state) {
  const Surface& world = World();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-kHalf + 20, kHalf - 20), angle(0, 2 * M_PI);
  const bool across = state.range(0) != 0;
  std::vector<terrain::Ray> rays(4096);
  for (auto& r : rays) {
    const double a = angle(rng);
    if (across) {
      // From outside the west or south edge, 700 m up, slowly descending
      // across the whole world: most cross thousands of cells, some hit.
      r.origin = {-kHalf - 50, 700.0, u(rng)};
      r.direction = {std::cos(a * 0.2), -0.02, std::sin(a * 0.2) * 0.3};
    } else {
      // From 5 m above the ground, looking down at 45 degrees: hit within ~10 cells.
      const double x = u(rng), z = u(rng);
      r.origin = {x, world.Height(x, z).height + 5.0, z};
      r.direction = {std::cos(a), -1.0, std::sin(a)};
    }
  }
  size_t i = 0, hits = 0;
  for (auto _ : state) {
    const terrain::RayHit h = terrain::CastRay(world, rays[i++ % rays.size()]);
    hits += h.hit;
    benchmark::DoNotOptimize(h);
  }
  state.SetItemsProcessed(int64_t(state.iterations()));
  state.counters["hit_fraction"] = double(hits) / double(std::max<size_t>(1, state.iterations()));
}
BENCHMARK(BM_Raycast)->Arg(0)->Arg(1)->ArgName("world_crossing");

// A zig-zag path of 8 legs across the world, sampled every 0.7 m (about 20 000
// samples), or exactly (every cell edge and diagonal crossed: about 64 000).
void BM_Profile(benchmark::State& state) {
  const Surface& world = World();
  std::vector<terrain::Point2> path;
  for (int i = 0; i <= 8; ++i) path.push_back({-kHalf + 1 + i * (2 * kHalf - 2) / 8, (i % 2 ? 1 : -1) * 0.9 * kHalf});
  terrain::ProfileRequest r;
  r.path = path;
  const bool exact = state.range(0) != 0;
  r.exact = exact;
  r.spacing = exact ? 50.0 : 0.7;
  r.max_samples = 1 << 22;
  size_t samples = 0;
  for (auto _ : state) {
    const auto out = terrain::Profile(world, r);
    if (!out.ok()) {
      state.SkipWithError(out.status().message().c_str());
      break;
    }
    samples += out->size();
    benchmark::DoNotOptimize(out->data());
  }
  state.SetItemsProcessed(int64_t(samples));
}
BENCHMARK(BM_Profile)->Arg(0)->Arg(1)->ArgName("exact")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
