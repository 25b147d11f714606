// The batch height kernel, four points at a time with AVX2 (x86-64 only; the
// CPU is asked at run time). Internal to core/surface.cc.
//
// It answers the common case only: a point strictly inside a cell of a
// loaded tile (more than kBoundsEpsilonCells from every grid line) whose four
// corners hold data; on a lazy surface, a tile not resident now is left to the
// scalar kernel, which loads it. Every other point (out of bounds, NaN, near a grid line where the
// scalar kernel snaps, in or next to a hole) is handed back to the scalar
// kernel, which has the one definition of those rules. The arithmetic is the
// scalar kernel's, operation for operation (same divisions, no fused
// multiply-add), so both give the same double, bit for bit; the tests compare
// them over random worlds.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/surface.h"

namespace terrain::detail {

// What the vector kernel reads; Surface fills it from its KernelView.
struct GridBatchView {
  double origin_x, origin_z, spacing_x, spacing_z;
  double max_c, max_d;  // cols - 1, rows - 1
  int64_t last_col, last_row;  // cols - 2, rows - 2: the last cell
  int64_t tile_step_rows, tile_step_cols;  // tile_height - 1, tile_width - 1
  int tile_shift_rows, tile_shift_cols;    // log2 of the steps, or -1
  int64_t tile_rows, tile_cols, tile_width;
  // Tile i's sample pointer (nullptr for a hole or, lazy, a tile not
  // resident) is the word at tiles + i * tile_stride bytes: 8 for an eager
  // surface's pointer array, the slot size for a lazy surface's slots.
  const void* tiles;
  double scale, offset;
  double nodata;  // NaN for none
  SampleType type;
  bool normalize;
  Triangulation triangulation;
  bool rows_run_north;
  int64_t tile_stride = 8;  // a multiple of 8
};

// True when this machine runs the vector kernel, and the kernel has not been
// switched off by SetVectorBatchKernel(false).
bool VectorBatchKernelActive();
// On by default where the CPU has AVX2; tests and benchmarks switch it off to
// compare against the scalar kernel.
void SetVectorBatchKernel(bool enabled);

// True when the kernel handles this world at all: grid sizes and tile
// offsets that fit its 32-bit lanes.
bool VectorKernelSupports(const GridBatchView& v);

// Writes out[i] for every point it answers, and the index of every other point
// to deferred[] (left for the scalar kernel, out[i] then undefined). Returns
// the number deferred. With `tiles_used`, also writes there the index of the
// tile point i read, or LazyTiles::kNoTile where it read none (for the
// cache's LRU). Requires VectorBatchKernelActive() and VectorKernelSupports(v).
size_t HeightsVector(const GridBatchView& v, const Point2* points, size_t n, double* out, uint32_t* deferred,
                     uint32_t* tiles_used = nullptr);

}  // namespace terrain::detail
