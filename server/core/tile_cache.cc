#include "core/tile_cache.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "core/text.h"

namespace terrain {
namespace {

// ---- Epochs -------------------------------------------------------------

constexpr size_t kMaxReaders = 4096;

struct alignas(64) ReaderSlot {
  std::atomic<uint64_t> epoch{0};  // 0 = idle
  std::atomic<bool> used{false};
};

// Trivially destructible globals: threads that exit after main's statics
// are destroyed still find them intact.
std::atomic<uint64_t> g_epoch{1};
ReaderSlot g_readers[kMaxReaders];
std::atomic<size_t> g_reader_high{0};      // slots [0, high) may be in use
std::atomic<uint64_t> g_overflow_active{0};  // threads in a section without a slot

struct ReaderState {
  int index = -2;  // -2 = not yet assigned, -1 = no slot (overflow)
  int depth = 0;
  ~ReaderState() {
    if (index >= 0) {
      g_readers[index].epoch.store(0, std::memory_order_release);
      g_readers[index].used.store(false, std::memory_order_release);
    }
  }
  void Assign() {
    index = -1;
    for (size_t i = 0; i < kMaxReaders; ++i) {
      bool expected = false;
      if (!g_readers[i].used.load(std::memory_order_relaxed) &&
          g_readers[i].used.compare_exchange_strong(expected, true, std::memory_order_acq_rel)) {
        index = int(i);
        size_t high = g_reader_high.load(std::memory_order_relaxed);
        while (high < i + 1 && !g_reader_high.compare_exchange_weak(high, i + 1, std::memory_order_acq_rel)) {
        }
        return;
      }
    }
  }
};

thread_local ReaderState t_reader;
thread_local TileFailureScope* t_failure_scope = nullptr;

// The smallest epoch any reader is in now; UINT64_MAX when none; 0 when an
// overflow reader (epoch unknown) is active.
uint64_t MinActiveEpoch() {
  std::atomic_thread_fence(std::memory_order_seq_cst);
  if (g_overflow_active.load(std::memory_order_seq_cst) > 0) return 0;
  uint64_t lo = std::numeric_limits<uint64_t>::max();
  const size_t high = g_reader_high.load(std::memory_order_acquire);
  for (size_t i = 0; i < high; ++i) {
    const uint64_t e = g_readers[i].epoch.load(std::memory_order_seq_cst);
    if (e != 0) lo = std::min(lo, e);
  }
  return lo;
}

bool SameRaw(double a, double b) { return a == b || (a != a && b != b); }


}  // namespace

void ReadSection::Enter() {
  ReaderState& r = t_reader;
  if (r.depth++ > 0) return;
  if (r.index == -2) r.Assign();
  if (r.index >= 0) {
    g_readers[r.index].epoch.store(g_epoch.load(std::memory_order_acquire), std::memory_order_seq_cst);
  } else {
    g_overflow_active.fetch_add(1, std::memory_order_seq_cst);
  }
  std::atomic_thread_fence(std::memory_order_seq_cst);
}

void ReadSection::Refresh() {
  ReaderState& r = t_reader;
  if (r.depth != 1 || r.index < 0) return;
  // Nothing evicted since this thread published its epoch: nothing to release
  // (the common case costs one load, no fence).
  const uint64_t now = g_epoch.load(std::memory_order_acquire);
  if (now == g_readers[r.index].epoch.load(std::memory_order_relaxed)) return;
  g_readers[r.index].epoch.store(now, std::memory_order_seq_cst);
  std::atomic_thread_fence(std::memory_order_seq_cst);
}

void ReadSection::Leave() {
  ReaderState& r = t_reader;
  if (--r.depth > 0) return;
  if (r.index >= 0) {
    g_readers[r.index].epoch.store(0, std::memory_order_release);
  } else {
    g_overflow_active.fetch_sub(1, std::memory_order_release);
  }
}

// ---- Failure scopes -----------------------------------------------------

TileFailureScope::TileFailureScope() : previous_(t_failure_scope) { t_failure_scope = this; }
TileFailureScope::~TileFailureScope() { t_failure_scope = previous_; }

void TileFailureScope::Record(const Status& s) {
  TileFailureScope* scope = t_failure_scope;
  if (scope == nullptr) return;
  if (scope->count_++ == 0) scope->first_ = s;
}

// ---- Seams ----------------------------------------------------------------

Status CheckEdgeSeam(int w, int h, int r, int c, const Tile& here, const Tile& other, bool east) {
  if (east) {
    for (int i = 0; i < h; ++i) {
      const double a = here.RawAt(i, w - 1), b = other.RawAt(i, 0);
      if (!SameRaw(a, b)) {
        return FailedPrecondition(here.label() + " and " + other.label() +
                                  " disagree on their shared edge at world sample (row " +
                                  std::to_string(int64_t(r) * (h - 1) + i) + ", col " +
                                  std::to_string(int64_t(c + 1) * (w - 1)) + "), tile sample (row " +
                                  std::to_string(i) + ", col " + std::to_string(w - 1) + ") vs (row " +
                                  std::to_string(i) + ", col 0): " + ExactNumberText(a) + " vs " + ExactNumberText(b));
      }
    }
  } else {
    for (int j = 0; j < w; ++j) {
      const double a = here.RawAt(h - 1, j), b = other.RawAt(0, j);
      if (!SameRaw(a, b)) {
        return FailedPrecondition(here.label() + " and " + other.label() +
                                  " disagree on their shared edge at world sample (row " +
                                  std::to_string(int64_t(r + 1) * (h - 1)) + ", col " +
                                  std::to_string(int64_t(c) * (w - 1) + j) + "), tile sample (row " +
                                  std::to_string(h - 1) + ", col " + std::to_string(j) + ") vs (row 0, col " +
                                  std::to_string(j) + "): " + ExactNumberText(a) + " vs " + ExactNumberText(b));
      }
    }
  }
  return Status::Ok();
}

Status CheckCornerSeam(int w, int h, int r, int c, int k, const Tile& north, const Tile& south) {
  const int64_t world_row = int64_t(r + 1) * (h - 1), world_col = int64_t(c + 1) * (w - 1);
  const double a = north.RawAt(h - 1, k == 0 ? w - 1 : 0);
  const double b = south.RawAt(0, k == 0 ? 0 : w - 1);
  if (!SameRaw(a, b)) {
    return FailedPrecondition(north.label() + " and " + south.label() +
                              " disagree on their shared corner at world sample (row " + std::to_string(world_row) +
                              ", col " + std::to_string(world_col) + "): " + ExactNumberText(a) + " vs " + ExactNumberText(b));
  }
  return Status::Ok();
}

// ---- TileCache ----------------------------------------------------------

TileCache::TileCache(size_t budget_bytes) : budget_(budget_bytes) {}

TileCache::~TileCache() {
  // Every LazyTiles holds a shared_ptr to its cache, so none is left here.
  std::lock_guard<std::mutex> lock(mu_);
  retired_.clear();
}

TileCache::Stats TileCache::stats() const {
  Stats s;
  s.hits = hits_.load(std::memory_order_relaxed);
  s.misses = misses_.load(std::memory_order_relaxed);
  s.evictions = evictions_.load(std::memory_order_relaxed);
  s.load_failures = load_failures_.load(std::memory_order_relaxed);
  s.loads = loads_.load(std::memory_order_relaxed);
  s.load_seconds_sum = double(load_ns_.load(std::memory_order_relaxed)) * 1e-9;
  s.bytes_resident = resident_.load(std::memory_order_relaxed);
  s.bytes_retired = retired_bytes_.load(std::memory_order_relaxed);
  s.budget_bytes = budget_;
  return s;
}

void TileCache::SetFailureLogger(std::function<void(const Status&)> logger) {
  std::lock_guard<std::mutex> lock(mu_);
  logger_ = std::move(logger);
}

void TileCache::LogFailure(const Status& s) {
  std::function<void(const Status&)> logger;
  {
    std::lock_guard<std::mutex> lock(mu_);
    logger = logger_;
  }
  if (logger) logger(s);
}

void TileCache::Reclaim() {
  std::vector<Tile> to_free;
  {
    std::lock_guard<std::mutex> lock(mu_);
    ReclaimLocked(&to_free);
  }
}

void TileCache::ReclaimLocked(std::vector<Tile>* to_free) {
  if (retired_.empty()) return;
  to_free->reserve(to_free->size() + retired_.size());  // so no push_back below throws halfway
  const uint64_t min_active = MinActiveEpoch();
  auto keep = retired_.begin();
  for (auto it = retired_.begin(); it != retired_.end(); ++it) {
    if (it->tag < min_active) {
      retired_bytes_.fetch_sub(it->tile.byte_size(), std::memory_order_relaxed);
      to_free->push_back(std::move(it->tile));
    } else {
      if (keep != it) *keep = std::move(*it);
      ++keep;
    }
  }
  retired_.erase(keep, retired_.end());
}

void TileCache::EvictLocked(const LazyTiles* keep_set, size_t keep_index, std::vector<Tile>* to_free) {
  while (resident_.load(std::memory_order_relaxed) > budget_) {
    LazyTiles* victim_set = nullptr;
    size_t victim = 0;
    uint64_t oldest = std::numeric_limits<uint64_t>::max();
    for (LazyTiles* set : sets_) {
      for (size_t i = 0; i < set->n_; ++i) {
        LazyTiles::Slot& s = set->slots_[i];
        if (!s.tile || (set == keep_set && i == keep_index)) continue;
        const uint64_t t = s.tick.load(std::memory_order_relaxed);
        if (t < oldest) {
          oldest = t;
          victim_set = set;
          victim = i;
        }
      }
    }
    if (victim_set == nullptr) break;  // only the tile just loaded is left
    // Room first: a push_back that threw after the tile left its slot would
    // free it under readers that may still hold it.
    if (retired_.size() == retired_.capacity()) retired_.reserve(std::max<size_t>(8, 2 * retired_.capacity()));
    LazyTiles::Slot& s = victim_set->slots_[victim];
    s.data.store(nullptr, std::memory_order_seq_cst);
    const size_t bytes = s.tile->byte_size();
    resident_.fetch_sub(bytes, std::memory_order_relaxed);
    victim_set->resident_.fetch_sub(bytes, std::memory_order_relaxed);
    retired_bytes_.fetch_add(bytes, std::memory_order_relaxed);
    retired_.push_back({std::move(*s.tile), g_epoch.fetch_add(1, std::memory_order_seq_cst)});
    s.tile.reset();
    evictions_.fetch_add(1, std::memory_order_relaxed);
  }
  ReclaimLocked(to_free);
}

// ---- LazyTiles ------------------------------------------------------------

LazyTiles::LazyTiles(std::shared_ptr<TileCache> cache, std::shared_ptr<const TileProvider> provider,
                     std::vector<bool> present, SampleType type, int tile_rows, int tile_cols, int tile_width,
                     int tile_height)
    : cache_(std::move(cache)),
      provider_(std::move(provider)),
      type_(type),
      tile_rows_(tile_rows),
      tile_cols_(tile_cols),
      tile_width_(tile_width),
      tile_height_(tile_height),
      n_(present.size()),
      slots_(new Slot[present.size()]) {
  for (size_t i = 0; i < n_; ++i) slots_[i].present = present[i];
  std::lock_guard<std::mutex> lock(cache_->mu_);
  cache_->sets_.push_back(this);
}

LazyTiles::~LazyTiles() {
  // No reader can be in this set any more (its Surface is gone), so its
  // linked tiles are freed at once.
  std::vector<Tile> to_free;
  std::lock_guard<std::mutex> lock(cache_->mu_);
  auto& sets = cache_->sets_;
  sets.erase(std::remove(sets.begin(), sets.end(), this), sets.end());
  for (size_t i = 0; i < n_; ++i) {
    Slot& s = slots_[i];
    if (!s.tile) continue;
    cache_->resident_.fetch_sub(s.tile->byte_size(), std::memory_order_relaxed);
    s.data.store(nullptr, std::memory_order_relaxed);
    to_free.push_back(std::move(*s.tile));
    s.tile.reset();
  }
}

Status LazyTiles::CheckTile(const Tile& t) const {
  if (t.width() != tile_width_ || t.height() != tile_height_) {
    return DataLoss(t.label() + ": tile is " + std::to_string(t.width()) + " x " + std::to_string(t.height()) +
                    " samples now, expected " + std::to_string(tile_width_) + " x " + std::to_string(tile_height_));
  }
  if (t.type() != type_) {
    return DataLoss(t.label() + ": tile holds " + SampleTypeName(t.type()) + " samples now, expected " +
                    SampleTypeName(type_));
  }
  if (t.data() == nullptr) return DataLoss(t.label() + ": tile has no samples");
  return Status::Ok();
}

Status LazyTiles::CheckSeamsLocked(size_t i, const Tile& t) const {
  const int r = int(i / size_t(tile_cols_)), c = int(i % size_t(tile_cols_));
  const int w = tile_width_, h = tile_height_;
  auto at = [&](int rr, int cc) -> const Tile* {
    if (rr < 0 || cc < 0 || rr >= tile_rows_ || cc >= tile_cols_) return nullptr;
    const Slot& s = slots_[size_t(rr) * size_t(tile_cols_) + size_t(cc)];
    return s.tile ? &*s.tile : nullptr;
  };
  if (const Tile* west = at(r, c - 1)) TERRAIN_RETURN_IF_ERROR(CheckEdgeSeam(w, h, r, c - 1, *west, t, true));
  if (const Tile* east = at(r, c + 1)) TERRAIN_RETURN_IF_ERROR(CheckEdgeSeam(w, h, r, c, t, *east, true));
  if (const Tile* north = at(r - 1, c)) TERRAIN_RETURN_IF_ERROR(CheckEdgeSeam(w, h, r - 1, c, *north, t, false));
  if (const Tile* south = at(r + 1, c)) TERRAIN_RETURN_IF_ERROR(CheckEdgeSeam(w, h, r, c, t, *south, false));
  if (const Tile* nw = at(r - 1, c - 1)) TERRAIN_RETURN_IF_ERROR(CheckCornerSeam(w, h, r - 1, c - 1, 0, *nw, t));
  if (const Tile* se = at(r + 1, c + 1)) TERRAIN_RETURN_IF_ERROR(CheckCornerSeam(w, h, r, c, 0, t, *se));
  if (const Tile* sw = at(r + 1, c - 1)) TERRAIN_RETURN_IF_ERROR(CheckCornerSeam(w, h, r, c - 1, 1, t, *sw));
  if (const Tile* ne = at(r - 1, c + 1)) TERRAIN_RETURN_IF_ERROR(CheckCornerSeam(w, h, r - 1, c, 1, *ne, t));
  return Status::Ok();
}

const void* LazyTiles::Miss(size_t i, bool* unavailable) {
  Slot& s = slots_[i];
  const uint64_t attempts_before = s.attempts.load(std::memory_order_relaxed);
  std::unique_lock<std::mutex> slot_lock(s.load_mu);
  // A concurrent first request may have loaded it while we waited.
  if (const void* p = s.data.load(std::memory_order_acquire)) {
    cache_->hits_.fetch_add(1, std::memory_order_relaxed);
    *unavailable = false;
    return p;
  }
  // Or tried and failed: that answers for every query that waited on it, so
  // N requests on a tile that cannot be read pay one load, not N in a row.
  // A query that comes after the failure tries again.
  if (s.attempts.load(std::memory_order_relaxed) != attempts_before && !s.last_failure.ok()) {
    const Status reported(StatusCode::kUnavailable, s.last_failure.message());
    slot_lock.unlock();
    TileFailureScope::Record(reported);
    *unavailable = true;
    return nullptr;
  }
  cache_->misses_.fetch_add(1, std::memory_order_relaxed);
  const auto start = std::chrono::steady_clock::now();
  Result<Tile> loaded = [&]() -> Result<Tile> {
    try {
      return provider_->Load(i);
    } catch (const std::exception& e) {
      return Unavailable(provider_->TileLabel(i) + ": " + e.what());
    } catch (...) {
      return Unavailable(provider_->TileLabel(i) + ": the tile provider threw");
    }
  }();
  Status status = loaded.ok() ? CheckTile(*loaded) : loaded.status();
  const void* data = nullptr;
  std::vector<Tile> to_free;
  if (status.ok()) {
    std::lock_guard<std::mutex> lock(cache_->mu_);
    status = CheckSeamsLocked(i, *loaded);
    if (status.ok()) {
      data = loaded->data();
      const size_t bytes = loaded->byte_size();
      s.tile = std::move(loaded).value();
      cache_->resident_.fetch_add(bytes, std::memory_order_relaxed);
      resident_.fetch_add(bytes, std::memory_order_relaxed);
      s.tick.store(cache_->clock_.fetch_add(1, std::memory_order_relaxed) + 1, std::memory_order_relaxed);
      s.data.store(data, std::memory_order_release);
      cache_->EvictLocked(this, i, &to_free);
    }
  }
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start);
  cache_->load_ns_.fetch_add(uint64_t(ns.count()), std::memory_order_relaxed);
  s.last_failure = status;
  s.attempts.fetch_add(1, std::memory_order_relaxed);
  slot_lock.unlock();
  to_free.clear();  // frees outside both locks
  if (!status.ok()) {
    cache_->load_failures_.fetch_add(1, std::memory_order_relaxed);
    const Status reported(StatusCode::kUnavailable, status.message());
    TileFailureScope::Record(reported);
    cache_->LogFailure(reported);
    *unavailable = true;
    return nullptr;
  }
  cache_->loads_.fetch_add(1, std::memory_order_relaxed);
  *unavailable = false;
  return data;
}

}  // namespace terrain
