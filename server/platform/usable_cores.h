// How many cores this process may really run on: the CPUs of its affinity
// mask, and no more than its cgroup's CPU quota (a container's `--cpus`,
// a Kubernetes CPU limit). std::thread::hardware_concurrency() counts the
// host's online CPUs, so a batch split that many ways under a one-CPU quota
// only takes turns, and is throttled for it.
#pragma once

#include <optional>
#include <string_view>

namespace terrain {

// The cores, at least 1; read once, on the first call.
unsigned UsableCores();

// The whole cores a quota allows, rounded up (1.5 CPUs: 2): cgroup v2's
// cpu.max ("QUOTA PERIOD" or "max PERIOD") or cgroup v1's cfs_quota_us and
// cfs_period_us (quota -1: none). nullopt for no quota or text not of that form.
std::optional<unsigned> CoresOfCpuMax(std::string_view cpu_max);
std::optional<unsigned> CoresOfCfsQuota(std::string_view quota_us, std::string_view period_us);

}  // namespace terrain
