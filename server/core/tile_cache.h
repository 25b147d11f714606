// TileCache: tiles loaded on first use, least recently used evicted past one
// byte budget for the whole process (--cache-mb), read without a global lock.
//
// Pieces:
//   TileProvider  - given by io: loads tile i of one terrain on demand.
//   TileCache     - the process's budget, LRU clock, counters and the list
//                   of evicted tiles waiting to be freed. One per process,
//                   shared by every lazy Surface (and across reloads).
//   LazyTiles     - one lazy Surface's tile slots (created by
//                   Surface::CreateLazy; registered with its TileCache).
//   ReadSection   - RAII marker around every read of lazy tile memory.
//   TileFailureScope - collects "a tile could not be loaded" on this thread,
//                   so a handler can answer 503 after any core algorithm.
//
// Per-tile slot: `data` is an atomic pointer to the samples (nullptr = not
// resident), `tick` the LRU clock at last use, `load_mu` a mutex taken only
// on a miss, and `tile` (the owning handle) guarded by the cache mutex.
//   Hit:  data.load(acquire) != nullptr -> use it; the tick is refreshed with
//         a relaxed store only when it changed. No mutex, no RMW.
//   Miss: lock load_mu; re-check data (a concurrent first request loaded it:
//         use it, so one tile loads once); else provider->Load outside the
//         cache mutex; then under the cache mutex check seams against
//         resident neighbours, link the tile (data.store(release)), and evict
//         LRU tiles other than this one while resident bytes > budget.
//   A tile larger than the whole budget still loads: the budget is then
//   exceeded by that one tile. Sampled from outside, bytes_resident never
//   exceeds budget + the largest tile (it is updated inside the critical
//   section: +new, then -victims).
//   The LRU clock advances on each load, so "last use" has load resolution:
//   tiles used since the latest load tie (broken by scan order). This keeps
//   hits free of shared writes (a slot's tick is stored only when it moved).
//
// Safe eviction: epoch-based reclamation.
//   A global atomic epoch E (starts at 1). Each reading thread owns one slot
//   of a fixed, padded array (thread_local index; returned at thread exit)
//   holding the epoch it entered at, 0 when idle. ReadSection's outermost
//   entry does slot = E.load(); seq_cst fence; its exit slot = 0 (release).
//   Eviction (under the cache mutex): data.store(nullptr, seq_cst); the tile
//   handle moves to a retired list tagged T = E.fetch_add(1) (the value
//   before the increment). A retired tile is freed when T < every active
//   reader's slot (reclaim: seq_cst fence, then scan the slots).
//   Why that is safe: a reader can hold the old pointer only if it loaded
//   `data` before the nullptr store. A reader whose slot reads e > T loaded
//   E after the fetch_add, so (release/acquire on E, the nullptr store is
//   sequenced before the fetch_add) its later loads of `data` see nullptr or
//   a newer tile. A reader the scan sees idle (0): by the two seq_cst fences
//   (the reader's after publishing its slot, the reclaimer's before scanning)
//   either the scan sees its slot, or the reader's later `data` loads see
//   nullptr. A reader still in an older section shows e <= T and holds the
//   tile back. Readers keep pointers only within one section (the kernels
//   cache the current tile's pointer for the rest of a batch).
//   Threads beyond kMaxReaders get no slot; while any such thread is inside
//   a section nothing is freed (an atomic count), which is safe, only slower.
//   Reclaim runs on every load and eviction and on Reclaim() (/metrics), so
//   tiles retired while readers were active are freed at the next of those.
//
// Errors: a failed load is not cached (the next query retries, so a file
// put back recovers); it is counted, reported to the failure logger and to
// the thread's TileFailureScope, and the query answers kUnavailable. Queries
// that were waiting on that load share its failure instead of each trying
// again in turn.
//
// Thread safety: everything here may be used from any number of threads.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/tile.h"

namespace terrain {

struct TileLayout;

// Loads one terrain's tiles on demand. Index = tile_row * tile_cols + tile_col
// in the core's north-first order. Must be safe to call from many threads
// (for different indices at once; the cache never loads one index twice at
// the same time).
class TileProvider {
 public:
  virtual ~TileProvider() = default;
  virtual Result<Tile> Load(size_t tile_index) const = 0;
  // Names the tile (its file) in messages before it is loaded.
  virtual std::string TileLabel(size_t tile_index) const { return "tile " + std::to_string(tile_index); }
  // True when tile i is memory-mapped rather than read (for tests and logs).
  virtual bool MemoryMapped(size_t /*tile_index*/) const { return false; }
};

class LazyTiles;

class TileCache {
 public:
  explicit TileCache(size_t budget_bytes);
  ~TileCache();
  TileCache(const TileCache&) = delete;
  TileCache& operator=(const TileCache&) = delete;

  size_t budget_bytes() const { return budget_; }

  struct Stats {
    uint64_t hits = 0;           // lookups served from memory (see below)
    uint64_t misses = 0;         // loads attempted (successful or not)
    uint64_t evictions = 0;
    uint64_t load_failures = 0;
    uint64_t loads = 0;          // successful loads
    double load_seconds_sum = 0;  // over all attempted loads
    size_t bytes_resident = 0;   // bytes of tiles linked in slots
    size_t bytes_retired = 0;    // evicted, waiting for readers to leave
    size_t budget_bytes = 0;
  };
  // Hits are counted once per tile switch in a query (a batch of points in
  // one tile is one hit), not per point, to keep the hit path cheap.
  Stats stats() const;

  // Frees retired tiles no reader can still see. Called on every load and
  // eviction; callable at any time.
  void Reclaim();

  // Called (outside any lock of the cache) with each failed load's Status.
  void SetFailureLogger(std::function<void(const Status&)> logger);

 private:
  friend class LazyTiles;
  struct Retired {
    Tile tile;
    uint64_t tag;
  };
  // Both under mu_. Returns handles to destroy after unlocking.
  void EvictLocked(const LazyTiles* keep_set, size_t keep_index, std::vector<Tile>* to_free);
  void ReclaimLocked(std::vector<Tile>* to_free);
  void LogFailure(const Status& s);

  const size_t budget_;
  mutable std::mutex mu_;
  std::vector<LazyTiles*> sets_;  // under mu_
  std::vector<Retired> retired_;  // under mu_
  std::function<void(const Status&)> logger_;  // under mu_ (copied out to call)

  std::atomic<uint64_t> clock_{1};
  std::atomic<uint64_t> hits_{0}, misses_{0}, evictions_{0}, load_failures_{0}, loads_{0}, load_ns_{0};
  std::atomic<size_t> resident_{0}, retired_bytes_{0};
};

// One lazy Surface's slots. Created by Surface::CreateLazy.
class LazyTiles {
 public:
  LazyTiles(std::shared_ptr<TileCache> cache, std::shared_ptr<const TileProvider> provider,
            std::vector<bool> present, SampleType type, int tile_rows, int tile_cols, int tile_width,
            int tile_height);
  ~LazyTiles();
  LazyTiles(const LazyTiles&) = delete;
  LazyTiles& operator=(const LazyTiles&) = delete;

  // The samples of tile i, loading it if needed; call inside a ReadSection
  // and use the pointer only within it. nullptr for a hole (*unavailable
  // false) or a tile that could not be loaded (*unavailable true; the
  // failure is recorded in the thread's TileFailureScope).
  // `*hits` counts lookups served without loading (the caller flushes it
  // with AddHits once per query).
  const void* Get(size_t i, bool* unavailable, uint64_t* hits) {
    Slot& s = slots_[i];
    const void* p = s.data.load(std::memory_order_acquire);
    if (p != nullptr) {
      const uint64_t now = cache_->clock_.load(std::memory_order_relaxed);
      if (s.tick.load(std::memory_order_relaxed) != now) s.tick.store(now, std::memory_order_relaxed);
      *unavailable = false;
      ++*hits;
      return p;
    }
    if (!s.present) {
      *unavailable = false;
      return nullptr;
    }
    return Miss(i, unavailable);
  }
  // Adds hits counted by a query (flushed once per query).
  void AddHits(uint64_t n) { cache_->hits_.fetch_add(n, std::memory_order_relaxed); }

  // For the vector batch kernel, which loads slot pointers itself (a gather,
  // inside a ReadSection, as Get's hit path does): slot i's atomic pointer
  // (nullptr while not resident) is at slot_pointers() + i * slot_stride()
  // bytes.
  const void* slot_pointers() const { return &slots_[0].data; }
  static constexpr size_t slot_stride() { return sizeof(Slot); }
  // What Get's hit path does for tiles such a kernel read: refreshes the LRU
  // tick of each tile in `tiles` (kNoTile where a point read none) and
  // returns the hits to count, one a run of equal indices, as Get counts one
  // a tile switch. `*previous` is the tile the run before ended on (kNoTile
  // at first), carried from one call to the next of a batch.
  static constexpr uint32_t kNoTile = 0xFFFFFFFF;
  uint64_t TouchTiles(const uint32_t* tiles, size_t n, uint32_t* previous) {
    const uint64_t now = cache_->clock_.load(std::memory_order_relaxed);
    uint64_t hits = 0;
    for (size_t j = 0; j < n; ++j) {
      const uint32_t i = tiles[j];
      if (i == kNoTile || i == *previous) continue;
      *previous = i;
      ++hits;
      std::atomic<uint64_t>& tick = slots_[i].tick;
      if (tick.load(std::memory_order_relaxed) != now) tick.store(now, std::memory_order_relaxed);
    }
    return hits;
  }

  size_t tile_count() const { return n_; }
  bool present(size_t i) const { return slots_[i].present; }
  size_t bytes_resident() const { return resident_.load(std::memory_order_relaxed); }
  // True when tile i is linked now (for tests and metrics; racy by nature).
  bool resident(size_t i) const { return slots_[i].data.load(std::memory_order_acquire) != nullptr; }
  // The shared cache (a process-wide service object; its methods are thread-safe).
  TileCache& cache() const { return *cache_; }
  const TileProvider& provider() const { return *provider_; }

 private:
  friend class TileCache;
  struct alignas(64) Slot {
    std::atomic<const void*> data{nullptr};
    std::atomic<uint64_t> tick{0};
    std::mutex load_mu;
    std::atomic<uint64_t> attempts{0};  // loads tried; changed under load_mu
    Status last_failure;                // of the last load tried, OK if it loaded; under load_mu
    std::optional<Tile> tile;  // under the cache mutex
    bool present = false;
  };
  const void* Miss(size_t i, bool* unavailable);
  Status CheckTile(const Tile& t) const;
  Status CheckSeamsLocked(size_t i, const Tile& t) const;

  std::shared_ptr<TileCache> cache_;
  std::shared_ptr<const TileProvider> provider_;
  SampleType type_;
  int tile_rows_, tile_cols_, tile_width_, tile_height_;
  size_t n_;
  std::unique_ptr<Slot[]> slots_;
  std::atomic<size_t> resident_{0};
  // The gather reads the pointer's bytes as a plain 64-bit word.
  static_assert(sizeof(std::atomic<const void*>) == 8 && std::atomic<const void*>::is_always_lock_free);
};

// Seam checks shared by Surface::Create (eager, all pairs at start) and the
// lazy loads (a tile against its resident neighbours). (r, c) is `here`'s
// tile; `east` true compares here's last column with (r, c + 1)'s first,
// false here's last row with (r + 1, c)'s first. Messages name both labels.
Status CheckEdgeSeam(int tile_width, int tile_height, int r, int c, const Tile& here, const Tile& other, bool east);
// The corner shared by the 2 x 2 tiles whose top-left is (r, c): k = 0 for
// north = (r, c), south = (r + 1, c + 1); k = 1 for north = (r, c + 1),
// south = (r + 1, c).
Status CheckCornerSeam(int tile_width, int tile_height, int r, int c, int k, const Tile& north, const Tile& south);

// Marks this thread as possibly holding pointers into lazy tiles. Nesting is
// allowed (only the outermost section publishes). `active` false makes it a
// no-op (eager surfaces pay one branch).
class ReadSection {
 public:
  explicit ReadSection(bool active = true) : active_(active) {
    if (active_) Enter();
  }
  ~ReadSection() {
    if (active_) Leave();
  }
  ReadSection(const ReadSection&) = delete;
  ReadSection& operator=(const ReadSection&) = delete;

  // Call only where this thread holds no pointer into lazy tiles: lets tiles
  // evicted since the section began be freed, so one long batch does not pin
  // every tile it passed through. A no-op inside a nested section (an outer
  // caller may still hold pointers).
  static void Refresh();

 private:
  static void Enter();
  static void Leave();
  bool active_;
};

// While alive, records tile-load failures of this thread's Surface queries
// (nesting: the innermost scope records). Handlers use it to answer 503
// after any core algorithm (place, profile, raycast...) without threading a
// status through each of them.
class TileFailureScope {
 public:
  TileFailureScope();
  ~TileFailureScope();
  TileFailureScope(const TileFailureScope&) = delete;
  TileFailureScope& operator=(const TileFailureScope&) = delete;

  bool failed() const { return count_ > 0; }
  size_t count() const { return count_; }
  const Status& first() const { return first_; }  // the first failure's message names the file

  // Called by the core on each failure (no-op without a scope).
  static void Record(const Status& s);

 private:
  TileFailureScope* previous_;
  size_t count_ = 0;
  Status first_;
};

}  // namespace terrain
