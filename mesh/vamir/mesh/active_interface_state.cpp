#include "vamir/mesh/detail/active_interface_state.h"
#include "vamir/limits.h"

#include <cassert>
#include <cmath>

#include "vamir/geometry/clip.h"
#include "vamir/mesh/flat_patch_coarsening.h"
#include "vamir/mesh/subdivision.h"

// The active interface's state: set-up, connectivity, the incremental volumes and the swept-volume
// update of a move (active_interface.h, "Volumes").

namespace vamir::mesh::detail {
namespace {

// Fractions of the smallest cell width along each axis (edges) or over all axes (steps): the
// parallel invariant, see active_interface.h.
constexpr double edge_extent_limit = 0.9;
constexpr double subdivision_extent = 0.85;
constexpr double step_limit = 0.1;
constexpr double hash_bin_size = 0.5;
constexpr double snap_tolerance = 1e-9;
// Domain-boundary vertices this many rings away from any interface are not updated (see
// movable_vertices): the rings in between give a boundary junction room to move.
constexpr int idle_rings = 2;
// What a merge of the seed's wall patches may make (ActiveInterfaceOptions::merge_seed_walls):
// edges of at most this many smallest cell widths and faces of at least this quality (the seed's
// right triangles: 0.87; a move may not make a face worse once it is below min_quality, 0.05).
// Merging every flat patch of the seed, not only its walls, was faster (spheres 64^3: 43 sweeps
// in 30 s against 52 in 41 s; E 0.0095% against 0.0088%, largest cell error 0.14% against 0.25%)
// but coarser where solver output has small features (`dambreak3d-N48-t0.3`, no noise floor:
// E 0.111% -> 0.124%, largest cell error 6.3% -> 7.3%).
constexpr double seed_merge_length = 0.5;
constexpr double seed_merge_quality = 0.2;

Vec3 smallest_widths(const Grid& g) {
  Vec3 h{1e300, 1e300, 1e300};
  for (int a = 0; a < 3; ++a)
    for (std::size_t i = 0; i + 1 < g.nodes[a].size(); ++i)
      h[a] = std::min(h[a], g.width(a, int(i)));
  return h;
}

}  // namespace

ActiveInterfaceState::ActiveInterfaceState(const Problem& p, Reconstruction seed_mesh,
                                           const ActiveInterfaceOptions& o)
    : problem(p),
      grid(p.grid),
      options(o),
      mesh(std::move(seed_mesh)),
      hash(p.grid.bounds(), smallest_widths(p.grid) * hash_bin_size, p.grid.dimension,
           8 * p.grid.cell_count()) {
  domain = grid.bounds();
  const Vec3 h_min = smallest_widths(grid);
  max_edge = h_min * edge_extent_limit;
  split_extent = h_min * subdivision_extent;
  if (grid.dimension == 2) max_edge.z = split_extent.z = 1e300;
  cell_width = std::pow(grid.domain_volume() / double(grid.cell_count()), 1.0 / grid.dimension);
  smallest_width = std::min(h_min.x, h_min.y);
  if (grid.dimension == 3) smallest_width = std::min(smallest_width, h_min.z);
  max_step = step_limit * smallest_width;
  set_tau(options.tau);
  min_face_size =
      options.min_face_size * (grid.dimension == 3 ? cell_width * cell_width : cell_width);
  snap_to_domain(
      mesh, domain,
      snap_tolerance * std::min({h_min.x, h_min.y, grid.dimension == 3 ? h_min.z : h_min.x}));
  if (grid.dimension == 3 && options.merge_seed_walls && options.coarsening > 0 &&
      options.coarsen_after == 0)
    coarsen_seed_walls();
  subdivide_mesh();
  update_topology();
  initialize_volumes();
  for (CellIndex c = 0; c < grid.cell_count(); ++c)
    if (is_mixed(problem.fractions.cell(c))) mixed_cells.push_back(c);
}

// The seed's walls, a third of its vertices at subcell resolution (spheres 64^3: 1.23M of 2.99M
// faces), merged under the coarsening's limits (flat_patch_coarsening.h) before the edge
// collapses of coarsen_fully and the first connectivity are built.
void ActiveInterfaceState::coarsen_seed_walls() {
  FlatPatchLimits limits;
  limits.max_extent = max_edge;
  limits.max_length = seed_merge_length * smallest_width;
  limits.max_area = max_face_size;
  limits.min_quality = seed_merge_quality;
  coarsen_flat_patches(mesh, domain, limits);
}

void ActiveInterfaceState::set_tau(double tau) {
  options.tau = tau;
  max_face_size = tau * (grid.dimension == 3 ? cell_width * cell_width : cell_width);
}

int ActiveInterfaceState::subdivide_mesh() {
  SubdivisionOptions s;
  s.max_face_size = max_face_size;
  s.max_edge_extent = split_extent;
  const int splits = vamir::mesh::subdivide(mesh, s);
  topology_current = topology_current && splits == 0;
  return splits;
}

// The connectivity is rebuilt when it is next needed, so that a coarsening pass followed by a
// subdivision pass costs one rebuild.
void ActiveInterfaceState::update_topology() {
  if (topology_current) return;
  topology = interface_mesh(mesh, domain);
  movable = movable_vertices();
  topology_current = true;
}

// The vertices a sweep updates: those within idle_rings rings of a vertex on an interface face
// or between faces of different materials, unless fixed. The rest lie in the domain boundary
// inside one material, where a move sweeps no volume and only reshapes faces in the plane.
std::vector<std::uint32_t> ActiveInterfaceState::movable_vertices() const {
  const std::size_t count = mesh.points.size();
  std::vector<char> near(count, 0);
  std::vector<std::uint32_t> front;
  for (std::uint32_t v = 0; v < count; ++v) {
    MaterialId first = -1;
    bool source = false;
    for (const std::uint32_t f : topology.vertex_faces[v]) {
      const Face& face = mesh.faces[f];
      const MaterialId inside = face.front >= 0 ? face.front : face.back;
      source = source || (face.front >= 0 && face.back >= 0) || (first >= 0 && inside != first);
      first = inside;
    }
    if (source) near[v] = 1, front.push_back(v);
  }
  for (int ring = 0; ring < idle_rings; ++ring) {
    std::vector<std::uint32_t> next;
    for (const std::uint32_t v : front)
      for (const std::uint32_t u : topology.neighbours[v])
        if (!near[u]) near[u] = 1, next.push_back(u);
    front = std::move(next);
  }
  std::vector<std::uint32_t> result;
  for (std::uint32_t v = 0; v < count; ++v)
    if (near[v] && topology.held_axes[v] != 7) result.push_back(v);
  return result;
}

void ActiveInterfaceState::initialize_volumes() {
  const RegionVolumes initial = region_volumes(grid, mesh);
  volumes.assign(std::size_t(grid.cell_count()), {});
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const auto entries = initial.cell(c);
    volumes[c].assign(entries.begin(), entries.end());
  }
}

double ActiveInterfaceState::error() const {
  double sum = 0;
  for (const CellIndex c : mixed_cells) {
    double worst = 0;
    for (const auto& e : volumes[c])
      worst = std::max(worst, std::abs(fraction_error(c, e.material)));
    for (const auto& g : problem.fractions.cell(c))
      worst = std::max(worst, std::abs(fraction_error(c, g.material)));
    sum += worst;
  }
  return mixed_cells.empty() ? 0 : sum / double(mixed_cells.size());
}

// Moves v to q and updates the volumes of the cells its faces sweep (section 5, Fig. 5c).
void ActiveInterfaceState::apply(std::uint32_t v, const Vec3& q, const CellCoord& block,
                                 std::vector<VolumeTouch>* touched) {
  const Vec3 p = mesh.points[v];
  const auto record = [&](CellIndex c, MaterialId m) {
    if (!touched) return;
    for (const VolumeTouch& t : *touched)
      if (t.cell == c && t.material == m) return;
    touched->push_back({c, m, volume_of(volumes[c], m)});
  };
  if (topology.role[v] != VertexRole::boundary_patch) {
    for (const std::uint32_t f : topology.vertex_faces[v]) {
      const Face& face = mesh.faces[f];
      const Opposite o = opposite(face, v, grid.dimension);
      const auto visit = [&](CellIndex c, double volume) {
        assert(within_block_neighbourhood(c, block));
        if (face.back >= 0) record(c, face.back);
        if (face.front >= 0) record(c, face.front);
        if (face.back >= 0) add_volume(volumes[c], face.back, volume);
        if (face.front >= 0) add_volume(volumes[c], face.front, -volume);
      };
      if (grid.dimension == 3) {
        clip_tetrahedron(grid, {mesh.points[o.a], mesh.points[o.b], p, q}, visit);
      } else {
        const Vec3& a = mesh.points[o.a];
        clip_triangle(
            grid, o.v_is_head ? std::array<Vec3, 3>{a, q, p} : std::array<Vec3, 3>{p, q, a}, visit);
      }
    }
  }
  mesh.points[v] = q;
}

bool ActiveInterfaceState::apply_keeping_materials(std::uint32_t v, const Vec3& q,
                                                   const CellCoord& block, Scratch& scratch) {
  // A volume this small (relative to the cell) counts as none: the sweeps' rounding.
  constexpr double none = 1e-12;
  const Vec3 p = mesh.points[v];
  scratch.touched.clear();
  apply(v, q, block, &scratch.touched);
  for (const VolumeTouch& t : scratch.touched) {
    const double least = none * grid.cell_volume(t.cell);
    if (t.before > least && volume_of(volumes[t.cell], t.material) <= least &&
        problem.fractions.of(t.cell, t.material) > keep_limit()) {
      apply(v, p, block);
      return false;
    }
  }
  return true;
}

bool ActiveInterfaceState::within_block_neighbourhood(CellIndex c, const CellCoord& block) const {
  const CellCoord cell = grid.coord(c);
  for (int a = 0; a < grid.dimension; ++a)
    if (cell[a] < 2 * block[a] - 1 || cell[a] > 2 * block[a] + 2) return false;
  return true;
}

RegionVolumes ActiveInterfaceState::region_volume_table() const {
  RegionVolumes result;
  for (const auto& cell : volumes) {
    for (const auto& e : cell)
      if (e.fraction != 0) result.entries_.push_back(e);
    result.offsets_.push_back(std::int64_t(result.entries_.size()));
  }
  return result;
}

}  // namespace vamir::mesh::detail
