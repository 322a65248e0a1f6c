#pragma once
// Sample reconstructions shared by reconstruction_io_test and reconstruction_io_tool.
#include <map>

#include "vamir/reconstruction.h"

namespace vamir::samples {

/// 2D: the rectangle [0, 2] x [0, 1], material 0 left of x = 1/3 and material 2 right of it,
/// with a counter-clockwise (outward) boundary. 3D: a hexahedron of material 0 (the unit cube
/// with the corner (0, 1, 1) moved to (0, 1/3, 1)), outward triangles, material 2 beyond x = 1.
/// 1/3 needs all 17 digits to round-trip; material 1 is named but unused.
inline Reconstruction sample_reconstruction(int dimension) {
  Reconstruction r;
  r.dimension = dimension;
  r.materials = {"liquid water", "air", "100% steel"};
  const double a = 1.0 / 3.0;
  if (dimension == 2) {
    r.points = {{0, 0, 0}, {a, 0, 0}, {2, 0, 0}, {2, 1, 0}, {a, 1, 0}, {0, 1, 0}};
    const auto segment = [](std::uint32_t p, std::uint32_t q, MaterialId front, MaterialId back) {
      return Face{{p, q, q}, front, back};
    };
    r.faces = {segment(0, 1, -1, 0), segment(1, 2, -1, 2), segment(2, 3, -1, 2),
               segment(3, 4, -1, 2), segment(4, 5, -1, 0), segment(5, 0, -1, 0),
               segment(1, 4, 2, 0)};
    return r;
  }
  r.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, a, 1}};
  const std::uint32_t quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                     {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  for (int q = 0; q < 6; ++q) {
    const MaterialId front = q == 5 ? 2 : outside_material;
    r.faces.push_back({{quads[q][0], quads[q][1], quads[q][2]}, front, 0});
    r.faces.push_back({{quads[q][0], quads[q][2], quads[q][3]}, front, 0});
  }
  return r;
}

/// Signed volume (area in 2D) of every material's region by the divergence theorem: each face
/// adds its share to the region on its back and subtracts it from the one on its front.
inline std::map<MaterialId, double> divergence_volumes(const Reconstruction& r) {
  std::map<MaterialId, double> v;
  for (const Face& f : r.faces) {
    const Vec3& p = r.points[f.vertex[0]];
    const Vec3& q = r.points[f.vertex[1]];
    const Vec3& s = r.points[f.vertex[2]];
    const double share = r.dimension == 2 ? (p.x * q.y - q.x * p.y) / 2 : dot(p, cross(q, s)) / 6;
    v[f.back] += share;
    v[f.front] -= share;
  }
  return v;
}

}  // namespace vamir::samples
