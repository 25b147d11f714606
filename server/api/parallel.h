// ParallelFor: one request's large batch spread over the machine's cores.
//
// Below kParallelMinItems items the loop runs on the calling thread (thread
// start-up would cost more than it saves). Above, [0, n) is cut into one
// contiguous range per core (at most kMaxWorkers) and each runs on its own
// thread; the call returns when all are done (the first exception fn threw
// is rethrown then, on the caller). Tile-load failures recorded
// on the workers (lazy cache) are passed on to the caller's
// TileFailureScope, so a handler still answers 503 for them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

#include "core/tile_cache.h"
#include "platform/usable_cores.h"

namespace terrain::api {

constexpr size_t kParallelMinItems = 2048;
constexpr unsigned kMaxWorkers = 16;

// The cores one request's work may use: at least 1, at most kMaxWorkers
// (UsableCores: the affinity mask and the container's CPU quota, not the host's cores).
inline unsigned WorkerCores() { return std::min(UsableCores(), kMaxWorkers); }

template <typename Fn>
void ParallelFor(size_t n, Fn&& fn) {
  const unsigned cores = WorkerCores();
  if (n < kParallelMinItems || cores == 1) {
    for (size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  struct Worker {
    std::thread thread;
    bool failed = false;
    size_t failures = 0;
    Status first;
    std::exception_ptr exception;  // from fn (bad_alloc): rethrown on the caller, never past a thread
  };
  std::vector<Worker> workers(cores);
  const size_t per = (n + cores - 1) / cores;
  for (unsigned w = 0; w < cores; ++w) {
    const size_t begin = std::min(n, size_t(w) * per), end = std::min(n, begin + per);
    auto range = [&, begin, end, w] {
      TileFailureScope tiles;
      try {
        for (size_t i = begin; i < end; ++i) fn(i);
        workers[w].failed = tiles.failed();
        workers[w].failures = tiles.count();
        workers[w].first = tiles.first();  // copies a message: may throw too
      } catch (...) {
        workers[w].exception = std::current_exception();
      }
    };
    try {
      workers[w].thread = std::thread(range);
    } catch (...) {  // system_error, or bad_alloc for the thread's state
      range();  // no thread to be had: this range runs here, and the answer is the same
    }
  }
  for (Worker& w : workers) {
    if (w.thread.joinable()) w.thread.join();
  }
  for (const Worker& w : workers) {
    if (w.exception) std::rethrow_exception(w.exception);
  }
  for (const Worker& w : workers) {
    for (size_t k = 0; w.failed && k < w.failures; ++k) TileFailureScope::Record(w.first);
  }
}

// The number of parts ParallelParts would run `n` items in: 1 below
// `min_items` or on one core, else one a core (at most kMaxWorkers).
inline unsigned PartsFor(size_t n, size_t min_items) { return n < min_items ? 1u : WorkerCores(); }

// Runs fn(part) for every part in [0, parts): part 0 on the calling thread,
// each other on a thread of its own; returns when all are done. For work the
// caller has cut into parts that write apart (no lazy tiles are read: tile
// failures are not passed on, as ParallelFor does). An exception from part 0
// is rethrown once the other parts are joined; the others must not throw.
template <typename Fn>
void ParallelParts(unsigned parts, Fn&& fn) {
  std::vector<std::thread> threads;
  threads.reserve(parts > 0 ? parts - 1 : 0);
  for (unsigned part = 1; part < parts; ++part) {
    try {
      threads.emplace_back([&fn, part] { fn(part); });
    } catch (const std::system_error&) {
      fn(part);  // no thread to be had: this part runs here, and the answer is the same
    }
  }
  std::exception_ptr failure;
  try {
    if (parts > 0) fn(0u);
  } catch (...) {
    failure = std::current_exception();  // a joinable std::thread must not be destroyed
  }
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace terrain::api
