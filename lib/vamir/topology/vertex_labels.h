#pragma once
// The partial vertex labeling of rule-based marching (paper section 3.2): vertex labels implied
// by the volume fractions, never forced. A vertex's label is the material at that grid node when
// the rules can tell, else undefined.
#include <cstdint>
#include <vector>

#include "vamir/problem.h"

namespace vamir::inline topology {

/// The rule that labeled a vertex.
enum class LabelRule : std::uint8_t {
  none,          ///< undefined: no rule applies, or the rules disagree
  pure_cells,    ///< the pure cells around the vertex are all of one material
  neighborhood,  ///< exactly one material is present (> mixed_threshold) in every cell around it
  propagated,    ///< joined to labeled vertices by edges or faces the interface cannot cross
};

/// What the edge (and, in 3D, face) rules say about an interface crossing it.
enum class Crossing : std::uint8_t {
  unknown,            ///< no rule applies
  none_pure_cells,    ///< a cell along it is pure, and all such pure cells share one material
  none_neighborhood,  ///< exactly one material is present in every cell along it
};

/// A material label per grid vertex. Vertices are numbered i + vx * (j + vy * k) with
/// (vx, vy, vz) = cells + 1 per axis (vz = 1 in 2D).
struct VertexLabels {
  CellCoord vertices{};
  std::vector<MaterialId> label;  ///< per vertex; -1 where undefined
  std::vector<LabelRule> rule;    ///< per vertex

  std::int64_t index(const CellCoord& v) const {
    return v[0] + std::int64_t(vertices[0]) * (v[1] + std::int64_t(vertices[1]) * v[2]);
  }
  MaterialId at(const CellCoord& v) const { return label[index(v)]; }
};

/// The vertex rules alone at vertex v (grid node coordinates, v[2] = 0 in 2D), counting only the
/// cells that exist around it: pure cells first (all of material i -> i; of different materials
/// -> undefined), then the neighborhood rule. Returns the rule and writes the label (or -1).
LabelRule vertex_rule(const Problem& problem, const CellCoord& v, MaterialId* label);

/// The edge rules for the edge from vertex v to v + e_axis, over the (up to 2^(dim-1)) cells
/// along it. An edge whose pure cells disagree lies on a boundary-method interface (3.1): the
/// interface runs along it, so nothing follows about its end labels, and it is `unknown`.
/// \pre 0 <= axis < dimension and v + e_axis is a vertex.
Crossing edge_crossing(const Problem& problem, const CellCoord& v, int axis);

/// The face rules (3D) for the face with lowest corner v normal to `axis`, over the one or two
/// cells sharing it; as for edges, a face between pure cells of different materials is `unknown`.
/// \pre the problem is 3D, 0 <= axis < 3 and the face lies in the grid.
Crossing face_crossing(const Problem& problem, const CellCoord& v, int axis);

/// The partial labeling: the vertex rules at every vertex, then labels derived through edges and
/// faces with no crossing (their vertices share one label, 3.2) up to the fixed point. Unlabeled
/// vertices joined by such edges and faces form groups; a group takes the label of the labeled
/// vertices it is joined to when they all agree, and stays undefined when they disagree, so the
/// result does not depend on any visiting order. Labels set by the vertex rules are kept.
/// Deterministic; parallel over vertices.
/// \pre `problem` is valid (see validate.h).
VertexLabels vertex_labels(const Problem& problem);

}  // namespace vamir::topology
