#pragma once
// Per-material closed surfaces of a multi-material interface mesh.
//
// The multi-material mesh itself is an indexed face set (Reconstruction: faces with the material
// on either side) because a halfedge structure cannot hold it: where three or more materials meet
// along an edge, three or more faces share that edge, and OpenMesh refuses such a "complex edge".
// Each single material's region, though, is bounded by a closed surface that can be made a
// 2-manifold: this module extracts it, oriented outward, as an OpenMesh triangle mesh.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstdint>
#include <string>

#include "vamir/reconstruction.h"

namespace vamir::analysis {

/// Double-precision points, so that volumes and positions survive the round trip exactly.
struct SurfaceTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using SurfaceMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits>;

/// The closed surface of `material`'s region, in world units: every face with the material on
/// exactly one side, oriented so its normal points out of the region.
///
/// Where the region touches itself along an edge or at a vertex only (two blocks sharing an edge
/// or a corner, a checkerboard of subcells), its faces around that edge are paired by angle, each
/// pair bounding one wedge of the region, and the touching vertices are duplicated, one copy per
/// fan of faces around them, so the result is a 2-manifold with no boundary. Where one vertex copy
/// per fan is not enough (the region's two sheets along an edge are joined again at both of its
/// ends), each sheet's copy of that edge gets its own midpoint vertex, splitting the triangles on
/// it in two; the geometry is unchanged. Faces with the same material on both sides are ignored.
/// \throw UsageError when the reconstruction is not 3D or `material` < 0.
/// \throw InputError when a face names a vertex out of range or repeats a vertex, or when the
/// region is not closed: some edge of its boundary is not matched by an oppositely oriented face.
SurfaceMesh region_surface(const Reconstruction& reconstruction, MaterialId material);

/// The connectivity of one material's region, from its boundary with touching points split as
/// in region_surface. 2D and 3D.
struct RegionComponents {
  /// Connected components of the region's boundary: closed surfaces (3D) or closed curves (2D).
  /// A ball with a cavity has 2, two blocks touching along an edge have 2.
  int surface_components = 0;
  /// Connected pieces of the region (interiors joined through faces, not through a shared edge or
  /// vertex alone): the boundary components enclosing positive volume, since each piece has
  /// exactly one outer boundary, oriented outward, and its cavities enclose negative volume.
  int solid_components = 0;
  /// Boundary sides without a matching face: edges (3D) or segment endpoints (2D); 0 when closed.
  std::int64_t open_sides = 0;
  /// The region's volume (area in 2D), world units, by the divergence theorem.
  double volume = 0;
};

/// \throw UsageError when `material` < 0; InputError on a face naming a vertex out of range.
RegionComponents region_components(const Reconstruction& reconstruction, MaterialId material);

enum class SurfaceEncoding { binary, ascii };

struct SurfaceWriteOptions {
  SurfaceEncoding encoding = SurfaceEncoding::binary;  ///< PLY and STL; OBJ is always ascii
};

/// Writes `surface` to `path`, the format chosen by the extension (.ply, .obj, .stl, any letter
/// case), through a temporary file renamed on success. PLY and OBJ keep double-precision
/// coordinates (write_surface), so read_region gives back the same volumes; STL holds single
/// precision by its format (written by OpenMesh).
/// \throw UsageError on another extension; InputError when the file cannot be written.
void write_region_surface(const SurfaceMesh& surface, const std::string& path,
                          const SurfaceWriteOptions& options = {});

}  // namespace vamir::analysis
