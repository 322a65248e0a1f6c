#include "vamir/mesh/flat_patch_coarsening.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "vamir/mesh/interface_mesh.h"

namespace vamir::mesh {
namespace {

constexpr std::uint32_t none = ~std::uint32_t(0);
constexpr int max_passes = 64;
// No edge of a coarsened wall spans more than this many of the smallest cell widths along an axis:
// clipping a face into the cells of the metric rounds in proportion to the face's size, and a wall
// tiled by triangles a whole side long lifted the partition defect of heightfield 64^2 x 10 from
// 1e-15 to 7e-13 (the bound is 1e-12).
constexpr double max_wall_edge_cells = 8;

// An axis-aligned plane: coordinate `axis` equals `value`.
struct Plane {
  int axis = -1;
  double value = 0;
  bool operator==(const Plane&) const = default;
};

class FlatPatchCoarsening {
 public:
  FlatPatchCoarsening(Reconstruction& mesh, const Box& domain, const FlatPatchLimits& limits)
      : mesh_(mesh), domain_(domain), limits_(limits) {
    // Lists for the vertices of qualifying faces, holding all their faces: a merge's neighbour
    // may lie where an interface leaves the patch, and its link condition sees those faces too.
    std::vector<char> listed(mesh.points.size(), 0);
    for (const Face& f : mesh.faces)
      if (qualifies(f))
        for (const std::uint32_t v : f.vertex) listed[v] = 1;
    removed_.assign(mesh.faces.size(), 0);
    faces_of_.resize(mesh.points.size());
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
      for (const std::uint32_t v : mesh.faces[f].vertex)
        if (listed[v]) faces_of_[v].push_back(f);
  }

  std::size_t run() {
    std::size_t merged = 0;
    for (int pass = 0; pass < max_passes; ++pass) {
      std::size_t this_pass = 0;
      for (std::uint32_t v = 0; v < mesh_.points.size(); ++v) {
        const std::vector<Plane>& planes = patch_planes(v);
        if (!planes.empty() && merge_into_best_neighbour(v, planes)) ++this_pass;
      }
      merged += this_pass;
      if (this_pass == 0) break;
    }
    if (merged > 0) drop_faces(mesh_, removed_);
    return merged;
  }

 private:
  // The axis-aligned plane all three vertices of f lie on, or axis -1.
  Plane plane_of(const Face& f) const {
    const Vec3 &p = mesh_.points[f.vertex[0]], &q = mesh_.points[f.vertex[1]],
               &r = mesh_.points[f.vertex[2]];
    for (int a = 0; a < 3; ++a)
      if (p[a] == q[a] && p[a] == r[a]) return {a, p[a]};
    return {};
  }

  bool on_a_wall(const Plane& plane) const {
    return plane.value == domain_.lo[plane.axis] || plane.value == domain_.hi[plane.axis];
  }

  bool qualifies(const Face& f) const {
    const Plane plane = plane_of(f);
    if (plane.axis < 0) return false;
    if (!limits_.walls_only) return f.front != f.back;
    return on_a_wall(plane) && (f.front == outside_material) != (f.back == outside_material);
  }

  static bool same_pair(const Face& f, const Face& g) {
    return std::minmax(f.front, f.back) == std::minmax(g.front, g.back);
  }

  // v's planes (one, or two perpendicular ones) when v lies inside a patch; else empty.
  const std::vector<Plane>& patch_planes(std::uint32_t v) {
    planes_.clear();
    fronts_.clear();
    if (faces_of_[v].empty()) return planes_;
    const Face& first = mesh_.faces[faces_of_[v].front()];
    for (const std::uint32_t f : faces_of_[v]) {
      const Face& face = mesh_.faces[f];
      const Plane plane = plane_of(face);
      if (!qualifies(face) || !same_pair(face, first)) return fail();
      const auto known = std::find(planes_.begin(), planes_.end(), plane);
      if (known == planes_.end()) {
        planes_.push_back(plane);
        fronts_.push_back(face.front);
      } else if (fronts_[std::size_t(known - planes_.begin())] != face.front) {
        return fail();  // the patch changes orientation in its plane: a fold
      }
    }
    if (planes_.size() > 2 || (planes_.size() == 2 && planes_[0].axis == planes_[1].axis))
      return fail();
    return planes_;
  }
  const std::vector<Plane>& fail() {
    planes_.clear();
    return planes_;
  }

  // Twice the signed area of the face in its plane, with vertex `from` at `to`'s position.
  double plane_area(const Face& f, int axis, std::uint32_t from, std::uint32_t to) const {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh_.points[f.vertex[k] == from ? to : f.vertex[k]];
    return (p[1][b] - p[0][b]) * (p[2][c] - p[0][c]) - (p[1][c] - p[0][c]) * (p[2][b] - p[0][b]);
  }

  // The face's quality with `from` at `to`, or -1 when one of its edges would break a limit.
  double limited_quality(const Face& f, std::uint32_t from, std::uint32_t to,
                         double area2) const {
    if (0.5 * std::abs(area2) > limits_.max_area) return -1;
    double squares = 0;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = f.vertex[k], j = f.vertex[(k + 1) % 3];
      const Vec3 e = mesh_.points[j == from ? to : j] - mesh_.points[i == from ? to : i];
      for (int a = 0; a < 3; ++a)
        if (std::abs(e[a]) > limits_.max_extent[a]) return -1;
      const double square = dot(e, e);
      if (square > limits_.max_length * limits_.max_length) return -1;
      squares += square;
    }
    return squares > 0 ? 2 * std::sqrt(3.0) * std::abs(area2) / squares : 0;
  }

  static bool has(const Face& f, std::uint32_t v) {
    return f.vertex[0] == v || f.vertex[1] == v || f.vertex[2] == v;
  }

  void neighbours(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (const std::uint32_t f : faces_of_[v])
      for (const std::uint32_t w : mesh_.faces[f].vertex)
        if (w != v) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  bool link_condition(std::uint32_t v, std::uint32_t u) {
    neighbours(v, around_v_);
    neighbours(u, around_u_);
    return collapse_keeps_link(mesh_, faces_of_[v], around_v_, around_u_, v, u);
  }

  // The least quality of v's faces left after merging v into u, or -1 when one would flip,
  // vanish or break a limit.
  double merge_quality(std::uint32_t v, std::uint32_t u) const {
    double least = 1;
    for (const std::uint32_t f : faces_of_[v]) {
      const Face& face = mesh_.faces[f];
      if (has(face, u)) continue;
      const int axis = plane_of(face).axis;
      const double before = plane_area(face, axis, v, v), after = plane_area(face, axis, v, u);
      if (!(before * after > 0)) return -1;
      least = std::min(least, limited_quality(face, v, u, after));
      if (least < 0) return -1;
    }
    return least;
  }

  bool merge_into_best_neighbour(std::uint32_t v, const std::vector<Plane>& planes) {
    neighbours(v, candidates_);
    std::uint32_t best = none;
    double best_quality = limits_.min_quality;
    for (const std::uint32_t u : candidates_) {
      // u on every plane v is on: along the planes' common line when there are two.
      const Vec3& q = mesh_.points[u];
      if (!std::all_of(planes.begin(), planes.end(),
                       [&](const Plane& p) { return q[p.axis] == p.value; }))
        continue;
      const double quality = merge_quality(v, u);
      if (quality > best_quality && link_condition(v, u)) best = u, best_quality = quality;
    }
    if (best == none) return false;
    merge(v, best);
    return true;
  }

  void forget(std::uint32_t w, std::uint32_t f) {
    auto& list = faces_of_[w];
    list.erase(std::find(list.begin(), list.end(), f));
  }

  void merge(std::uint32_t v, std::uint32_t u) {
    for (const std::uint32_t f : faces_of_[v]) {
      Face& face = mesh_.faces[f];
      if (has(face, u)) {
        for (const std::uint32_t w : face.vertex)
          if (w != v) forget(w, f);
        removed_[f] = 1;
        continue;
      }
      for (auto& k : face.vertex)
        if (k == v) k = u;
      faces_of_[u].push_back(f);
    }
    faces_of_[v] = {};
  }

  Reconstruction& mesh_;
  Box domain_;
  FlatPatchLimits limits_;
  std::vector<std::vector<std::uint32_t>> faces_of_;  // listed vertices only
  std::vector<Plane> planes_;
  std::vector<MaterialId> fronts_;  // per plane of planes_: its faces' front, the orientation
  std::vector<char> removed_;  // per face: merged away
  std::vector<std::uint32_t> candidates_, around_v_, around_u_;
};

}  // namespace

std::size_t coarsen_flat_patches(Reconstruction& mesh, const Box& domain,
                                 const FlatPatchLimits& limits) {
  if (mesh.dimension != 3 || mesh.faces.empty()) return 0;
  return FlatPatchCoarsening(mesh, domain, limits).run();
}

std::size_t coarsen_walls(Reconstruction& mesh, const Grid& grid) {
  FlatPatchLimits limits;
  for (int a = 0; a < 3; ++a) {
    double smallest = FlatPatchLimits::none;
    for (std::size_t i = 0; i + 1 < grid.nodes[a].size(); ++i)
      smallest = std::min(smallest, grid.width(a, int(i)));
    limits.max_extent[a] = max_wall_edge_cells * smallest;
  }
  return coarsen_flat_patches(mesh, grid.bounds(), limits);
}

}  // namespace vamir::mesh
