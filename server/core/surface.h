// Surface: a tiled heightmap world and the seed's cell/triangle interpolation.
//
// Frame (the seed's, ../shared/seed/README.md): local space has x east, z north,
// y up. Internally the world is one grid of rows() x cols() samples whose row 0
// is the north edge and column 0 the west edge; sample (row i, col j) stands at
//     x = origin_x + j * spacing_x,   z = origin_z - i * spacing_z.
// Loaders turn grids whose rows run north into this orientation before they
// get here.
//
// Cells: cell (row, col) has corners
//     A*--*B     A = (row, col)      B = (row, col + 1)
//     |  / |     C = (row + 1, col)  D = (row + 1, col + 1)
//     |/   |     s grows east from A (0..1), t grows south from A (0..1).
//     C*--*D
// Triangulations: bc (the seed's) splits along B-C into ABC (s + t <= 1) and
// DCB; ad splits along A-D into ABD (s >= t) and ADC; alternating uses bc
// where the cell's global row + col is even, ad where it is odd (rows counted
// in the manifest's own row direction). Points exactly on a diagonal belong to
// the first-named triangle (ABC, ABD), the same triangle the height formula
// takes, so heights and normals always describe one rendered face.
//
// Tiles: the world is tile_rows x tile_cols tiles of tile_height x tile_width
// samples that share their edge samples (tile (r, c)'s last column is tile
// (r, c + 1)'s first), so every cell lies in exactly one tile. A missing tile
// is a hole: its cells have no height.
//
// Bounds are closed: the far east column, far south row and corners have
// heights (they belong to the last cell, with s or t equal to 1), and a point
// within kBoundsEpsilonCells of the edge (in cell units) counts as on it.
//
// Lazy mode (CreateLazy, --cache-mb > 0): tiles are loaded on first use
// through a TileProvider and evicted by the process's TileCache
// (core/tile_cache.h). Queries answer exactly as an eager Surface over the
// same tiles would, except that a tile that cannot be loaded now answers
// kUnavailable (NaN in Heights) and is reported to the thread's
// TileFailureScope. Every method that reads samples runs inside a
// ReadSection, so evicted tiles are freed only after the query ends. The
// eager path is untouched (a lazy surface dispatches to separate kernels).
// Seams of a lazy surface are checked when a tile loads, against the
// neighbours resident then; a disagreeing tile is refused (kUnavailable).
//
// Thread safety: immutable after Create; every method is const and lock-free
// on its hit path, safe to call from any number of threads at once.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/status.h"
#include "core/tile.h"
#include "core/tile_cache.h"

namespace terrain {

enum class Triangulation : uint8_t { kBC, kAD, kAlternating };
const char* TriangulationName(Triangulation t);  // "bc", "ad", "alternating"

// A query point in local space. Two doubles, standard layout: an array of
// (x, z) little-endian float64 pairs can be viewed as a span of these.
struct Point2 {
  double x;
  double z;
};
static_assert(sizeof(Point2) == 16);

// Why a query has (or has no) height.
enum class QueryStatus : uint8_t {
  kOk,
  kOutOfBounds,  // outside the terrain's closed rectangle
  kNoData,       // inside, but on a hole (a missing tile or a no-data sample)
  kInvalid,      // NaN, infinity, or so large its cell index does not fit an integer
  kUnavailable,  // a lazy tile could not be loaded now (I/O or decoding error); retried next time
};
// "ok", "out_of_bounds", "no_data", "invalid", "unavailable"
const char* QueryStatusName(QueryStatus s);

// How stored samples become heights: value * scale + offset, with unsigned
// integer values first mapped to [0, 1] (value / 255 or / 65535) when
// `normalize` is on. A raw sample equal to `nodata` (and any NaN float sample)
// is a hole.
struct HeightEncoding {
  double scale = 1.0;
  double offset = 0.0;
  bool normalize = true;
  std::optional<double> nodata;
};

// Where the grid stands in local space. spacing_* are world units between
// adjacent samples, > 0; origin is the position of internal sample (0, 0),
// the north-west corner.
struct GridFrame {
  double origin_x = 0.0;
  double origin_z = 0.0;
  double spacing_x = 1.0;
  double spacing_z = 1.0;
};

struct TileLayout {
  int tile_rows = 1;    // tiles north to south
  int tile_cols = 1;    // tiles west to east
  int tile_width = 0;   // samples west to east in every tile, >= 2
  int tile_height = 0;  // samples north to south in every tile, >= 2
};

struct SurfaceSpec {
  GridFrame frame;
  TileLayout layout;
  HeightEncoding encoding;
  Triangulation triangulation = Triangulation::kBC;
  // True when the manifest's rows run north; only changes which cells count
  // as even for the alternating triangulation.
  bool rows_run_north = false;
};

// Metres per local unit along x and along z at a point: (1, 1) for enu and
// utm, the ellipsoid's radii of curvature for geographic grids.
struct MetricScale {
  double x = 1.0;
  double z = 1.0;
};

struct Bounds {
  double min_x, max_x, min_z, max_z;
};

struct HeightQuery {
  QueryStatus status;
  double height;  // NaN unless status is kOk
};

// The rendered face under a point: its height, unit normal (y up) and slope.
struct SurfaceQuery {
  QueryStatus status;
  double height;                 // NaN unless kOk
  std::array<double, 3> normal;  // (nx, ny, nz), ny > 0; NaN unless kOk
  double slope_deg;              // angle between the face and the horizontal
};

// A point in cell space: the cell it lies in and its position inside it.
struct CellPoint {
  QueryStatus status;  // kOk, kOutOfBounds or kInvalid
  int64_t row, col;    // the cell's top-left (A) sample
  double s, t;         // in [0, 1]
};

// A cell's corner heights (see the diagram above); NaN where a corner has no data.
struct CellHeights {
  double a, b, c, d;
};

// The unit normal (y up) of a planar face whose height grows by dy_ds per
// cell eastward and dy_dt per cell southward, on cells of spacing_x by
// spacing_z world units (already in metres where the grid is in degrees).
// The one formula for every normal the service reports.
std::array<double, 3> FaceNormalFromSlopes(double dy_ds, double dy_dt, double spacing_x, double spacing_z);

class Surface {
 public:
  // A point this close (in cells) outside the grid's edge counts as on it;
  // the same tolerance snaps points to grid lines and diagonals.
  static constexpr double kBoundsEpsilonCells = 1e-9;

  // Builds the world from tile_rows * tile_cols tiles in row-major order
  // (north-west first); std::nullopt is a hole. Fails when a tile's size or
  // sample type differs from the layout's, when the spec is out of range, or
  // when two neighbouring tiles disagree on a shared edge sample (the message
  // names both tiles' labels and the sample).
  static Result<Surface> Create(const SurfaceSpec& spec, std::vector<std::optional<Tile>> tiles);

  // A lazy world: `present[i]` tells whether tile i (row-major, north-west
  // first) exists; present tiles are loaded by `provider` on first use and
  // must then be tile_width x tile_height samples of `sample_type` (a tile
  // that is not answers kUnavailable). Validates the spec like Create; reads
  // no tile.
  static Result<Surface> CreateLazy(const SurfaceSpec& spec, SampleType sample_type, std::vector<bool> present,
                                    std::shared_ptr<const TileProvider> provider, std::shared_ptr<TileCache> cache);

  bool lazy() const { return lazy_ != nullptr; }
  // The lazy slots (null for an eager surface); for metrics and tests.
  const LazyTiles* lazy_tiles() const { return lazy_.get(); }

  int64_t rows() const { return rows_; }  // samples north to south
  int64_t cols() const { return cols_; }  // samples west to east
  const SurfaceSpec& spec() const { return spec_; }
  SampleType sample_type() const { return sample_type_; }
  Bounds bounds() const;
  // Lowest and highest vertex height with data; NaN when there is none.
  // A lazy surface decodes nothing at start: these are then the widest range
  // its sample type and encoding allow (a bound, not the data's range).
  double min_height() const { return min_height_; }
  double max_height() const { return max_height_; }
  // Bytes of sample memory held by the tiles (lazy: those resident now).
  size_t sample_bytes() const;

  // Local space -> cell space (step 1 of the seed), with the closed-bounds rule.
  CellPoint Locate(double x, double z) const;

  // The height at (x, z), or why there is none.
  HeightQuery Height(double x, double z) const;

  // The face under (x, z): height, normal and slope. `scale` gives metres
  // per local unit, so that normals and slopes of grids in degrees are in
  // metres (heights are always taken as metres then).
  SurfaceQuery SurfaceAt(double x, double z, MetricScale scale = {}) const;

  // The batch fast path: out[i] = height at points[i], NaN where there is none.
  // out.size() must equal points.size(). No allocation, one tight loop.
  void Heights(std::span<const Point2> points, std::span<double> out) const;

  // The decoded corner heights of cell (row, col); a corner without data is
  // NaN. False when the cell is outside the grid (rows() - 1 x cols() - 1
  // cells) or in a missing tile. The fast path for walking cells (rays, discs).
  bool CellCorners(int64_t row, int64_t col, CellHeights* out) const;

  // The decoded height of one vertex, or nullopt for no-data or a hole.
  // Precondition: 0 <= row < rows(), 0 <= col < cols().
  std::optional<double> VertexHeight(int64_t row, int64_t col) const;

  // True when cell (row, col) is split along B-C, false when along A-D.
  bool CellUsesBCDiagonal(int64_t row, int64_t col) const;

 private:
  Surface() = default;
  template <typename Sample, bool kNormalize, bool kLazy>
  void HeightsKernel(std::span<const Point2> points, std::span<double> out) const;
  void ComputeHeightRange();
  void ComputeLazyHeightRange();
  Status CheckHeightRange() const;

  SurfaceSpec spec_;
  SampleType sample_type_ = SampleType::kU8;
  int64_t rows_ = 0, cols_ = 0;
  double max_c_ = 0, max_d_ = 0;  // cols_ - 1, rows_ - 1 as doubles
  std::vector<std::optional<Tile>> tiles_;
  std::vector<const void*> tile_data_;  // per tile, nullptr for a hole: the kernel's view
  double min_height_ = 0, max_height_ = 0;
  std::shared_ptr<LazyTiles> lazy_;  // lazy mode only; tiles_ and tile_data_ are then empty
};

}  // namespace terrain
