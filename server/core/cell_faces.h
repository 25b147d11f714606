// CellFaces: the two rendered triangles of one grid cell, in world space.
//
// The triangulation rule of surface.h, as explicit triangles for the queries
// that walk cells (rays, discs, profiles). Corner positions are given
// relative to the cell's A corner (x - x_A, y, z - z_A), which keeps the
// arithmetic exact-ish for worlds with large coordinates (UTM eastings).
#pragma once

#include <array>
#include <cstdint>

#include "core/surface.h"
#include "core/vec3.h"

namespace terrain {

struct CellFace {
  std::array<Vec3, 3> v;  // relative to the cell's A corner
  bool has_data;          // false when a corner is no-data
  double dy_ds, dy_dt;    // the face's height change per cell east / south
};

struct CellFacePair {
  double anchor_x, anchor_z;  // world position of corner A
  CellFace first;             // ABC (bc) or ABD (ad): the triangle that owns the diagonal
  CellFace second;            // DCB (bc) or ADC (ad)
  bool uses_bc;
};

// The faces of cell (row, col); false outside the grid or in a missing tile.
bool GetCellFaces(const Surface& surface, int64_t row, int64_t col, CellFacePair* out);

// The unit normal of a face, y up: the same numbers SurfaceAt gives for a
// point on that face with the same metric scale (FaceNormalFromSlopes).
Vec3 FaceNormal(const CellFace& face, const GridFrame& frame, MetricScale scale = {});

}  // namespace terrain
