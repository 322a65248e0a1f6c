#pragma once
// An OpenFOAM polyMesh directory (OpenFOAM User Guide, "Mesh description"): points, faces as
// point lists, each face's owner cell, each internal face's neighbour cell, and the boundary
// patches (named ranges of the boundary faces, which follow the internal faces).
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/openfoam/foam_lists.h"
#include "vamir/vec.h"

namespace vamir::inline openfoam {

struct Patch {
  std::string name;
  std::string type;        ///< e.g. wall, patch, empty, symmetryPlane, processor
  std::int64_t start = 0;  ///< first face
  std::int64_t size = 0;   ///< number of faces
};

struct PolyMesh {
  std::string directory;            ///< the polyMesh directory, for messages
  std::vector<Vec3> points;         ///< world units
  CompactLists faces;               ///< each face's point labels, counter-clockwise seen from owner
  std::vector<std::int64_t> owner;  ///< one per face
  std::vector<std::int64_t> neighbour;  ///< one per internal face (faces 0 .. size-1)
  std::int64_t cell_count = 0;          ///< 1 + the largest owner or neighbour label
  std::vector<Patch> patches;

  std::int64_t face_count() const { return faces.size(); }
};

/// Reads `directory` (a case's constant/polyMesh), every file ascii or binary, plain or .gz.
/// The faces file may be a faceList or a faceCompactList (the class in its header says which).
/// \throw InputError, one line naming the file, when a file is missing, malformed or truncated,
/// exceeds the mesh limits of limits.h, or a label is out of range: a face's point, an owner or
/// neighbour cell, or a patch's face range; or when list sizes disagree (owner vs faces).
PolyMesh read_poly_mesh(const std::string& directory);

}  // namespace vamir::openfoam
