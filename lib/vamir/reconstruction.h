#pragma once
// The plain result every strategy and baseline returns and the metric scores
// (docs/ARCHITECTURE.md, "The Reconstruction contract"): a set of faces, each with the material
// on its front and on its back.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/vec.h"

namespace vamir {

/// The material id of the outside of the domain, on the outer side of domain-boundary faces.
inline constexpr MaterialId outside_material = -1;

/// A triangle (3D) or a segment (2D: vertex[2] unused and equal to vertex[1]).
/// Front is the side the normal points to: in 3D the right-hand-rule normal of
/// (vertex[0], vertex[1], vertex[2]); in 2D for a segment p -> q the normal (q.y - p.y, p.x - q.x).
struct Face {
  std::array<std::uint32_t, 3> vertex{};
  MaterialId front = outside_material;
  MaterialId back = outside_material;
};

/// A multi-material interface mesh in world units. Every material's region is closed by the faces
/// that carry it on one side (faces on the domain boundary carry outside_material on the outside).
struct Reconstruction {
  int dimension = 3;
  std::vector<Vec3> points;  ///< in 2D, z = 0
  std::vector<Face> faces;
  std::vector<std::string> materials;  ///< names; may be empty when unknown
};

}  // namespace vamir
