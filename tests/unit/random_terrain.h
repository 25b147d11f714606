// Random terrains for the core's tests: global grids of raw samples, cut into
// tiles that share their edge samples, the MeshOracle input for the same grid,
// and query points of every kind (interior, vertices, cell edges, diagonals,
// tile seams and corners, the closed boundary, just inside and outside).
//
// Frame: the core's (core/surface.h): row 0 north, column 0 west, sample
// (i, j) at x = origin_x + j*dx, z = origin_z - i*dz. Raw samples are held as
// doubles that are exactly representable in the sample type, so one grid can
// be stored as any tiling and decoded here without the core's code.
// Everything here is deterministic given the std::mt19937_64 passed in.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/surface.h"
#include "core/tile.h"
#include "unit/mesh_oracle.h"

namespace terrain::testing {

// Two answers of a height query are the same: bit-equal, or both NaN (a
// batch promises only "NaN where there is no height").
inline bool SameAnswer(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b) || (std::isnan(a) && std::isnan(b));
}

// The contract's decoding rule (API.md section 2), written out independently:
// value * scale + offset, unsigned integers first mapped to [0, 1] when
// normalize is on.
inline double DecodeSample(double raw, SampleType type, const HeightEncoding& e) {
  double v = raw;
  if (e.normalize && type == SampleType::kU8) v = raw / 255.0;
  if (e.normalize && type == SampleType::kU16) v = raw / 65535.0;
  return v * e.scale + e.offset;
}

// A raw sample that is a hole: NaN, or equal to the encoding's nodata.
inline bool IsHoleSample(double raw, const HeightEncoding& e) {
  return std::isnan(raw) || (e.nodata && raw == *e.nodata);
}

// A global grid of raw samples, row-major, row 0 north.
struct RawGrid {
  int64_t rows = 0, cols = 0;
  std::vector<double> raw;
  double& at(int64_t r, int64_t c) { return raw[size_t(r * cols + c)]; }
  double at(int64_t r, int64_t c) const { return raw[size_t(r * cols + c)]; }
};

inline double RandomRawSample(SampleType type, std::mt19937_64& rng) {
  switch (type) {
    case SampleType::kU8: return double(std::uniform_int_distribution<int>(0, 255)(rng));
    case SampleType::kU16: return double(std::uniform_int_distribution<int>(0, 65535)(rng));
    case SampleType::kI16: return double(std::uniform_int_distribution<int>(-32768, 32767)(rng));
    case SampleType::kF32:
      return double(float(std::uniform_real_distribution<double>(-1000.0, 1000.0)(rng)));
  }
  return 0;
}

inline RawGrid RandomGrid(SampleType type, int64_t rows, int64_t cols, std::mt19937_64& rng) {
  RawGrid g{rows, cols, std::vector<double>(size_t(rows * cols))};
  for (double& v : g.raw) v = RandomRawSample(type, rng);
  return g;
}

template <typename Sample>
std::vector<Sample> ConvertSamples(const std::vector<double>& raw) {
  std::vector<Sample> out(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) out[i] = static_cast<Sample>(raw[i]);
  return out;
}

// A tile of `type` holding the raw values (width * height of them, row-major).
inline Tile MakeTile(SampleType type, int width, int height, const std::vector<double>& raw,
                     std::string label) {
  switch (type) {
    case SampleType::kU8: return Tile::FromVector(type, width, height, ConvertSamples<uint8_t>(raw), label);
    case SampleType::kU16: return Tile::FromVector(type, width, height, ConvertSamples<uint16_t>(raw), label);
    case SampleType::kI16: return Tile::FromVector(type, width, height, ConvertSamples<int16_t>(raw), label);
    case SampleType::kF32: return Tile::FromVector(type, width, height, ConvertSamples<float>(raw), label);
  }
  return {};
}

inline std::string TileLabel(int r, int c) {
  return "tiles/r" + std::to_string(r) + "_c" + std::to_string(c) + ".png";
}

inline TileLayout Layout(int tile_rows, int tile_cols, int tile_width, int tile_height) {
  return TileLayout{tile_rows, tile_cols, tile_width, tile_height};
}
inline int64_t WorldRows(const TileLayout& L) { return int64_t(L.tile_rows) * (L.tile_height - 1) + 1; }
inline int64_t WorldCols(const TileLayout& L) { return int64_t(L.tile_cols) * (L.tile_width - 1) + 1; }

// The seed's centring: sample (0, 0) at (-width/2, +depth/2).
inline GridFrame CentredFrame(int64_t rows, int64_t cols, double dx, double dz) {
  return GridFrame{-0.5 * double(cols - 1) * dx, 0.5 * double(rows - 1) * dz, dx, dz};
}

// Cuts `grid` into the layout's tiles (shared edges); missing[r * tile_cols + c]
// makes tile (r, c) a hole.
inline std::vector<std::optional<Tile>> CutIntoTiles(const RawGrid& grid, SampleType type,
                                                     const TileLayout& L,
                                                     const std::vector<bool>& missing = {}) {
  std::vector<std::optional<Tile>> tiles;
  for (int r = 0; r < L.tile_rows; ++r) {
    for (int c = 0; c < L.tile_cols; ++c) {
      if (!missing.empty() && missing[size_t(r * L.tile_cols + c)]) {
        tiles.push_back(std::nullopt);
        continue;
      }
      std::vector<double> raw;
      raw.reserve(size_t(L.tile_width) * size_t(L.tile_height));
      for (int i = 0; i < L.tile_height; ++i) {
        for (int j = 0; j < L.tile_width; ++j) {
          raw.push_back(grid.at(int64_t(r) * (L.tile_height - 1) + i, int64_t(c) * (L.tile_width - 1) + j));
        }
      }
      tiles.push_back(MakeTile(type, L.tile_width, L.tile_height, raw, TileLabel(r, c)));
    }
  }
  return tiles;
}

// The oracle's view of the same world: decoded heights, the no-data mask and
// the cells of missing tiles.
inline MeshOracle::Grid OracleGridFor(const RawGrid& grid, SampleType type, const SurfaceSpec& spec,
                                      const std::vector<bool>& missing_tiles = {}) {
  MeshOracle::Grid g;
  g.rows = grid.rows;
  g.cols = grid.cols;
  g.origin_x = spec.frame.origin_x;
  g.origin_z = spec.frame.origin_z;
  g.dx = spec.frame.spacing_x;
  g.dz = spec.frame.spacing_z;
  g.triangulation = spec.triangulation;
  for (double raw : grid.raw) {
    const bool hole = IsHoleSample(raw, spec.encoding);
    g.heights.push_back(hole ? 0.0 : DecodeSample(raw, type, spec.encoding));
    g.nodata.push_back(hole);
  }
  if (!missing_tiles.empty()) {
    const TileLayout& L = spec.layout;
    for (int64_t i = 0; i + 1 < grid.rows; ++i) {
      for (int64_t j = 0; j + 1 < grid.cols; ++j) {
        const int64_t tr = i / (L.tile_height - 1), tc = j / (L.tile_width - 1);
        g.missing_cells.push_back(missing_tiles[size_t(tr * L.tile_cols + tc)]);
      }
    }
  }
  return g;
}

enum class PointKind : uint8_t {
  kInterior,
  kVertex,
  kRowLine,      // on a horizontal cell edge (d integer)
  kColLine,      // on a vertical cell edge (c integer)
  kDiagonalBC,   // on the B-C diagonal of a cell (s + t = 1)
  kDiagonalAD,   // on the A-D diagonal of a cell (s = t)
  kTileSeam,     // on a shared tile edge
  kTileCorner,   // where four tiles meet
  kEastEdge,     // c = cols - 1
  kSouthEdge,    // d = rows - 1
  kWestEdge,     // c = 0
  kNorthEdge,    // d = 0
  kCorner,       // one of the four world corners
  kNearOutside,  // 1e-10 cells outside an edge: counts as on it
  kJustOutside,  // 1e-6 cells outside an edge: out of bounds
  kFarOutside,
};

inline const char* PointKindName(PointKind k) {
  switch (k) {
    case PointKind::kInterior: return "interior";
    case PointKind::kVertex: return "vertex";
    case PointKind::kRowLine: return "row_line";
    case PointKind::kColLine: return "col_line";
    case PointKind::kDiagonalBC: return "diagonal_bc";
    case PointKind::kDiagonalAD: return "diagonal_ad";
    case PointKind::kTileSeam: return "tile_seam";
    case PointKind::kTileCorner: return "tile_corner";
    case PointKind::kEastEdge: return "east_edge";
    case PointKind::kSouthEdge: return "south_edge";
    case PointKind::kWestEdge: return "west_edge";
    case PointKind::kNorthEdge: return "north_edge";
    case PointKind::kCorner: return "corner";
    case PointKind::kNearOutside: return "near_outside";
    case PointKind::kJustOutside: return "just_outside";
    case PointKind::kFarOutside: return "far_outside";
  }
  return "?";
}

inline bool KindIsInside(PointKind k) { return k != PointKind::kJustOutside && k != PointKind::kFarOutside; }

struct QueryPoint {
  double x, z;      // local space
  double c, d;      // the intended cell-space position (c east, d south, in cells)
  PointKind kind;
};

// `per_kind` points of every kind that the world's shape allows (no seams in
// a one-tile world).
inline std::vector<QueryPoint> MakeQueryPoints(const SurfaceSpec& spec, int64_t rows, int64_t cols,
                                               std::mt19937_64& rng, int per_kind) {
  const GridFrame& f = spec.frame;
  const TileLayout& L = spec.layout;
  const double max_c = double(cols - 1), max_d = double(rows - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uc = [&] { return unit(rng) * max_c; };
  auto ud = [&] { return unit(rng) * max_d; };
  auto ic = [&] { return double(std::uniform_int_distribution<int64_t>(0, cols - 1)(rng)); };
  auto id = [&] { return double(std::uniform_int_distribution<int64_t>(0, rows - 1)(rng)); };
  auto cell_c = [&] { return double(std::uniform_int_distribution<int64_t>(0, cols - 2)(rng)); };
  auto cell_d = [&] { return double(std::uniform_int_distribution<int64_t>(0, rows - 2)(rng)); };
  std::vector<QueryPoint> out;
  auto add = [&](double c, double d, PointKind k) {
    out.push_back({f.origin_x + c * f.spacing_x, f.origin_z - d * f.spacing_z, c, d, k});
  };
  // Pushes a boundary position outward by `delta` cells on a random side.
  auto outside = [&](double delta, PointKind k) {
    switch (std::uniform_int_distribution<int>(0, 7)(rng)) {
      case 0: add(-delta, ud(), k); break;
      case 1: add(max_c + delta, ud(), k); break;
      case 2: add(uc(), -delta, k); break;
      case 3: add(uc(), max_d + delta, k); break;
      case 4: add(-delta, -delta, k); break;
      case 5: add(max_c + delta, -delta, k); break;
      case 6: add(-delta, max_d + delta, k); break;
      default: add(max_c + delta, max_d + delta, k); break;
    }
  };
  for (int n = 0; n < per_kind; ++n) {
    add(uc(), ud(), PointKind::kInterior);
    add(ic(), id(), PointKind::kVertex);
    add(uc(), id(), PointKind::kRowLine);
    add(ic(), ud(), PointKind::kColLine);
    {
      const double u = unit(rng);
      add(cell_c() + u, cell_d() + (1.0 - u), PointKind::kDiagonalBC);
    }
    {
      const double u = unit(rng);
      add(cell_c() + u, cell_d() + u, PointKind::kDiagonalAD);
    }
    if (L.tile_cols > 1 || L.tile_rows > 1) {
      const bool vertical = L.tile_rows == 1 || (L.tile_cols > 1 && unit(rng) < 0.5);
      if (vertical) {
        const int k = std::uniform_int_distribution<int>(1, L.tile_cols - 1)(rng);
        add(double(k) * (L.tile_width - 1), unit(rng) < 0.3 ? id() : ud(), PointKind::kTileSeam);
      } else {
        const int k = std::uniform_int_distribution<int>(1, L.tile_rows - 1)(rng);
        add(unit(rng) < 0.3 ? ic() : uc(), double(k) * (L.tile_height - 1), PointKind::kTileSeam);
      }
      const int kc = std::uniform_int_distribution<int>(0, L.tile_cols)(rng);
      const int kr = std::uniform_int_distribution<int>(0, L.tile_rows)(rng);
      add(double(kc) * (L.tile_width - 1), double(kr) * (L.tile_height - 1), PointKind::kTileCorner);
    }
    add(max_c, unit(rng) < 0.3 ? id() : ud(), PointKind::kEastEdge);
    add(unit(rng) < 0.3 ? ic() : uc(), max_d, PointKind::kSouthEdge);
    add(0.0, ud(), PointKind::kWestEdge);
    add(uc(), 0.0, PointKind::kNorthEdge);
    const int corner = n % 4;
    add(corner & 1 ? max_c : 0.0, corner & 2 ? max_d : 0.0, PointKind::kCorner);
    outside(1e-10, PointKind::kNearOutside);
    outside(1e-6, PointKind::kJustOutside);
    outside(1.0 + unit(rng) * 1e6, PointKind::kFarOutside);
  }
  return out;
}

}  // namespace terrain::testing
