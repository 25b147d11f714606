// The lazy tile cache (core/tile_cache.h) under Surface::CreateLazy: a world
// far larger than the budget queried at random from many threads equals the
// eager surface bit for bit with resident bytes inside budget + one tile;
// concurrent first requests load a tile once; a failing tile answers
// kUnavailable and recovers; evicted memory outlives the readers that may
// hold it. (The hit-path cost is a benchmark: bench/surface_bench.cc,
// many_tiles_random and lazy_many_tiles_random.)
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/heights_avx2.h"
#include "core/surface.h"
#include "core/tile_cache.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

// Hands out fresh copies of prepared tiles, so eviction really frees memory;
// each copy's owner records its destruction. Can be told to fail a tile or
// to be slow.
class TestProvider final : public TileProvider {
 public:
  explicit TestProvider(std::vector<std::optional<Tile>> tiles) : tiles_(std::move(tiles)) {}
  Result<Tile> Load(size_t i) const override {
    calls.fetch_add(1);
    if (delay_ms.load() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms.load()));
    if (int64_t(i) == fail_index.load()) return DataLoss(tiles_[i]->label() + ": cannot read image: test failure");
    const Tile& src = *tiles_[i];
    auto copy = std::shared_ptr<std::vector<uint8_t>>(
        new std::vector<uint8_t>(static_cast<const uint8_t*>(src.data()),
                                 static_cast<const uint8_t*>(src.data()) + src.byte_size()),
        [this](std::vector<uint8_t>* v) {
          destroyed.fetch_add(1);
          live_bytes.fetch_sub(v->size());
          delete v;
        });
    const int64_t live = live_bytes.fetch_add(copy->size()) + int64_t(copy->size());
    int64_t peak = peak_live_bytes.load();
    while (live > peak && !peak_live_bytes.compare_exchange_weak(peak, live)) {
    }
    const void* data = copy->data();
    return Tile(src.type(), src.width(), src.height(), std::move(copy), data, src.label());
  }
  std::string TileLabel(size_t i) const override { return tiles_[i] ? tiles_[i]->label() : "hole"; }

  mutable std::atomic<int> calls{0};
  mutable std::atomic<int> destroyed{0};
  mutable std::atomic<int64_t> live_bytes{0};
  mutable std::atomic<int64_t> peak_live_bytes{0};  // the most tile bytes alive at once
  std::atomic<int64_t> fail_index{-1};
  std::atomic<int> delay_ms{0};

 private:
  std::vector<std::optional<Tile>> tiles_;
};

struct World {
  SurfaceSpec spec;
  Surface eager;
  std::shared_ptr<TestProvider> provider;
  std::shared_ptr<TileCache> cache;
  Surface lazy;
  size_t tile_bytes = 0;
};

World MakeWorld(int tiles_per_side, int tile_size, size_t budget_tiles, uint64_t seed,
                std::vector<bool> missing = {}) {
  SurfaceSpec spec;
  spec.layout = Layout(tiles_per_side, tiles_per_side, tile_size, tile_size);
  spec.encoding.scale = 300.0;
  spec.encoding.offset = -10;
  spec.triangulation = Triangulation::kAlternating;
  const int64_t rows = WorldRows(spec.layout), cols = WorldCols(spec.layout);
  spec.frame = CentredFrame(rows, cols, 2.0, 1.5);
  std::mt19937_64 rng(seed);
  RawGrid grid = RandomGrid(SampleType::kU16, rows, cols, rng);
  auto tiles = CutIntoTiles(grid, SampleType::kU16, spec.layout, missing);
  std::vector<bool> present;
  for (const auto& t : tiles) present.push_back(t.has_value());
  auto eager = Surface::Create(spec, tiles);
  EXPECT_TRUE(eager.ok()) << eager.status().message();
  const size_t tile_bytes = size_t(tile_size) * size_t(tile_size) * 2;
  auto provider = std::make_shared<TestProvider>(std::move(tiles));
  auto cache = std::make_shared<TileCache>(budget_tiles * tile_bytes);
  auto lazy = Surface::CreateLazy(spec, SampleType::kU16, present, provider, cache);
  EXPECT_TRUE(lazy.ok()) << lazy.status().message();
  return World{spec, std::move(eager).value(), provider, cache, std::move(lazy).value(), tile_bytes};
}

Point2 RandomPoint(const Surface& s, std::mt19937_64& rng) {
  const Bounds b = s.bounds();
  // A little outside the world too, so out-of-bounds points are mixed in.
  std::uniform_real_distribution<double> ux(b.min_x - 2, b.max_x + 2), uz(b.min_z - 2, b.max_z + 2);
  return {ux(rng), uz(rng)};
}

TEST(CacheCoreTest, LargeWorldManyThreadsEqualsEagerWithinBudget) {
  // 64 tiles of 65 x 65 u16, budget = 4 tiles.
  World w = MakeWorld(8, 65, 4, 7);
  constexpr int kThreads = 4, kPointsPerThread = 200'000, kBatch = 1000;
  std::atomic<bool> done{false};
  std::atomic<size_t> max_resident{0};
  std::thread sampler([&] {
    while (!done.load()) {
      const size_t r = w.cache->stats().bytes_resident;
      size_t m = max_resident.load();
      while (r > m && !max_resident.compare_exchange_weak(m, r)) {
      }
      std::this_thread::yield();
    }
  });
  std::atomic<int64_t> mismatches{0}, checked{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937_64 rng(1000 + t);
      std::vector<Point2> pts(kBatch);
      std::vector<double> got(kBatch), want(kBatch);
      for (int done_points = 0; done_points < kPointsPerThread; done_points += kBatch) {
        // Mostly local walks (as real clients do), sometimes scattered.
        const bool scattered = (done_points / kBatch) % 4 == 0;
        Point2 p = RandomPoint(w.eager, rng);
        std::normal_distribution<double> step(0.0, 3.0);
        for (int i = 0; i < kBatch; ++i) {
          pts[size_t(i)] = scattered ? RandomPoint(w.eager, rng) : Point2{p.x + step(rng) * 10, p.z + step(rng) * 10};
        }
        w.lazy.Heights(pts, got);
        w.eager.Heights(pts, want);
        for (int i = 0; i < kBatch; ++i) {
          if (!SameAnswer(got[size_t(i)], want[size_t(i)])) mismatches.fetch_add(1);
        }
        // Single-point paths too.
        for (int i = 0; i < 20; ++i) {
          const Point2 q = pts[size_t(i * 37 % kBatch)];
          const HeightQuery a = w.lazy.Height(q.x, q.z), b = w.eager.Height(q.x, q.z);
          if (a.status != b.status || !SameAnswer(a.height, b.height)) mismatches.fetch_add(1);
          const SurfaceQuery sa = w.lazy.SurfaceAt(q.x, q.z), sb = w.eager.SurfaceAt(q.x, q.z);
          if (sa.status != sb.status || !SameAnswer(sa.normal[1], sb.normal[1])) mismatches.fetch_add(1);
          const CellPoint c = w.eager.Locate(q.x, q.z);
          if (c.status == QueryStatus::kOk) {
            CellHeights ca{}, cb{};
            const bool oa = w.lazy.CellCorners(c.row, c.col, &ca), ob = w.eager.CellCorners(c.row, c.col, &cb);
            if (oa != ob || !SameAnswer(ca.a, cb.a) || !SameAnswer(ca.d, cb.d)) mismatches.fetch_add(1);
            const auto va = w.lazy.VertexHeight(c.row, c.col), vb = w.eager.VertexHeight(c.row, c.col);
            if (va.has_value() != vb.has_value() || (va && !SameAnswer(*va, *vb))) mismatches.fetch_add(1);
          }
        }
        checked.fetch_add(kBatch);
      }
    });
  }
  for (auto& t : threads) t.join();
  done = true;
  sampler.join();
  const TileCache::Stats st = w.cache->stats();
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_EQ(checked.load(), int64_t(kThreads) * kPointsPerThread);
  EXPECT_LE(max_resident.load(), w.cache->budget_bytes() + w.tile_bytes);
  EXPECT_LE(st.bytes_resident, w.cache->budget_bytes());
  EXPECT_GT(st.evictions, 0u);
  EXPECT_EQ(st.misses, uint64_t(w.provider->calls.load()));
  EXPECT_EQ(st.loads, st.misses);  // nothing failed
  EXPECT_EQ(st.load_failures, 0u);
  EXPECT_GT(st.hits, 0u);
  // Every successful load is resident, evicted, or (never) lost.
  EXPECT_EQ(st.loads, st.evictions + st.bytes_resident / w.tile_bytes);
  w.cache->Reclaim();  // no reader is active now: every evicted tile is freed
  EXPECT_EQ(w.cache->stats().bytes_retired, 0u);
  EXPECT_EQ(w.provider->live_bytes.load(), int64_t(w.cache->stats().bytes_resident));
  std::printf("[ stats    ] hits %llu misses %llu evictions %llu max resident %zu (budget %zu, tile %zu)\n",
              (unsigned long long)st.hits, (unsigned long long)st.misses, (unsigned long long)st.evictions,
              max_resident.load(), w.cache->budget_bytes(), w.tile_bytes);
}

TEST(CacheCoreTest, ConcurrentFirstRequestsLoadOnce) {
  World w = MakeWorld(2, 17, 4, 11);
  w.provider->delay_ms = 50;
  constexpr int kThreads = 8;
  std::atomic<int> ready{0};
  std::vector<HeightQuery> answers(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ready.fetch_add(1);
      while (ready.load() < kThreads) {
      }
      answers[size_t(t)] = w.lazy.Height(w.eager.bounds().min_x + 1.0, w.eager.bounds().max_z - 1.0);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(w.provider->calls.load(), 1);
  const HeightQuery want = w.eager.Height(w.eager.bounds().min_x + 1.0, w.eager.bounds().max_z - 1.0);
  for (const HeightQuery& a : answers) {
    EXPECT_EQ(a.status, QueryStatus::kOk);
    EXPECT_TRUE(SameAnswer(a.height, want.height));
  }
  EXPECT_EQ(w.cache->stats().misses, 1u);
}

TEST(CacheCoreTest, ConcurrentRequestsOnAFailingTileShareOneFailedLoad) {
  // A slow failing load (a tile on a disk that times out): the requests that
  // waited on it answer with its failure rather than each loading in turn
  // (8 x 100 ms here); a request after that tries again.
  World w = MakeWorld(2, 17, 4, 11);
  w.provider->delay_ms = 100;
  w.provider->fail_index = 0;
  const double x = w.eager.bounds().min_x + 1.0, z = w.eager.bounds().max_z - 1.0;  // tile (0, 0)
  constexpr int kThreads = 8;
  std::atomic<int> ready{0};
  std::vector<HeightQuery> answers(kThreads);
  std::vector<std::string> reported(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ready.fetch_add(1);
      while (ready.load() < kThreads) {
      }
      TileFailureScope scope;
      answers[size_t(t)] = w.lazy.Height(x, z);
      if (scope.failed()) reported[size_t(t)] = scope.first().message();
    });
  }
  for (auto& t : threads) t.join();
  // 1 here; a thread descheduled past the first load's end would try again.
  EXPECT_LT(w.provider->calls.load(), kThreads / 2) << "each waiting request loaded the tile again";
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(answers[size_t(t)].status, QueryStatus::kUnavailable) << t;
    EXPECT_NE(reported[size_t(t)].find("test failure"), std::string::npos) << t << ": " << reported[size_t(t)];
  }
  const int calls = w.provider->calls.load();
  w.provider->fail_index = -1;  // the file is back: the next request loads it
  EXPECT_EQ(w.lazy.Height(x, z).status, QueryStatus::kOk);
  EXPECT_EQ(w.provider->calls.load(), calls + 1);
}

TEST(CacheCoreTest, FailingTileIsUnavailableAndRecovers) {
  // Tile (0, 1) of a 2 x 2 world fails to load; (1, 1) is a hole.
  World w = MakeWorld(2, 17, 8, 13, {false, false, false, true});
  w.provider->fail_index = 1;
  const Bounds b = w.eager.bounds();
  const Point2 in_failed{b.max_x - 3.0, b.max_z - 3.0};  // north-east: tile (0, 1)
  const Point2 in_good{b.min_x + 3.0, b.max_z - 3.0};    // north-west: tile (0, 0)
  const Point2 in_hole{b.max_x - 3.0, b.min_z + 3.0};    // south-east: the hole
  {
    TileFailureScope scope;
    EXPECT_EQ(w.lazy.Height(in_failed.x, in_failed.z).status, QueryStatus::kUnavailable);
    ASSERT_TRUE(scope.failed());
    EXPECT_NE(scope.first().message().find("r0_c1"), std::string::npos) << scope.first().message();
  }
  {
    TileFailureScope scope;
    EXPECT_EQ(w.lazy.Height(in_good.x, in_good.z).status, QueryStatus::kOk);
    EXPECT_EQ(w.lazy.Height(in_hole.x, in_hole.z).status, QueryStatus::kNoData);
    EXPECT_FALSE(scope.failed());
  }
  {
    // A batch: NaN on the failed tile, answers elsewhere, one failure reported
    // however many points hit it (the query does not retry a failed tile).
    TileFailureScope scope;
    std::vector<Point2> pts = {in_good, in_failed, in_failed, in_good, in_hole};
    std::vector<double> out(pts.size());
    const int calls_before = w.provider->calls.load();
    w.lazy.Heights(pts, out);
    EXPECT_EQ(w.provider->calls.load(), calls_before + 1);
    EXPECT_TRUE(std::isnan(out[1]) && std::isnan(out[2]) && std::isnan(out[4]));
    EXPECT_TRUE(SameAnswer(out[0], w.eager.Height(in_good.x, in_good.z).height));
    EXPECT_EQ(scope.count(), 1u);
    EXPECT_EQ(w.lazy.SurfaceAt(in_failed.x, in_failed.z).status, QueryStatus::kUnavailable);
  }
  EXPECT_GE(w.cache->stats().load_failures, 3u);
  w.provider->fail_index = -1;  // the file is back
  const HeightQuery q = w.lazy.Height(in_failed.x, in_failed.z);
  EXPECT_EQ(q.status, QueryStatus::kOk);
  EXPECT_TRUE(SameAnswer(q.height, w.eager.Height(in_failed.x, in_failed.z).height));
}

TEST(CacheCoreTest, EvictedTileOutlivesReadersInASection) {
  // Budget of one tile: every load evicts the previous tile.
  World w = MakeWorld(2, 17, 1, 17);
  const Bounds b = w.eager.bounds();
  const Point2 nw{b.min_x + 3.0, b.max_z - 3.0}, ne{b.max_x - 3.0, b.max_z - 3.0}, sw{b.min_x + 3.0, b.min_z + 3.0};
  std::mutex mu;
  std::condition_variable cv;
  int stage = 0;
  auto wait_for = [&](int s) {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait(lock, [&] { return stage >= s; });
  };
  auto advance = [&](int s) {
    std::lock_guard<std::mutex> lock(mu);
    stage = s;
    cv.notify_all();
  };
  std::thread reader([&] {
    ReadSection section;  // holds whatever it has seen until it leaves
    EXPECT_EQ(w.lazy.Height(nw.x, nw.z).status, QueryStatus::kOk);  // loads tile (0, 0)
    advance(1);
    wait_for(2);
    // The tile was evicted meanwhile, but not freed: this thread might still
    // hold its samples.
    EXPECT_EQ(w.provider->destroyed.load(), 0);
    advance(3);
    wait_for(4);
  });
  wait_for(1);
  EXPECT_EQ(w.lazy.Height(ne.x, ne.z).status, QueryStatus::kOk);  // loads (0, 1), evicts (0, 0)
  EXPECT_GE(w.cache->stats().evictions, 1u);
  EXPECT_GT(w.cache->stats().bytes_retired, 0u);
  advance(2);
  wait_for(3);
  w.cache->Reclaim();
  EXPECT_EQ(w.provider->destroyed.load(), 0);  // the reader is still inside its section
  advance(4);
  reader.join();
  // The reader has left: the next load (or a Reclaim) frees what it held back.
  EXPECT_EQ(w.lazy.Height(sw.x, sw.z).status, QueryStatus::kOk);  // loads (1, 0), evicts (0, 1)
  w.cache->Reclaim();
  EXPECT_EQ(w.provider->destroyed.load(), 2);
  EXPECT_EQ(w.cache->stats().bytes_retired, 0u);
  EXPECT_EQ(w.provider->live_bytes.load(), int64_t(w.tile_bytes));
}

// One batch that walks the whole world: the tiles it evicts on the way are
// freed as it goes (its read section moves on at each tile switch), not kept
// until the batch ends. Before, one such request held the whole world.
TEST(CacheCoreTest, OneBatchThroughTheWorldPinsAtMostTheBudget) {
  World w = MakeWorld(6, 33, 2, 23);  // 36 tiles, budget 2
  std::vector<Point2> pts;
  const Bounds b = w.eager.bounds();
  const double dx = (b.max_x - b.min_x) / 6, dz = (b.max_z - b.min_z) / 6;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      for (int k = 0; k < 5; ++k) pts.push_back({b.min_x + (c + 0.2 + 0.1 * k) * dx, b.max_z - (r + 0.5) * dz});
    }
  }
  std::vector<double> got(pts.size()), want(pts.size());
  w.lazy.Heights(pts, got);
  w.eager.Heights(pts, want);
  for (size_t i = 0; i < pts.size(); ++i) ASSERT_TRUE(SameAnswer(got[i], want[i])) << i;
  EXPECT_EQ(w.provider->calls.load(), 36);
  // Budget (2) + the tile being loaded + one evicted but not yet reclaimed.
  EXPECT_LE(w.provider->peak_live_bytes.load(), int64_t(4 * w.tile_bytes));
  EXPECT_LE(w.cache->stats().bytes_retired, 2 * w.tile_bytes);
}

// A tile read by the vector batch kernel (which reads the slots itself, not
// through LazyTiles::Get) is used as far as the LRU and the hit count go.
TEST(CacheCoreTest, TilesReadByEitherBatchKernelCountAsRecentlyUsed) {
  for (const bool vector : {true, false}) {
    SCOPED_TRACE(vector ? "vector kernel" : "scalar kernel");
    if (vector && !detail::VectorBatchKernelActive()) continue;
    detail::SetVectorBatchKernel(vector);
    World w = MakeWorld(2, 33, 2, 31);  // tiles 0 1 / 2 3, budget 2
    const Bounds b = w.eager.bounds();
    const double dx = (b.max_x - b.min_x) / 2, dz = (b.max_z - b.min_z) / 2;
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> inside(0.05, 0.95);
    auto points_in = [&](int tile_row, int tile_col, int count) {
      std::vector<Point2> pts;
      for (int i = 0; i < count; ++i) {
        pts.push_back({b.min_x + (tile_col + inside(rng)) * dx, b.max_z - (tile_row + inside(rng)) * dz});
      }
      return pts;
    };
    auto ask = [&](const std::vector<Point2>& pts) {
      std::vector<double> got(pts.size()), want(pts.size());
      w.lazy.Heights(pts, got);
      w.eager.Heights(pts, want);
      for (size_t i = 0; i < pts.size(); ++i) ASSERT_TRUE(SameAnswer(got[i], want[i])) << i;
    };
    ask(points_in(0, 1, 8));  // loads tile 1
    ask(points_in(0, 0, 8));  // loads tile 0: tile 1 is now the least recently used
    const uint64_t hits_before = w.cache->stats().hits;
    ask(points_in(0, 1, 1024));  // tile 1 again, resident: two chunks of 512
    EXPECT_EQ(w.cache->stats().hits - hits_before, 1u) << "one hit a tile switch, across the chunks too";
    EXPECT_EQ(w.provider->calls.load(), 2);
    ask(points_in(1, 0, 8));  // loads tile 2: the budget evicts tile 0, not tile 1
    EXPECT_TRUE(w.lazy.lazy_tiles()->resident(1));
    EXPECT_FALSE(w.lazy.lazy_tiles()->resident(0));
    EXPECT_TRUE(w.lazy.lazy_tiles()->resident(2));
  }
  detail::SetVectorBatchKernel(true);
}

TEST(CacheCoreTest, DestroyingALazySurfaceReleasesItsTiles) {
  std::shared_ptr<TileCache> cache;
  std::shared_ptr<TestProvider> provider;
  {
    World w = MakeWorld(2, 17, 8, 19);
    cache = w.cache;
    provider = w.provider;
    const Bounds b = w.eager.bounds();
    EXPECT_EQ(w.lazy.Height(b.min_x + 1, b.max_z - 1).status, QueryStatus::kOk);
    EXPECT_GT(cache->stats().bytes_resident, 0u);
  }
  EXPECT_EQ(cache->stats().bytes_resident, 0u);
  EXPECT_EQ(provider->live_bytes.load(), 0);
}

TEST(CacheCoreTest, SeamMismatchOnLoadIsRefused) {
  SurfaceSpec spec;
  spec.layout = Layout(1, 2, 5, 5);
  spec.frame = CentredFrame(5, 9, 1.0, 1.0);
  std::vector<std::optional<Tile>> tiles;
  tiles.push_back(MakeTile(SampleType::kU16, 5, 5, std::vector<double>(25, 100.0), "west.png"));
  tiles.push_back(MakeTile(SampleType::kU16, 5, 5, std::vector<double>(25, 200.0), "east.png"));
  auto provider = std::make_shared<TestProvider>(tiles);
  auto cache = std::make_shared<TileCache>(1 << 20);
  auto lazy = Surface::CreateLazy(spec, SampleType::kU16, {true, true}, provider, cache);
  ASSERT_TRUE(lazy.ok());
  EXPECT_EQ(lazy->Height(-3.0, 0.0).status, QueryStatus::kOk);  // west loads alone
  TileFailureScope scope;
  EXPECT_EQ(lazy->Height(3.0, 0.0).status, QueryStatus::kUnavailable);
  ASSERT_TRUE(scope.failed());
  EXPECT_NE(scope.first().message().find("west.png and east.png disagree"), std::string::npos)
      << scope.first().message();
}

}  // namespace
}  // namespace terrain::testing
