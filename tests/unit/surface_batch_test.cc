// The batch path: Heights() over many points equals Height() point by point,
// bit for bit (NaN where there is no height), for every sample type and
// triangulation; and many threads querying one Surface at once get the same
// answers as one thread (the Surface is immutable and lock-free).
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <algorithm>
#include <random>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/heights_avx2.h"
#include "core/surface.h"
#include "unit/random_terrain.h"

namespace terrain::testing {
namespace {

struct BatchWorld {
  Surface surface;
  std::vector<Point2> points;
};

BatchWorld MakeBatchWorld(SampleType type, bool normalize, Triangulation tri, uint64_t seed) {
  SurfaceSpec spec;
  spec.layout = Layout(4, 3, 17, 9);
  spec.triangulation = tri;
  spec.encoding.normalize = normalize;
  spec.encoding.scale = 3.5;
  spec.encoding.offset = -20;
  const int64_t rows = WorldRows(spec.layout), cols = WorldCols(spec.layout);
  spec.frame = CentredFrame(rows, cols, 2.0, 1.5);
  std::mt19937_64 rng(seed);
  RawGrid grid = RandomGrid(type, rows, cols, rng);
  for (size_t i = 0; i < grid.raw.size(); i += 37) grid.raw[i] = type == SampleType::kF32 ? std::nan("") : 0;
  if (type != SampleType::kF32) spec.encoding.nodata = 0;
  std::vector<bool> missing(12, false);
  missing[5] = true;
  Result<Surface> s = Surface::Create(spec, CutIntoTiles(grid, type, spec.layout, missing));
  EXPECT_TRUE(s.ok()) << s.status().message();
  BatchWorld w{std::move(s).value(), {}};
  for (const QueryPoint& p : MakeQueryPoints(spec, rows, cols, rng, 200)) w.points.push_back({p.x, p.z});
  // Invalid input mixed in.
  w.points.push_back({std::nan(""), 0});
  w.points.push_back({0, INFINITY});
  w.points.push_back({1e19, 0});
  return w;
}

TEST(SurfaceBatch, HeightsEqualsHeightPointByPointBitForBit) {
  struct TypeCase {
    SampleType type;
    bool normalize;
  };
  const TypeCase types[] = {{SampleType::kU8, true},   {SampleType::kU8, false}, {SampleType::kU16, true},
                            {SampleType::kU16, false}, {SampleType::kI16, false}, {SampleType::kF32, false}};
  for (const TypeCase& tc : types) {
    for (Triangulation tri : {Triangulation::kBC, Triangulation::kAD, Triangulation::kAlternating}) {
      SCOPED_TRACE(std::string(SampleTypeName(tc.type)) + (tc.normalize ? " normalized " : " raw ") +
                   TriangulationName(tri));
      const BatchWorld w = MakeBatchWorld(tc.type, tc.normalize, tri, 77);
      std::vector<double> out(w.points.size(), 1.0);
      w.surface.Heights(w.points, out);
      int ok = 0, not_ok = 0;
      for (size_t i = 0; i < w.points.size(); ++i) {
        const HeightQuery q = w.surface.Height(w.points[i].x, w.points[i].z);
        ASSERT_TRUE(SameAnswer(out[i], q.height)) << "point " << i << ": batch " << out[i] << ", single "
                                                  << q.height << " (" << QueryStatusName(q.status) << ")";
        (q.status == QueryStatus::kOk ? ok : not_ok)++;
      }
      EXPECT_GT(ok, 1000);
      EXPECT_GT(not_ok, 100);
    }
  }
}

// Heights writes out[0 .. points.size()) and nothing else: an empty batch
// (a caller's last, empty chunk of a larger buffer) leaves the buffer as it
// was, and a short batch that is not a whole number of the vector kernel's
// four-point lane groups writes no element past its end. Both kernels.
TEST(SurfaceBatch, EmptyAndShortBatchesWriteOnlyTheirOwnOutputs) {
  const BatchWorld w = MakeBatchWorld(SampleType::kU16, true, Triangulation::kBC, 1);
  constexpr double kSentinel = -12345.5;
  const std::span<const Point2> all(w.points);
  for (bool vector_kernel : {true, false}) {
    SCOPED_TRACE(vector_kernel ? "vector kernel" : "scalar kernel");
    detail::SetVectorBatchKernel(vector_kernel);
    // Empty spans over real memory: nothing may be read or written through them.
    std::vector<double> buffer(16, kSentinel);
    w.surface.Heights(all.first(0), std::span<double>(buffer).first(0));
    w.surface.Heights(all.subspan(7, 0), std::span<double>(buffer).subspan(3, 0));
    for (size_t i = 0; i < buffer.size(); ++i) EXPECT_EQ(buffer[i], kSentinel) << "element " << i;
    std::vector<double> empty;
    w.surface.Heights({}, empty);  // null spans: must not be touched either
    // Short batches of 1, 5 and 9 points (all interior, so the vector
    // kernel takes them), each into the front of a sentinel-filled buffer.
    std::vector<Point2> interior;
    for (const Point2& p : w.points) {
      const HeightQuery q = w.surface.Height(p.x, p.z);
      if (q.status == QueryStatus::kOk) interior.push_back(p);
      if (interior.size() == 9) break;
    }
    ASSERT_EQ(interior.size(), 9u);
    for (size_t n : {size_t{1}, size_t{5}, size_t{9}}) {
      std::fill(buffer.begin(), buffer.end(), kSentinel);
      w.surface.Heights(std::span<const Point2>(interior).first(n), std::span<double>(buffer).first(n));
      for (size_t i = 0; i < n; ++i) {
        EXPECT_TRUE(SameAnswer(buffer[i], w.surface.Height(interior[i].x, interior[i].z).height)) << n << ": " << i;
      }
      for (size_t i = n; i < buffer.size(); ++i) EXPECT_EQ(buffer[i], kSentinel) << n << ": element " << i;
    }
  }
  detail::SetVectorBatchKernel(true);
}

TEST(SurfaceBatch, ConcurrentQueriesOnOneSurfaceAgreeWithASingleThread) {
  const BatchWorld w = MakeBatchWorld(SampleType::kU16, true, Triangulation::kAlternating, 2026);
  std::vector<double> reference(w.points.size());
  w.surface.Heights(w.points, reference);

  constexpr int kThreads = 4, kRounds = 25;
  std::atomic<int> mismatches{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      while (!go.load()) std::this_thread::yield();
      std::vector<double> out(w.points.size());
      for (int round = 0; round < kRounds; ++round) {
        w.surface.Heights(w.points, out);
        for (size_t i = 0; i < out.size(); ++i) mismatches += !SameAnswer(out[i], reference[i]);
        // Interleave the single-point paths too.
        const size_t i = size_t(t * 7919 + round * 104729) % w.points.size();
        mismatches += !SameAnswer(w.surface.Height(w.points[i].x, w.points[i].z).height, reference[i]);
        mismatches += !SameAnswer(w.surface.SurfaceAt(w.points[i].x, w.points[i].z).height, reference[i]);
      }
    });
  }
  go = true;
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
}  // namespace terrain::testing
