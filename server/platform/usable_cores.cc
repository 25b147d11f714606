#include "platform/usable_cores.h"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace terrain {

namespace {

std::optional<long long> WholeNumber(std::string_view text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.remove_suffix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<unsigned> CoresOf(long long quota, long long period) {
  if (quota <= 0 || period <= 0) return std::nullopt;
  const long long cores = quota / period + (quota % period != 0);  // rounded up, without overflow
  return unsigned(std::clamp<long long>(cores, 1, 1 << 16));
}

std::string ReadSmallFile(const char* path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

unsigned ReadUsableCores() {
  unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) cores = std::min(cores, unsigned(std::max(1, CPU_COUNT(&set))));
  // The process's own cgroup is mounted at /sys/fs/cgroup inside a container
  // (cgroup namespaces), which is where quotas matter; on a host the root
  // cgroup has no cpu.max and nothing changes.
  std::optional<unsigned> quota = CoresOfCpuMax(ReadSmallFile("/sys/fs/cgroup/cpu.max"));
  if (!quota) {
    quota = CoresOfCfsQuota(ReadSmallFile("/sys/fs/cgroup/cpu/cpu.cfs_quota_us"),
                            ReadSmallFile("/sys/fs/cgroup/cpu/cpu.cfs_period_us"));
  }
  return quota ? std::min(cores, *quota) : cores;
}

}  // namespace

std::optional<unsigned> CoresOfCpuMax(std::string_view cpu_max) {
  const size_t space = cpu_max.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  const std::optional<long long> quota = WholeNumber(cpu_max.substr(0, space));
  const std::optional<long long> period = WholeNumber(cpu_max.substr(space + 1));
  if (!quota || !period) return std::nullopt;  // "max PERIOD" included: no quota
  return CoresOf(*quota, *period);
}

std::optional<unsigned> CoresOfCfsQuota(std::string_view quota_us, std::string_view period_us) {
  const std::optional<long long> quota = WholeNumber(quota_us), period = WholeNumber(period_us);
  if (!quota || !period) return std::nullopt;
  return CoresOf(*quota, *period);  // -1: no quota
}

unsigned UsableCores() {
  static const unsigned cores = ReadUsableCores();
  return cores;
}

}  // namespace terrain
