#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <tuple>

#include "vamir/mesh/detail/active_interface_state.h"

// One sweep of the active interface (section 5): the forces, the update of a control point, and
// the coloured blocks updated in parallel (active_interface.h, "Parallel updates").

namespace vamir::mesh::detail {
namespace {

// Tries of a move: the step, then half and a quarter of it (active_interface.h).
constexpr int move_attempts = 3;
// Moves shorter than this many mean cell widths are not made (converged or flat regions).
constexpr double negligible_step = 1e-12;

}  // namespace

Vec3 ActiveInterfaceState::unit_normal(const Face& f) const {
  const Vec3& p0 = mesh.points[f.vertex[0]];
  const Vec3& p1 = mesh.points[f.vertex[1]];
  Vec3 n = grid.dimension == 3 ? cross(p1 - p0, mesh.points[f.vertex[2]] - p0)
                               : Vec3{p1.y - p0.y, p0.x - p1.x, 0};
  const double l = norm(n);
  return l > 0 ? n * (1 / l) : Vec3{};
}

// F_int = d - p over the smoothing neighbours (section 5).
Vec3 ActiveInterfaceState::internal_force(std::uint32_t v) const {
  const auto ring = topology.smoothing[v];
  if (ring.empty()) return {};
  Vec3 d;
  for (const std::uint32_t u : ring) d += mesh.points[u];
  return d * (1.0 / double(ring.size())) - mesh.points[v];
}

// F_ext(A) = eps(c, A) (mean unit normal into A, made unit) with each component scaled by c's width
// along its axis, world units (see active_interface.h).
Vec3 ActiveInterfaceState::external_force(std::uint32_t v, MaterialId material, CellIndex c) const {
  Vec3 n;
  int count = 0;
  for (const std::uint32_t f : topology.vertex_faces[v]) {
    const Face& face = mesh.faces[f];
    if (face.front == face.back) continue;
    if (face.front == material) n += unit_normal(face), ++count;
    if (face.back == material) n -= unit_normal(face), ++count;
  }
  if (count == 0) return {};
  // The paper's n_A is a unit normal. The mean of the faces' unit normals is shorter where they
  // meet at an angle (a tip, a crease, a junction), which weakened the volume force just where
  // a thin feature needs it; dividing by the mean's length restores it, at most by a factor of
  // 1 / min_normal_length where the faces nearly cancel (a fold).
  const double length = std::max(norm(n) / double(count), options.min_normal_length);
  const CellCoord cell = grid.coord(c);
  const double scale = volume_force_error(v, material, c) / (double(count) * length);
  Vec3 force;
  for (int a = 0; a < grid.dimension; ++a) force[a] = n[a] * grid.width(a, cell[a]) * scale;
  return force;
}

double ActiveInterfaceState::volume_force_error(std::uint32_t v, MaterialId material,
                                                CellIndex c) const {
  double error = fraction_error(c, material);
  const bool three = grid.dimension == 3;
  const double share = three ? options.regrow_share_3d : options.regrow_share_2d;
  if (share <= 0) return error;
  // The points sampled lie on v's faces, within v's 1-ring, inside the block grown by one cell:
  // no other block of the colour changes these cells' volumes (active_interface.h, "Parallel
  // updates").
  const auto regrow_from = [&](const Vec3& point) {
    const CellIndex holder = grid.index(cell_holding(point));
    if (holder == c) return;
    const double given = problem.fractions.of(holder, material);
    if (given <= keep_limit() || (three && carried_in(holder, material))) return;
    const double starving = fraction_error(holder, material);
    if (starving < -share * given) error = std::min(error, starving);
  };
  for (const std::uint32_t f : topology.vertex_faces[v]) {
    const Face& face = mesh.faces[f];
    if (face.front == face.back || (face.front != material && face.back != material)) continue;
    const Vec3& a = mesh.points[face.vertex[0]];
    const Vec3& b = mesh.points[face.vertex[1]];
    if (!three) {
      for (const double t : {0.25, 0.5, 0.75}) regrow_from(a + (b - a) * t);
      continue;
    }
    const Vec3& d = mesh.points[face.vertex[2]];
    const Vec3 centroid = (a + b + d) * (1.0 / 3);
    regrow_from(centroid);
    regrow_from(a * 0.5 + (b + d) * 0.25);
    regrow_from(b * 0.5 + (a + d) * 0.25);
    regrow_from(d * 0.5 + (a + b) * 0.25);
    if (options.regrow_reach_3d > 0) regrow_from(centroid + off_face(face, material));
  }
  return error;
}

// From a face of `material` into the cell beside it, away from the material, by regrow_reach_3d
// of the edge-extent limit along each axis (max_edge): with the face's centroid at most 2/3 of
// that from the vertex and the reach at most 1/3, the point stays within one smallest cell width
// of the vertex, inside the block grown by one cell.
Vec3 ActiveInterfaceState::off_face(const Face& face, MaterialId material) const {
  const Vec3 into = unit_normal(face) * (face.back == material ? 1.0 : -1.0);
  Vec3 off;
  for (int a = 0; a < 3; ++a) off[a] = into[a] * max_edge[a] * options.regrow_reach_3d;
  return off;
}

bool ActiveInterfaceState::carried_in(CellIndex cell, MaterialId material) const {
  return std::binary_search(carried.begin(), carried.end(), std::pair{cell, material});
}

// A vertex's faces name its two or three materials many times over: listed once here, the sort
// in record_carried has a sixth of the pairs to order.
void ActiveInterfaceState::append_carried(std::uint32_t v,
                                          std::vector<std::pair<CellIndex, MaterialId>>& out) const {
  const CellIndex cell = grid.index(cell_holding(mesh.points[v]));
  const std::size_t first = out.size();
  for (const std::uint32_t f : topology.vertex_faces[v]) {
    const Face& face = mesh.faces[f];
    if (face.front == face.back) continue;
    for (const MaterialId m : {face.front, face.back})
      if (m >= 0 && std::none_of(out.begin() + std::ptrdiff_t(first), out.end(),
                                 [m](const auto& pair) { return pair.second == m; }))
        out.emplace_back(cell, m);
  }
}

void ActiveInterfaceState::record_carried() {
  carried.clear();
  if (grid.dimension != 3 || options.regrow_share_3d <= 0) return;
  tbb::enumerable_thread_specific<std::vector<std::pair<CellIndex, MaterialId>>> found;
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, std::uint32_t(mesh.points.size())),
                    [&](const auto& range) {
                      auto& local = found.local();
                      for (std::uint32_t v = range.begin(); v != range.end(); ++v)
                        append_carried(v, local);
                    });
  for (const auto& local : found) carried.insert(carried.end(), local.begin(), local.end());
  // Sorted, the pairs no longer depend on how the vertices were shared among the threads.
  tbb::parallel_sort(carried.begin(), carried.end());
  carried.erase(std::unique(carried.begin(), carried.end()), carried.end());
}

// One update of control point v (section 5): a random material, F, p' = p + F.
bool ActiveInterfaceState::update_vertex(std::uint32_t v, RandomStream& random, double alpha,
                                         double beta, const CellCoord& block, Scratch& scratch) {
  auto& materials = scratch.materials;
  materials.clear();
  for (const std::uint32_t f : topology.vertex_faces[v]) {
    if (mesh.faces[f].front >= 0) materials.push_back(mesh.faces[f].front);
    if (mesh.faces[f].back >= 0) materials.push_back(mesh.faces[f].back);
  }
  std::sort(materials.begin(), materials.end());
  materials.erase(std::unique(materials.begin(), materials.end()), materials.end());
  if (materials.empty()) return false;
  const MaterialId chosen = materials[random.next() % materials.size()];

  const Vec3& p = mesh.points[v];
  const CellIndex c = grid.index(cell_holding(p));
  Vec3 force = alpha * internal_force(v) + beta * external_force(v, chosen, c);
  for (int a = 0; a < 3; ++a)
    if (topology.held_axes[v] & (1u << a)) force[a] = 0;
  // A length limit, not one per axis: capping each axis separately would let faces whose
  // normal lies along a wide axis outrun their neighbours on a grid of flat cells, and fold.
  if (const double length = norm(force); length > max_step) force *= max_step / length;
  if (norm(force) <= negligible_step * cell_width) return false;
  for (int attempt = 0; attempt < move_attempts; ++attempt, force *= 0.5) {
    Vec3 q = p + force;
    for (int a = 0; a < 3; ++a)
      if (topology.held_axes[v] & (1u << a)) q[a] = p[a];
    if (acceptable(v, q, scratch) && apply_keeping_materials(v, q, block, scratch)) return true;
  }
  return false;
}

SweepStatistics ActiveInterfaceState::sweep(double alpha, double beta) {
  update_topology();
  const Vec3 reach{max_step, max_step, grid.dimension == 3 ? max_step : 0};
  hash.build(mesh, reach, [](const Face& f) { return f.front >= 0 && f.back >= 0; });
  record_carried();

  // Every vertex's block (of the cell holding it now), colour and random rank.
  const CellCoord cells = grid.cells();
  const CellCoord blocks{(cells[0] + 1) / 2, (cells[1] + 1) / 2, (cells[2] + 1) / 2};
  struct Item {
    std::uint64_t group;  // colour, then block index
    std::uint64_t rank;
    std::uint32_t vertex;
  };
  std::vector<Item> items(movable.size());
  tbb::parallel_for(std::size_t(0), movable.size(), [&](std::size_t i) {
    const std::uint32_t v = movable[i];
    const CellCoord c = cell_holding(mesh.points[v]);
    const CellCoord b{c[0] / 2, c[1] / 2, c[2] / 2};
    const std::uint64_t colour = (b[0] & 1) | ((b[1] & 1) << 1) | ((b[2] & 1) << 2);
    const std::uint64_t index =
        b[0] + std::uint64_t(blocks[0]) * (b[1] + std::uint64_t(blocks[1]) * b[2]);
    items[i] = {(colour << 56) | index,
                RandomStream(options.random_seed, std::uint64_t(sweeps), v).next(), v};
  });
  tbb::parallel_sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
    return std::tie(x.group, x.rank, x.vertex) < std::tie(y.group, y.rank, y.vertex);
  });

  // Runs of one block, then runs of blocks of one colour.
  std::vector<std::size_t> block_start;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (i == 0 || items[i].group != items[i - 1].group) block_start.push_back(i);
  block_start.push_back(items.size());

  std::atomic<std::int64_t> attempted{0}, accepted{0};
  std::size_t first = 0;
  while (first + 1 < block_start.size()) {
    const std::uint64_t colour = items[block_start[first]].group >> 56;
    std::size_t last = first;
    while (last + 1 < block_start.size() && (items[block_start[last]].group >> 56) == colour)
      ++last;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last), [&](const auto& range) {
      Scratch& scratch = scratches.local();
      std::int64_t tried = 0, moved = 0;
      for (std::size_t blk = range.begin(); blk != range.end(); ++blk) {
        const std::uint64_t index = items[block_start[blk]].group & ((std::uint64_t(1) << 56) - 1);
        const CellCoord block{int(index % blocks[0]), int((index / blocks[0]) % blocks[1]),
                              int(index / (std::uint64_t(blocks[0]) * blocks[1]))};
        for (std::size_t i = block_start[blk]; i < block_start[blk + 1]; ++i) {
          const std::uint32_t v = items[i].vertex;
          RandomStream random(options.random_seed, std::uint64_t(sweeps), v);
          random.next();  // the rank drawn above
          ++tried;
          moved += update_vertex(v, random, alpha, beta, block, scratch);
        }
      }
      attempted += tried;
      accepted += moved;
    });
    first = last;
  }
  ++sweeps;
  return {attempted.load(), accepted.load()};
}

}  // namespace vamir::mesh::detail
