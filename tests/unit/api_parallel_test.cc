// ParallelFor and ParallelParts: every index and every part runs exactly once,
// and an exception leaves no thread unjoined: ParallelFor rethrows one from
// any worker on the caller, ParallelParts one from the calling thread's part.
#include "api/parallel.h"

#include <sched.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace terrain::api {
namespace {

TEST(UsableCores, ACgroupV2QuotaIsRoundedUpToWholeCores) {
  EXPECT_EQ(CoresOfCpuMax("100000 100000\n"), 1u);
  EXPECT_EQ(CoresOfCpuMax("150000 100000\n"), 2u);  // 1.5 CPUs: two threads share them
  EXPECT_EQ(CoresOfCpuMax("50000 100000"), 1u);      // half a CPU is still one thread
  EXPECT_EQ(CoresOfCpuMax("400000 100000\n"), 4u);
  EXPECT_EQ(CoresOfCpuMax("max 100000\n"), std::nullopt);  // no quota
  EXPECT_EQ(CoresOfCpuMax("9223372036854775807 100000"), 1u << 16);  // huge: capped, no overflow
  for (const char* bad : {"", "\n", "100000", "abc 100000", "100000 0", "-1 100000", "100000 100000 7"}) {
    EXPECT_EQ(CoresOfCpuMax(bad), std::nullopt) << '"' << bad << '"';
  }
}

TEST(UsableCores, ACgroupV1QuotaIsRoundedUpAndMinusOneIsNone) {
  EXPECT_EQ(CoresOfCfsQuota("100000\n", "100000\n"), 1u);
  EXPECT_EQ(CoresOfCfsQuota("250000\n", "100000\n"), 3u);
  EXPECT_EQ(CoresOfCfsQuota("-1\n", "100000\n"), std::nullopt);
  EXPECT_EQ(CoresOfCfsQuota("", ""), std::nullopt);  // no such files
}

TEST(UsableCores, NoMoreThanTheAffinityMaskAndAtLeastOne) {
  cpu_set_t set;
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  EXPECT_GE(UsableCores(), 1u);
  EXPECT_LE(UsableCores(), unsigned(CPU_COUNT(&set)));
  EXPECT_EQ(WorkerCores(), std::min(UsableCores(), kMaxWorkers));
}

TEST(ParallelFor, EveryIndexRunsOnce) {
  for (size_t n : {size_t(0), size_t(1), kParallelMinItems - 1, kParallelMinItems, size_t(100003)}) {
    std::vector<std::atomic<int>> runs(n);
    ParallelFor(n, [&](size_t i) { runs[i].fetch_add(1); });
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(runs[i].load(), 1) << n << " items, index " << i;
  }
}

TEST(ParallelFor, AnExceptionOnAWorkerIsRethrownOnTheCallerAfterTheOthersFinish) {
  // The last index runs on a worker thread (or here, on one core); before
  // the fix its exception left the thread's function: std::terminate.
  const size_t n = 4 * kParallelMinItems;
  std::atomic<size_t> runs{0};
  try {
    ParallelFor(n, [&](size_t i) {
      if (i == n - 1) throw std::runtime_error("index " + std::to_string(i));
      runs.fetch_add(1);
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), ("index " + std::to_string(n - 1)).c_str());
  }
  EXPECT_EQ(runs.load(), n - 1);  // every other index ran, and was joined before the exception left
}

TEST(ParallelParts, EveryPartRunsOnceAndPartZeroOnTheCaller) {
  for (unsigned parts : {0u, 1u, 2u, 5u}) {
    std::vector<std::atomic<int>> runs(parts);
    std::thread::id part_zero;
    ParallelParts(parts, [&](unsigned part) {
      runs[part].fetch_add(1);
      if (part == 0) part_zero = std::this_thread::get_id();
    });
    for (unsigned p = 0; p < parts; ++p) EXPECT_EQ(runs[p].load(), 1) << parts << " parts, part " << p;
    if (parts > 0) {
      EXPECT_EQ(part_zero, std::this_thread::get_id());
    }
  }
}

TEST(ParallelParts, AnExceptionFromPartZeroIsRethrownAfterTheOthersFinish) {
  std::atomic<int> finished{0};
  EXPECT_THROW(ParallelParts(3,
                             [&](unsigned part) {
                               if (part == 0) throw std::runtime_error("part 0 failed");
                               std::this_thread::sleep_for(std::chrono::milliseconds(50));
                               finished.fetch_add(1);
                             }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 2);  // joined before the exception left
}

}  // namespace
}  // namespace terrain::api
