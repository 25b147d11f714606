#include "core/surface.h"

#include "core/heights_avx2.h"
#include "core/text.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

namespace terrain {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Cell coordinates beyond this do not fit the int64 the row/col are held in
// (with a wide margin); such inputs are invalid rather than out of bounds.
constexpr double kMaxCellCoordinate = 4.0e18;

// Everything the per-point kernel reads, copied into one flat struct so the
// compiler keeps it in registers across the batch loop.
struct KernelView {
  double origin_x, origin_z, spacing_x, spacing_z;
  double max_c, max_d;
  int64_t rows, cols;
  int64_t tile_step_rows, tile_step_cols;  // tile_height - 1, tile_width - 1
  int tile_shift_rows, tile_shift_cols;    // log2 of the steps when they are powers of two, else -1
  int64_t tile_cols, tile_width;
  const void* const* tiles;  // eager: per tile, nullptr for a hole
  LazyTiles* lazy;           // lazy: the slots (tiles is then null)
  double scale, offset;
  double nodata;  // NaN when there is none: NaN compares unequal to every sample
  Triangulation triangulation;
  bool rows_run_north;
};

// A lazy query's view of its tiles: the current tile's pointer is kept for
// the rest of the query (safe: the query is inside one ReadSection), so a
// batch of points in one tile does one atomic load, and a failed tile is not
// retried within the query. Hits are flushed to the cache once, at the end.
struct TileAccess {
  LazyTiles* lazy;
  int64_t index = -1;
  const void* ptr = nullptr;
  QueryStatus status = QueryStatus::kNoData;  // why ptr is null
  int64_t failed = -1;
  uint64_t hits = 0;
  // Set by callers that use only the pointer of the last Get (the batch
  // kernel): a tile switch then lets the tiles evicted meanwhile be freed.
  bool release_on_switch = false;
  explicit TileAccess(LazyTiles* l) : lazy(l) {}
  ~TileAccess() {
    if (hits) lazy->AddHits(hits);
  }
  // Drops the current tile's pointer (before a ReadSection::Refresh) but
  // keeps the failed tile, which is still not retried in this query.
  void Forget() {
    index = -1;
    ptr = nullptr;
  }
  const void* Get(int64_t i) {
    if (i == index) return ptr;
    index = i;
    if (release_on_switch) ReadSection::Refresh();
    if (i == failed) {
      ptr = nullptr;
      status = QueryStatus::kUnavailable;
      return ptr;
    }
    bool unavailable = false;
    ptr = lazy->Get(size_t(i), &unavailable, &hits);
    status = unavailable ? QueryStatus::kUnavailable : QueryStatus::kNoData;
    if (unavailable) failed = i;
    return ptr;
  }
};

// A face evaluated at a point: height and its derivatives along s and t.
struct FaceSample {
  double height;
  double dy_ds, dy_dt;
};

template <typename Sample> constexpr double kSampleMax = 1.0;
template <> constexpr double kSampleMax<uint8_t> = 255.0;
template <> constexpr double kSampleMax<uint16_t> = 65535.0;

template <typename Sample, bool kNormalize>
inline double Decode(Sample raw, const KernelView& k) {
  if constexpr (kNormalize) {
    return (double(raw) / kSampleMax<Sample>) * k.scale + k.offset;
  } else {
    return double(raw) * k.scale + k.offset;
  }
}

template <typename Sample>
inline bool IsNoData(Sample raw, const KernelView& k) {
  if constexpr (std::is_floating_point_v<Sample>) {
    if (raw != raw) return true;
  }
  return double(raw) == k.nodata;
}

inline CellPoint LocateIn(const KernelView& k, double x, double z) {
  // Step 1 of the seed: local space -> cell space. (x - origin_x) with
  // origin_x = -width/2 is bit-identical to the seed's (x + 0.5*width), and
  // (origin_z - z) / spacing to its (z - 0.5*depth) / -spacing.
  double c = (x - k.origin_x) / k.spacing_x;
  double d = (k.origin_z - z) / k.spacing_z;
  if (!(std::isfinite(c) && std::isfinite(d)) || std::fabs(c) > kMaxCellCoordinate ||
      std::fabs(d) > kMaxCellCoordinate) {
    return {QueryStatus::kInvalid, 0, 0, 0, 0};
  }
  constexpr double eps = Surface::kBoundsEpsilonCells;
  if (c < -eps || d < -eps || c > k.max_c + eps || d > k.max_d + eps) {
    return {QueryStatus::kOutOfBounds, 0, 0, 0, 0};
  }
  c = std::clamp(c, 0.0, k.max_c);
  d = std::clamp(d, 0.0, k.max_d);
  // c and d are clamped to >= 0 here, so truncation is floor (and cheaper
  // than a libm call). The far east column and far south row belong to the
  // last cell (s or t = 1).
  int64_t col = std::min(int64_t(c), k.cols - 2);
  int64_t row = std::min(int64_t(d), k.rows - 2);
  double s = c - double(col), t = d - double(row);
  // A point within eps of a grid line is on it: decimal coordinates (a
  // lat/lon typed by a person) rarely land exactly on a sample, and there the
  // answer should be the stored sample itself, not one 1e-12 off it. One
  // well-predicted test on the hot path; the snap itself is rare.
  if (std::min(s, t) < eps || std::max(s, t) > 1.0 - eps) [[unlikely]] {
    if (s < eps) {
      s = 0;
    } else if (s > 1 - eps) {
      if (col < k.cols - 2) ++col, s = 0; else s = 1;
    }
    if (t < eps) {
      t = 0;
    } else if (t > 1 - eps) {
      if (row < k.rows - 2) ++row, t = 0; else t = 1;
    }
  }
  return {QueryStatus::kOk, row, col, s, t};
}

inline bool UsesBC(const KernelView& k, int64_t row, int64_t col) {
  switch (k.triangulation) {
    case Triangulation::kBC: return true;
    case Triangulation::kAD: return false;
    case Triangulation::kAlternating: {
      const int64_t manifest_row = k.rows_run_north ? (k.rows - 2 - row) : row;
      return ((manifest_row + col) & 1) == 0;
    }
  }
  return true;
}

// The cell's triangles: with the B-C diagonal the upper one is ABC (s + t <= 1)
// and the lower DCB; with the A-D diagonal the upper one is ABD (s >= t) and
// the lower ADC.
inline bool InUpperTriangle(bool bc, double s, double t) { return bc ? s + t <= 1.0 : s >= t; }
// On the cell's diagonal, within the grid-line tolerance (LocateIn snaps the
// edges; a diagonal cannot be snapped without moving the point).
inline bool OnDiagonal(bool bc, double s, double t) {
  return std::fabs(bc ? s + t - 1.0 : s - t) <= Surface::kBoundsEpsilonCells;
}

// Step 4 of the seed on one triangle of the cell whose A sample is a_ptr[0]
// (C is c_ptr[0]). Only its three corners are decoded and checked: a no-data
// sample makes holes of the triangles that touch it, and no more. With
// kGradient the face's slope along s and t is filled in too.
template <typename Sample, bool kNormalize, bool kGradient>
[[gnu::always_inline]] inline bool TriangleHeight(const KernelView& k, const Sample* a_ptr, const Sample* c_ptr, bool bc, bool upper,
                           double s, double t, FaceSample* out) {
  if (bc) {
    if (upper) {  // ABC
      const Sample ra = a_ptr[0], rb = a_ptr[1], rc = c_ptr[0];
      if (IsNoData(ra, k) || IsNoData(rb, k) || IsNoData(rc, k)) return false;
      const double A = Decode<Sample, kNormalize>(ra, k), B = Decode<Sample, kNormalize>(rb, k),
                   C = Decode<Sample, kNormalize>(rc, k);
      out->height = A + s * (B - A) + t * (C - A);
      if constexpr (kGradient) { out->dy_ds = B - A; out->dy_dt = C - A; }
    } else {  // DCB
      const Sample rb = a_ptr[1], rc = c_ptr[0], rd = c_ptr[1];
      if (IsNoData(rb, k) || IsNoData(rc, k) || IsNoData(rd, k)) return false;
      const double B = Decode<Sample, kNormalize>(rb, k), C = Decode<Sample, kNormalize>(rc, k),
                   D = Decode<Sample, kNormalize>(rd, k);
      out->height = D + (1.0 - s) * (C - D) + (1.0 - t) * (B - D);
      if constexpr (kGradient) { out->dy_ds = D - C; out->dy_dt = D - B; }
    }
  } else {
    if (upper) {  // ABD
      const Sample ra = a_ptr[0], rb = a_ptr[1], rd = c_ptr[1];
      if (IsNoData(ra, k) || IsNoData(rb, k) || IsNoData(rd, k)) return false;
      const double A = Decode<Sample, kNormalize>(ra, k), B = Decode<Sample, kNormalize>(rb, k),
                   D = Decode<Sample, kNormalize>(rd, k);
      out->height = A + s * (B - A) + t * (D - B);
      if constexpr (kGradient) { out->dy_ds = B - A; out->dy_dt = D - B; }
    } else {  // ADC
      const Sample ra = a_ptr[0], rc = c_ptr[0], rd = c_ptr[1];
      if (IsNoData(ra, k) || IsNoData(rc, k) || IsNoData(rd, k)) return false;
      const double A = Decode<Sample, kNormalize>(ra, k), C = Decode<Sample, kNormalize>(rc, k),
                   D = Decode<Sample, kNormalize>(rd, k);
      out->height = A + s * (D - C) + t * (C - A);
      if constexpr (kGradient) { out->dy_ds = D - C; out->dy_dt = C - A; }
    }
  }
  return true;
}

// The A sample of cell (row, col) in its tile, or null for a tile that is a
// hole (or could not be loaded: the status says which).
template <typename Sample, bool kLazy>
[[gnu::always_inline]] inline const Sample* CellSamples(const KernelView& k, int64_t row, int64_t col, TileAccess* acc, QueryStatus* why) {
  // The usual 2^n + 1 tiles make the tile index a shift, not a division.
  const int64_t tile_row = k.tile_shift_rows >= 0 ? row >> k.tile_shift_rows : row / k.tile_step_rows;
  const int64_t tile_col = k.tile_shift_cols >= 0 ? col >> k.tile_shift_cols : col / k.tile_step_cols;
  const void* tile;
  if constexpr (kLazy) {
    tile = acc->Get(tile_row * k.tile_cols + tile_col);
    if (tile == nullptr) *why = acc->status;
  } else {
    (void)acc;
    tile = k.tiles[tile_row * k.tile_cols + tile_col];
    if (tile == nullptr) *why = QueryStatus::kNoData;
  }
  if (tile == nullptr) return nullptr;
  const int64_t local_row = row - tile_row * k.tile_step_rows;
  const int64_t local_col = col - tile_col * k.tile_step_cols;
  return static_cast<const Sample*>(tile) + local_row * k.tile_width + local_col;
}

// A point on the boundary of a triangle that is a hole may still be on the
// mesh: the edge or vertex it lies on belongs to a complete neighbour too
// (the cell's other triangle, or a triangle of the cell west, north or
// north-west of it), and is drawn. Heights agree along shared edges, so the
// first complete triangle that contains the point answers. Rare: taken only
// after a hole was met.
template <typename Sample, bool kNormalize, bool kGradient, bool kLazy>
[[gnu::noinline, gnu::cold]] QueryStatus EvaluateOnHoleBoundary(const KernelView& k, const CellPoint& p, FaceSample* out, TileAccess* acc,
                                   QueryStatus why) {
  const bool on_boundary =
      p.s == 0 || p.t == 0 || p.s == 1 || p.t == 1 || OnDiagonal(UsesBC(k, p.row, p.col), p.s, p.t);
  if (!on_boundary) return QueryStatus::kNoData;  // strictly inside a hole
  struct Candidate {
    int64_t row, col;
    double s, t;
  };
  Candidate cells[4];
  int n = 0;
  cells[n++] = {p.row, p.col, p.s, p.t};
  if (p.s == 0 && p.col > 0) cells[n++] = {p.row, p.col - 1, 1.0, p.t};
  if (p.t == 0 && p.row > 0) cells[n++] = {p.row - 1, p.col, p.s, 1.0};
  if (p.s == 0 && p.t == 0 && p.row > 0 && p.col > 0) cells[n++] = {p.row - 1, p.col - 1, 1.0, 1.0};
  for (int i = 0; i < n; ++i) {
    const Candidate& c = cells[i];
    QueryStatus tile_status = QueryStatus::kNoData;
    const Sample* a_ptr = CellSamples<Sample, kLazy>(k, c.row, c.col, acc, &tile_status);
    if (a_ptr == nullptr) {
      if (tile_status == QueryStatus::kUnavailable) why = tile_status;
      continue;
    }
    const bool bc = UsesBC(k, c.row, c.col);
    const bool on_diagonal = OnDiagonal(bc, c.s, c.t);
    for (const bool upper : {true, false}) {
      // Closed triangles: the diagonal and the cell's edges belong to both sides.
      if (!on_diagonal && InUpperTriangle(bc, c.s, c.t) != upper) continue;
      if (TriangleHeight<Sample, kNormalize, kGradient>(k, a_ptr, a_ptr + k.tile_width, bc, upper, c.s, c.t, out)) {
        return QueryStatus::kOk;
      }
    }
  }
  return why;
}

// Steps 2-4 of the seed for one point.
template <typename Sample, bool kNormalize, bool kGradient, bool kLazy>
inline QueryStatus Evaluate(const KernelView& k, double x, double z, FaceSample* out, TileAccess* acc) {
  const CellPoint p = LocateIn(k, x, z);
  if (p.status != QueryStatus::kOk) return p.status;
  // The usual 2^n + 1 tiles make the tile index a shift, not a division.
  const int64_t tile_row = k.tile_shift_rows >= 0 ? p.row >> k.tile_shift_rows : p.row / k.tile_step_rows;
  const int64_t tile_col = k.tile_shift_cols >= 0 ? p.col >> k.tile_shift_cols : p.col / k.tile_step_cols;
  const void* tile;
  if constexpr (kLazy) {
    tile = acc->Get(tile_row * k.tile_cols + tile_col);
    if (tile == nullptr) {
      if (acc->status == QueryStatus::kUnavailable) return acc->status;  // 503, whatever the neighbours say
      return EvaluateOnHoleBoundary<Sample, kNormalize, kGradient, kLazy>(k, p, out, acc, QueryStatus::kNoData);
    }
  } else {
    (void)acc;
    tile = k.tiles[tile_row * k.tile_cols + tile_col];
    if (tile == nullptr) {
      return EvaluateOnHoleBoundary<Sample, kNormalize, kGradient, kLazy>(k, p, out, acc, QueryStatus::kNoData);
    }
  }
  const int64_t local_row = p.row - tile_row * k.tile_step_rows;
  const int64_t local_col = p.col - tile_col * k.tile_step_cols;
  const Sample* a_ptr = static_cast<const Sample*>(tile) + local_row * k.tile_width + local_col;
  const bool bc = UsesBC(k, p.row, p.col);
  if (!TriangleHeight<Sample, kNormalize, kGradient>(k, a_ptr, a_ptr + k.tile_width, bc,
                                                     InUpperTriangle(bc, p.s, p.t), p.s, p.t, out)) {
    return EvaluateOnHoleBoundary<Sample, kNormalize, kGradient, kLazy>(k, p, out, acc, QueryStatus::kNoData);
  }
  return QueryStatus::kOk;
}

// Calls fn.template operator()<Sample, kNormalize>() for the surface's sample
// type, so each kernel is compiled once per type with no per-point switch.
template <typename Fn>
decltype(auto) DispatchSample(SampleType type, bool normalize, Fn&& fn) {
  switch (type) {
    case SampleType::kU8:
      return normalize ? fn.template operator()<uint8_t, true>() : fn.template operator()<uint8_t, false>();
    case SampleType::kU16:
      return normalize ? fn.template operator()<uint16_t, true>() : fn.template operator()<uint16_t, false>();
    case SampleType::kI16: return fn.template operator()<int16_t, false>();
    case SampleType::kF32: return fn.template operator()<float, false>();
  }
  return fn.template operator()<float, false>();
}

}  // namespace

std::array<double, 3> FaceNormalFromSlopes(double dy_ds, double dy_dt, double spacing_x, double spacing_z) {
  // s grows with +x, t with -z: dy/dx = dy_ds / dx, dy/dz = -dy_dt / dz.
  const double gx = dy_ds / spacing_x;
  const double gz = -dy_dt / spacing_z;
  const double len = std::sqrt(gx * gx + 1.0 + gz * gz);
  return {-gx / len, 1.0 / len, -gz / len};
}

const char* TriangulationName(Triangulation t) {
  switch (t) {
    case Triangulation::kBC: return "bc";
    case Triangulation::kAD: return "ad";
    case Triangulation::kAlternating: return "alternating";
  }
  return "?";
}

const char* QueryStatusName(QueryStatus s) {
  switch (s) {
    case QueryStatus::kOk: return "ok";
    case QueryStatus::kOutOfBounds: return "out_of_bounds";
    case QueryStatus::kNoData: return "no_data";
    case QueryStatus::kInvalid: return "invalid";
    case QueryStatus::kUnavailable: return "unavailable";
  }
  return "?";
}

namespace {
// Create's checks of the spec alone (no tile): the world's size in samples.
Status ValidateSpec(const SurfaceSpec& spec, size_t tile_slots, int64_t* rows_out, int64_t* cols_out) {
  const TileLayout& L = spec.layout;
  const GridFrame& f = spec.frame;
  if (!(f.spacing_x > 0 && std::isfinite(f.spacing_x) && f.spacing_z > 0 && std::isfinite(f.spacing_z))) {
    return InvalidArgument("cell spacing must be a finite number > 0, got " + ExactNumberText(f.spacing_x) +
                           ", " + ExactNumberText(f.spacing_z));
  }
  if (!std::isfinite(f.origin_x) || !std::isfinite(f.origin_z)) {
    return InvalidArgument("origin must be finite");
  }
  if (!std::isfinite(spec.encoding.scale) || !std::isfinite(spec.encoding.offset)) {
    return InvalidArgument("height scale and offset must be finite numbers");
  }
  if (L.tile_rows < 1 || L.tile_cols < 1) {
    return InvalidArgument("a terrain needs at least 1 x 1 tiles, got " + std::to_string(L.tile_rows) +
                           " x " + std::to_string(L.tile_cols));
  }
  if (L.tile_width < 2 || L.tile_height < 2) {
    return InvalidArgument("tiles need at least 2 x 2 samples (one cell), got " +
                           std::to_string(L.tile_width) + " x " + std::to_string(L.tile_height));
  }
  const int64_t rows = int64_t(L.tile_rows) * (L.tile_height - 1) + 1;
  const int64_t cols = int64_t(L.tile_cols) * (L.tile_width - 1) + 1;
  if (rows > (int64_t(1) << 31) || cols > (int64_t(1) << 31)) {
    return InvalidArgument("the world is too large: " + std::to_string(rows) + " x " +
                           std::to_string(cols) + " samples (at most 2^31 a side)");
  }
  if (tile_slots != size_t(L.tile_rows) * size_t(L.tile_cols)) {
    return InvalidArgument("expected " + std::to_string(int64_t(L.tile_rows) * L.tile_cols) + " tile slots, got " +
                           std::to_string(tile_slots));
  }
  *rows_out = rows;
  *cols_out = cols;
  return Status::Ok();
}
}  // namespace

Result<Surface> Surface::Create(const SurfaceSpec& spec, std::vector<std::optional<Tile>> tiles) {
  const TileLayout& L = spec.layout;
  int64_t rows = 0, cols = 0;
  TERRAIN_RETURN_IF_ERROR(ValidateSpec(spec, tiles.size(), &rows, &cols));

  const Tile* first = nullptr;
  for (const auto& t : tiles) {
    if (!t) continue;
    if (t->width() != L.tile_width || t->height() != L.tile_height) {
      return InvalidArgument(t->label() + ": tile is " + std::to_string(t->width()) + " x " +
                             std::to_string(t->height()) + " samples, expected " +
                             std::to_string(L.tile_width) + " x " + std::to_string(L.tile_height));
    }
    if (first == nullptr) {
      first = &*t;
    } else if (t->type() != first->type()) {
      return InvalidArgument(t->label() + ": tile holds " + SampleTypeName(t->type()) + " samples but " +
                             first->label() + " holds " + SampleTypeName(first->type()) +
                             "; all tiles of a terrain must share one sample type");
    }
  }

  // Neighbouring tiles share an edge; it must be the same samples in both.
  auto at = [&](int r, int c) -> const Tile* {
    const auto& t = tiles[size_t(r) * L.tile_cols + c];
    return t ? &*t : nullptr;
  };
  for (int r = 0; r < L.tile_rows; ++r) {
    for (int c = 0; c < L.tile_cols; ++c) {
      const Tile* here = at(r, c);
      if (!here) continue;
      if (const Tile* east = c + 1 < L.tile_cols ? at(r, c + 1) : nullptr) {
        TERRAIN_RETURN_IF_ERROR(CheckEdgeSeam(L.tile_width, L.tile_height, r, c, *here, *east, true));
      }
      if (const Tile* south = r + 1 < L.tile_rows ? at(r + 1, c) : nullptr) {
        TERRAIN_RETURN_IF_ERROR(CheckEdgeSeam(L.tile_width, L.tile_height, r, c, *here, *south, false));
      }
    }
  }

  // Tiles that meet only at a corner (their edge neighbours are holes) share
  // that one sample.
  for (int r = 0; r + 1 < L.tile_rows; ++r) {
    for (int c = 0; c + 1 < L.tile_cols; ++c) {
      const std::pair<const Tile*, const Tile*> diagonals[2] = {{at(r, c), at(r + 1, c + 1)}, {at(r, c + 1), at(r + 1, c)}};
      for (int k = 0; k < 2; ++k) {
        const auto [north, south] = diagonals[k];
        if (!north || !south) continue;
        TERRAIN_RETURN_IF_ERROR(CheckCornerSeam(L.tile_width, L.tile_height, r, c, k, *north, *south));
      }
    }
  }

  Surface s;
  s.spec_ = spec;
  s.sample_type_ = first ? first->type() : SampleType::kU16;
  s.rows_ = rows;
  s.cols_ = cols;
  s.max_c_ = double(cols - 1);
  s.max_d_ = double(rows - 1);
  s.tiles_ = std::move(tiles);
  s.tile_data_.reserve(s.tiles_.size());
  for (const auto& t : s.tiles_) s.tile_data_.push_back(t ? t->data() : nullptr);
  s.ComputeHeightRange();
  TERRAIN_RETURN_IF_ERROR(s.CheckHeightRange());
  return s;
}

Result<Surface> Surface::CreateLazy(const SurfaceSpec& spec, SampleType sample_type, std::vector<bool> present,
                                    std::shared_ptr<const TileProvider> provider, std::shared_ptr<TileCache> cache) {
  int64_t rows = 0, cols = 0;
  TERRAIN_RETURN_IF_ERROR(ValidateSpec(spec, present.size(), &rows, &cols));
  if (!provider || !cache) return InvalidArgument("a lazy surface needs a tile provider and a cache");
  const TileLayout& L = spec.layout;
  Surface s;
  s.spec_ = spec;
  s.sample_type_ = sample_type;
  s.rows_ = rows;
  s.cols_ = cols;
  s.max_c_ = double(cols - 1);
  s.max_d_ = double(rows - 1);
  s.lazy_ = std::make_shared<LazyTiles>(std::move(cache), std::move(provider), std::move(present), sample_type,
                                        L.tile_rows, L.tile_cols, L.tile_width, L.tile_height);
  s.ComputeLazyHeightRange();
  TERRAIN_RETURN_IF_ERROR(s.CheckHeightRange());
  return s;
}

Bounds Surface::bounds() const {
  const GridFrame& f = spec_.frame;
  return {f.origin_x, f.origin_x + double(cols_ - 1) * f.spacing_x,
          f.origin_z - double(rows_ - 1) * f.spacing_z, f.origin_z};
}

size_t Surface::sample_bytes() const {
  if (lazy_) return lazy_->bytes_resident();
  size_t total = 0;
  for (const auto& t : tiles_) total += t ? t->byte_size() : 0;
  return total;
}

namespace {
// The no-data value as a stored sample would hold it: a float tile stores
// float(nodata), so -9999.9 must be compared as float(-9999.9). NaN = none.
double NodataAsStored(const std::optional<double>& nodata, SampleType type) {
  if (!nodata) return kNaN;
  return type == SampleType::kF32 ? double(float(*nodata)) : *nodata;
}

KernelView MakeView(const SurfaceSpec& spec, SampleType sample_type, int64_t rows, int64_t cols, double max_c,
                    double max_d, const std::vector<const void*>& tile_data, LazyTiles* lazy = nullptr) {
  const auto& f = spec.frame;
  const auto& L = spec.layout;
  auto shift_of = [](int64_t step) { return (step & (step - 1)) == 0 ? std::countr_zero(uint64_t(step)) : -1; };
  return KernelView{f.origin_x, f.origin_z, f.spacing_x, f.spacing_z, max_c, max_d, rows, cols,
                    L.tile_height - 1, L.tile_width - 1, shift_of(L.tile_height - 1), shift_of(L.tile_width - 1),
                    L.tile_cols, L.tile_width, tile_data.data(), lazy,
                    spec.encoding.scale, spec.encoding.offset,
                    NodataAsStored(spec.encoding.nodata, sample_type), spec.triangulation,
                    spec.rows_run_north};
}

detail::GridBatchView BatchViewOf(const KernelView& k, SampleType type, bool normalize) {
  return detail::GridBatchView{k.origin_x, k.origin_z, k.spacing_x, k.spacing_z, k.max_c, k.max_d,
                               k.cols - 2, k.rows - 2, k.tile_step_rows, k.tile_step_cols,
                               k.tile_shift_rows, k.tile_shift_cols,
                               (k.rows - 1) / k.tile_step_rows, k.tile_cols, k.tile_width,
                               k.tiles, k.scale, k.offset, k.nodata, type, normalize, k.triangulation,
                               k.rows_run_north};
}

double RawAtPtr(const void* data, SampleType type, size_t i) {
  switch (type) {
    case SampleType::kU8: return static_cast<const uint8_t*>(data)[i];
    case SampleType::kU16: return static_cast<const uint16_t*>(data)[i];
    case SampleType::kI16: return static_cast<const int16_t*>(data)[i];
    case SampleType::kF32: return static_cast<const float*>(data)[i];
  }
  return 0;
}
}  // namespace

CellPoint Surface::Locate(double x, double z) const {
  return LocateIn(MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_), x, z);
}

HeightQuery Surface::Height(double x, double z) const {
  const KernelView k = MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_, lazy_.get());
  return DispatchSample(sample_type_, spec_.encoding.normalize, [&]<typename S, bool N>() {
    FaceSample face{};
    QueryStatus st;
    if (lazy_) {
      ReadSection section;
      TileAccess acc(lazy_.get());
      st = Evaluate<S, N, false, true>(k, x, z, &face, &acc);
    } else {
      st = Evaluate<S, N, false, false>(k, x, z, &face, nullptr);
    }
    return HeightQuery{st, st == QueryStatus::kOk ? face.height : kNaN};
  });
}

SurfaceQuery Surface::SurfaceAt(double x, double z, MetricScale scale) const {
  const KernelView k = MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_, lazy_.get());
  return DispatchSample(sample_type_, spec_.encoding.normalize, [&]<typename S, bool N>() {
    FaceSample face{};
    QueryStatus st;
    if (lazy_) {
      ReadSection section;
      TileAccess acc(lazy_.get());
      st = Evaluate<S, N, true, true>(k, x, z, &face, &acc);
    } else {
      st = Evaluate<S, N, true, false>(k, x, z, &face, nullptr);
    }
    if (st != QueryStatus::kOk) return SurfaceQuery{st, kNaN, {kNaN, kNaN, kNaN}, kNaN};
    // s grows with +x, t with -z: dy/dx = dy_ds / dx, dy/dz = -dy_dt / dz.
    const double gx = face.dy_ds / (k.spacing_x * scale.x);
    const double gz = -face.dy_dt / (k.spacing_z * scale.z);
    const double slope = std::atan(std::hypot(gx, gz)) * (180.0 / M_PI);
    return SurfaceQuery{st, face.height,
                        FaceNormalFromSlopes(face.dy_ds, face.dy_dt, k.spacing_x * scale.x, k.spacing_z * scale.z),
                        slope};
  });
}

template <typename Sample, bool kNormalize, bool kLazy>
void Surface::HeightsKernel(std::span<const Point2> points, std::span<double> out) const {
  const KernelView k = MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_, lazy_.get());
  const size_t n = std::min(points.size(), out.size());
  const Point2* in = points.data();
  double* dst = out.data();
  ReadSection section(kLazy);
  std::optional<TileAccess> lazy_access;
  TileAccess* acc = nullptr;
  if constexpr (kLazy) {
    acc = &lazy_access.emplace(lazy_.get());
    acc->release_on_switch = true;  // a batch through a world larger than the budget pins at most one tile
  }
  auto scalar = [&](size_t i) {
    FaceSample face{};  // initialised: GCC cannot see that only kOk reads it
    dst[i] = Evaluate<Sample, kNormalize, false, kLazy>(k, in[i].x, in[i].z, &face, acc) == QueryStatus::kOk
                 ? face.height
                 : kNaN;
  };
  detail::GridBatchView v = BatchViewOf(k, sample_type_, kNormalize);
  if constexpr (kLazy) {
    // The vector kernel reads the slots' pointers itself; a tile not
    // resident comes back to the scalar kernel, which loads it.
    v.tiles = lazy_->slot_pointers();
    v.tile_stride = int64_t(LazyTiles::slot_stride());
  }
  if (detail::VectorBatchKernelActive() && detail::VectorKernelSupports(v)) {
    // Four points a lane group; the points it leaves (edges, holes, bad
    // input, tiles not resident) come back by index for the scalar kernel.
    constexpr size_t kChunk = 512;
    uint32_t deferred[kChunk];
    [[maybe_unused]] uint32_t tiles_used[kLazy ? kChunk : 1];
    [[maybe_unused]] uint32_t last_tile = LazyTiles::kNoTile;  // one hit a tile switch, across chunks
    for (size_t base = 0; base < n; base += kChunk) {
      const size_t m = std::min(kChunk, n - base);
      const size_t left = detail::HeightsVector(v, in + base, m, dst + base, deferred, kLazy ? tiles_used : nullptr);
      if constexpr (kLazy) acc->hits += lazy_->TouchTiles(tiles_used, m, &last_tile);
      for (size_t j = 0; j < left; ++j) scalar(base + deferred[j]);
      if constexpr (kLazy) {
        // No pointer is held between chunks: tiles evicted meanwhile can go.
        acc->Forget();
        ReadSection::Refresh();
      }
    }
    return;
  }
  for (size_t i = 0; i < n; ++i) scalar(i);
}

void Surface::Heights(std::span<const Point2> points, std::span<double> out) const {
  DispatchSample(sample_type_, spec_.encoding.normalize, [&]<typename S, bool N>() {
    if (lazy_) {
      HeightsKernel<S, N, true>(points, out);
    } else {
      HeightsKernel<S, N, false>(points, out);
    }
  });
}

std::optional<double> Surface::VertexHeight(int64_t row, int64_t col) const {
  const auto& L = spec_.layout;
  ReadSection section(lazy_ != nullptr);
  std::optional<TileAccess> acc;
  if (lazy_) acc.emplace(lazy_.get());
  // A vertex on a seam belongs to several tiles with equal samples; take the
  // tile whose cells hold it as their top-left, falling back at the far edges.
  const int64_t tr = std::min<int64_t>(row / (L.tile_height - 1), L.tile_rows - 1);
  const int64_t tc = std::min<int64_t>(col / (L.tile_width - 1), L.tile_cols - 1);
  // A vertex on a seam next to a hole still has data in the other tile.
  for (int64_t dr = 0; dr <= 1; ++dr) {
    for (int64_t dc = 0; dc <= 1; ++dc) {
      const int64_t r = tr - dr, c = tc - dc;
      if (r < 0 || c < 0) continue;
      const int64_t lr = row - r * (L.tile_height - 1), lc = col - c * (L.tile_width - 1);
      if (lr >= L.tile_height || lc >= L.tile_width) continue;
      const size_t index = size_t(r) * L.tile_cols + size_t(c);
      const void* data = acc ? acc->Get(int64_t(index)) : tile_data_[index];
      if (data == nullptr) continue;
      const double raw = RawAtPtr(data, sample_type_, size_t(lr) * size_t(L.tile_width) + size_t(lc));
      if (raw != raw || raw == NodataAsStored(spec_.encoding.nodata, sample_type_)) return std::nullopt;
      const bool normalize = spec_.encoding.normalize &&
                             (sample_type_ == SampleType::kU8 || sample_type_ == SampleType::kU16);
      const double value = normalize ? raw / (sample_type_ == SampleType::kU8 ? 255.0 : 65535.0) : raw;
      return value * spec_.encoding.scale + spec_.encoding.offset;
    }
  }
  return std::nullopt;
}

bool Surface::CellCorners(int64_t row, int64_t col, CellHeights* out) const {
  if (row < 0 || col < 0 || row >= rows_ - 1 || col >= cols_ - 1) return false;
  const KernelView k = MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_, lazy_.get());
  const int64_t tile_row = row / k.tile_step_rows, tile_col = col / k.tile_step_cols;
  const int64_t index = tile_row * k.tile_cols + tile_col;
  ReadSection section(lazy_ != nullptr);
  std::optional<TileAccess> acc;
  if (lazy_) acc.emplace(lazy_.get());
  const void* tile = acc ? acc->Get(index) : k.tiles[index];
  if (tile == nullptr) return false;
  const int64_t offset = (row - tile_row * k.tile_step_rows) * k.tile_width + (col - tile_col * k.tile_step_cols);
  DispatchSample(sample_type_, spec_.encoding.normalize, [&]<typename S, bool N>() {
    const S* a = static_cast<const S*>(tile) + offset;
    const S* c = a + k.tile_width;
    auto decode = [&](S raw) { return IsNoData(raw, k) ? kNaN : Decode<S, N>(raw, k); };
    *out = CellHeights{decode(a[0]), decode(a[1]), decode(c[0]), decode(c[1])};
  });
  return true;
}

bool Surface::CellUsesBCDiagonal(int64_t row, int64_t col) const {
  return UsesBC(MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_), row, col);
}

void Surface::ComputeHeightRange() {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const KernelView k = MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_);
  for (const auto& tile : tiles_) {
    if (!tile) continue;
    DispatchSample(sample_type_, spec_.encoding.normalize, [&]<typename S, bool N>() {
      const S* p = tile->samples<S>();
      const size_t n = size_t(tile->width()) * size_t(tile->height());
      for (size_t i = 0; i < n; ++i) {
        if (IsNoData(p[i], k)) continue;
        const double h = Decode<S, N>(p[i], k);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    });
  }
  min_height_ = lo <= hi ? lo : kNaN;
  max_height_ = lo <= hi ? hi : kNaN;
}

Status Surface::CheckHeightRange() const {
  // Interpolation subtracts corner heights: their spread must be a finite
  // double too, or heights come out inf or NaN (a scale of 1e308).
  if (std::isnan(min_height_) || std::isfinite(max_height_ - min_height_)) return Status::Ok();
  return InvalidArgument("height.scale and height.offset take the samples to " + ExactNumberText(min_height_) + " .. " +
                         ExactNumberText(max_height_) + ", past what doubles can interpolate; use a smaller height.scale");
}

void Surface::ComputeLazyHeightRange() {
  // No tile is decoded: the widest range the stored type allows.
  bool any = false;
  for (size_t i = 0; i < lazy_->tile_count(); ++i) any = any || lazy_->present(i);
  if (!any) {
    min_height_ = max_height_ = kNaN;
    return;
  }
  const KernelView k = MakeView(spec_, sample_type_, rows_, cols_, max_c_, max_d_, tile_data_);
  double a = 0, b = 0;
  DispatchSample(sample_type_, spec_.encoding.normalize, [&]<typename S, bool N>() {
    a = Decode<S, N>(std::numeric_limits<S>::lowest(), k);
    b = Decode<S, N>(std::numeric_limits<S>::max(), k);
  });
  min_height_ = std::min(a, b);
  max_height_ = std::max(a, b);
}

}  // namespace terrain
