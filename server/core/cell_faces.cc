#include "core/cell_faces.h"

#include <cmath>

namespace terrain {

bool GetCellFaces(const Surface& surface, int64_t row, int64_t col, CellFacePair* out) {
  CellHeights h;
  if (!surface.CellCorners(row, col, &h)) return false;
  const GridFrame& f = surface.spec().frame;
  const double sx = f.spacing_x, sz = f.spacing_z;
  // Corners relative to A: B is east (+x), C south (-z).
  const Vec3 A{0, h.a, 0}, B{sx, h.b, 0}, C{0, h.c, -sz}, D{sx, h.d, -sz};
  out->anchor_x = f.origin_x + double(col) * sx;
  out->anchor_z = f.origin_z - double(row) * sz;
  out->uses_bc = surface.CellUsesBCDiagonal(row, col);
  auto face = [](Vec3 p, Vec3 q, Vec3 r, double dy_ds, double dy_dt) {
    return CellFace{{p, q, r}, !(std::isnan(p.y) || std::isnan(q.y) || std::isnan(r.y)), dy_ds, dy_dt};
  };
  // Each face lists the triangle's corners in one winding (counter-clockwise
  // on a map with east right and north up), with the slopes of surface.cc's
  // formulas for that triangle.
  if (out->uses_bc) {
    out->first = face(A, C, B, h.b - h.a, h.c - h.a);   // ABC
    out->second = face(D, B, C, h.d - h.c, h.d - h.b);  // DCB
  } else {
    out->first = face(A, D, B, h.b - h.a, h.d - h.b);   // ABD
    out->second = face(A, C, D, h.d - h.c, h.c - h.a);  // ADC
  }
  return true;
}

Vec3 FaceNormal(const CellFace& face, const GridFrame& frame, MetricScale scale) {
  const auto n = FaceNormalFromSlopes(face.dy_ds, face.dy_dt, frame.spacing_x * scale.x, frame.spacing_z * scale.z);
  return {n[0], n[1], n[2]};
}

}  // namespace terrain
