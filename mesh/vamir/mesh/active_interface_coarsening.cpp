#include <algorithm>
#include <bit>
#include <iterator>
#include <utility>

#include "vamir/mesh/detail/active_interface_state.h"
#include "vamir/mesh/intersection.h"

// Coarsening of the active interface's mesh by edge collapses (ActiveInterfaceOptions::coarsening).

namespace vamir::mesh::detail {
// Edge collapse (the opposite of subdivision): v merges into its neighbour u, which is the move
// v -> u with its volume swept exactly, after which the two faces on edge (u, v) are empty and
// removed. Only vertices inside a two-material sheet or a flat boundary patch are merged, over
// regular edges that satisfy the link condition, so junctions, domain edges and the topology
// are kept.
bool ActiveInterfaceState::collapsible(std::uint32_t v) const {
  const std::uint8_t free_mask = grid.dimension == 2 ? 4 : 0;
  if (topology.role[v] == VertexRole::interface) return topology.held_axes[v] == free_mask;
  if (topology.role[v] != VertexRole::boundary_patch) return false;
  return std::popcount(unsigned(topology.held_axes[v] & ~free_mask)) == 1;
}

bool ActiveInterfaceState::link_condition(std::uint32_t v, std::uint32_t u) const {
  return collapse_keeps_link(mesh, topology.vertex_faces[v], topology.neighbours[v],
                             topology.neighbours[u], v, u);
}

bool ActiveInterfaceState::collapse_allowed(std::uint32_t v, std::uint32_t u,
                                            Scratch& scratch) const {
  const Vec3 &p = mesh.points[v], &q = mesh.points[u];
  for (int a = 0; a < grid.dimension; ++a)
    if ((topology.held_axes[v] & (1u << a)) && q[a] != p[a]) return false;
  if (!link_condition(v, u)) return false;
  const double longest = coarsening_edge_limit * smallest_width;
  for (const std::uint32_t w : topology.neighbours[v]) {
    if (w == u) continue;
    const Vec3 e = q - mesh.points[w];
    if (dot(e, e) > longest * longest) return false;
  }
  if (grid.dimension == 3)
    for (const std::uint32_t f : topology.vertex_faces[v]) {
      if (has_vertex(mesh.faces[f], u, 3)) continue;
      const Opposite o = opposite(mesh.faces[f], v, 3);
      const Vec3 &a = mesh.points[o.a], &b = mesh.points[o.b];
      if (0.5 * norm(cross(b - a, q - a)) > max_face_size) return false;
    }
  else
    for (const std::uint32_t w : topology.neighbours[v])
      if (w != u && norm(q - mesh.points[w]) > max_face_size) return false;
  if (!edges_stay_short(v, q) || !face_stays_valid(v, q, u)) return false;
  // A flat fan that no face flips covers the same polygon after the collapse: nothing moves.
  if (topology.role[v] == VertexRole::boundary_patch || flat_fan(v)) return true;
  return !crosses_nearby_faces(v, q, scratch, u);
}

// Whether all of v's faces lie exactly in one plane (the flat parts of a blocky seed mesh).
bool ActiveInterfaceState::flat_fan(std::uint32_t v) const {
  const auto fan = topology.vertex_faces[v];
  if (grid.dimension != 3 || fan.empty()) return false;
  const Face& first = mesh.faces[fan[0]];
  const Vec3 &a = mesh.points[first.vertex[0]], &b = mesh.points[first.vertex[1]],
             &c = mesh.points[first.vertex[2]];
  for (const std::uint32_t u : topology.neighbours[v])
    if (orient3d(a, b, c, mesh.points[u]) != 0) return false;
  return orient3d(a, b, c, mesh.points[v]) == 0;
}

bool ActiveInterfaceState::collapse(std::uint32_t v, std::uint32_t u, Scratch& scratch) {
  const CellCoord c = cell_holding(mesh.points[v]);
  if (!apply_keeping_materials(v, mesh.points[u], {c[0] / 2, c[1] / 2, c[2] / 2}, scratch))
    return false;
  for (const std::uint32_t f : topology.vertex_faces[v]) {
    Face& face = mesh.faces[f];
    if (has_vertex(face, u, grid.dimension)) {
      dead_faces[f] = 1;
      continue;
    }
    for (auto& k : face.vertex)
      if (k == v) k = u;
  }
  return true;
}

// Drops removed faces and unused points, keeping the order of the rest.
void ActiveInterfaceState::compact() {
  drop_faces(mesh, dead_faces);
  dead_faces.clear();
}

// One pass of edge collapses: every collapsible vertex merges into its nearest neighbour closer
// than options.coarsening mean cell widths, where allowed; a merge locks the vertices around it
// for the rest of the pass, so the connectivity it reads is current. Returns the merges made.
int ActiveInterfaceState::coarsen() {
  const double shorter_than = options.coarsening * cell_width;
  if (shorter_than <= 0) return 0;
  update_topology();
  const Vec3 margin = grid.dimension == 3 ? Vec3{shorter_than, shorter_than, shorter_than}
                                          : Vec3{shorter_than, shorter_than, 0};
  hash.build(mesh, margin, [](const Face& f) { return f.front >= 0 && f.back >= 0; });
  dead_faces.assign(mesh.faces.size(), 0);
  std::vector<char> locked(mesh.points.size(), 0);
  Scratch& scratch = scratches.local();
  std::vector<std::pair<double, std::uint32_t>> nearest;
  int merges = 0;
  for (std::uint32_t v = 0; v < mesh.points.size(); ++v) {
    if (locked[v] || !collapsible(v)) continue;
    nearest.clear();
    for (const std::uint32_t u : topology.neighbours[v]) {
      const Vec3 e = mesh.points[u] - mesh.points[v];
      if (!locked[u] && dot(e, e) < shorter_than * shorter_than) nearest.emplace_back(dot(e, e), u);
    }
    std::sort(nearest.begin(), nearest.end());
    for (const auto& [length, u] : nearest) {
      if (!collapse_allowed(v, u, scratch) || !collapse(v, u, scratch)) continue;
      for (const std::uint32_t w : topology.neighbours[v]) locked[w] = 1;
      for (const std::uint32_t w : topology.neighbours[u]) locked[w] = 1;
      locked[v] = locked[u] = 1;
      ++merges;
      break;
    }
  }
  compact();
  topology_current = false;
  return merges;
}

}  // namespace vamir::mesh::detail
