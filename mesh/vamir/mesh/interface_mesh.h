#pragma once
// The active interface's connectivity (paper section 4: "a mesh data structure with vertex-face
// incidence information"): an indexed face set in the manner of LosTopos, so non-manifold
// junction edges where three or more faces meet are allowed, with per-vertex incident faces,
// 1-ring neighbours, smoothing neighbours and domain-boundary constraints.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/grid.h"
#include "vamir/reconstruction.h"

namespace vamir::mesh {

/// A compressed list of lists (CSR): the items of list i are items[offsets[i] .. offsets[i+1]).
struct IndexLists {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> items;

  std::span<const std::uint32_t> operator[](std::size_t i) const {
    return {items.data() + offsets[i], std::size_t(offsets[i + 1] - offsets[i])};
  }
  std::size_t size() const { return offsets.size() - 1; }
};

/// Marks a missing face in InterfaceMesh::face_across.
inline constexpr std::uint32_t no_face = ~std::uint32_t(0);

/// How a vertex may move (section 5 with the domain boundary held in place).
enum class VertexRole : std::uint8_t {
  interface,       ///< on a two-material sheet (3D) or curve (2D), away from the domain boundary
  junction,        ///< on a junction: 3D a curve where the material pairs change or 3+ faces meet,
                   ///< 2D a point where the pairs change or 3+ segments meet
  boundary_patch,  ///< every face lies in one domain-boundary plane (moves sweep no volume)
};

/// Connectivity of a Reconstruction's faces (a 2D segment is a face whose vertex[2] == vertex[1]).
///
/// Smoothing neighbours (F_int = mean of them - p, section 5), chosen so that junction curves and
/// boundary lines smooth within themselves:
///  1. a 3D vertex on a junction curve takes its neighbours along junction edges; every other
///     vertex (2D junction points included) takes all its 1-ring neighbours;
///  2. of these, only the ones lying on every domain-boundary plane the vertex lies on are kept.
/// The list can end up empty (a fixed corner, an isolated junction point): then F_int = 0.
struct InterfaceMesh {
  int dimension = 3;
  IndexLists vertex_faces;  ///< incident faces of each vertex, ascending
  IndexLists neighbours;    ///< vertices sharing an edge (3D) or a segment (2D), ascending
  IndexLists smoothing;     ///< smoothing neighbours, ascending (see above)
  std::vector<VertexRole> role;
  /// Bit a set: the vertex lies on a domain-boundary plane perpendicular to axis a, so its
  /// coordinate a never changes (z is held in 2D). All three bits: a fixed corner.
  std::vector<std::uint8_t> held_axes;
  /// 3D: per face and edge k (from vertex k to vertex k + 1), the other face on that edge when
  /// exactly two faces share it, else no_face. Empty in 2D.
  std::vector<std::array<std::uint32_t, 3>> face_across;
};

/// The face's vertices: 3 for a triangle, 2 for a segment.
inline int face_vertex_count(int dimension) { return dimension == 3 ? 3 : 2; }

/// Builds the connectivity. A vertex lies on a domain plane when its coordinate equals the
/// domain's bound exactly (snap_to_domain makes that so).
/// \throw UsageError when a face names a vertex out of range.
InterfaceMesh interface_mesh(const Reconstruction& mesh, const Box& domain);

/// Moves coordinates within `tolerance` (world units) of a domain bound exactly onto it, so that
/// boundary vertices are recognized and held exactly.
void snap_to_domain(Reconstruction& mesh, const Box& domain, double tolerance);

/// The link condition of collapsing vertex v into its neighbour u (the edge collapses of the
/// active interface and of flat patches): exactly two faces on edge (v, u) (2D: one segment), and
/// the vertices adjacent to both v and u are those faces' third vertices. `faces_of_v`: v's faces;
/// `around_v`, `around_u`: their neighbours, ascending, without repeats.
bool collapse_keeps_link(const Reconstruction& mesh, std::span<const std::uint32_t> faces_of_v,
                         std::span<const std::uint32_t> around_v,
                         std::span<const std::uint32_t> around_u, std::uint32_t v, std::uint32_t u);

/// Drops the faces marked in `removed` (one flag per face) and the points no remaining face uses,
/// keeping the order of the rest.
void drop_faces(Reconstruction& mesh, const std::vector<char>& removed);

}  // namespace vamir::mesh
