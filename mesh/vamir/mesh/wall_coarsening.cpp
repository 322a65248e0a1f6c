#include "vamir/mesh/wall_coarsening.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <vector>

namespace vamir::mesh {
namespace {

constexpr std::uint32_t dead = ~std::uint32_t(0);
// A face left by a merge must keep at least this quality (4 sqrt(3) area over the sum of its
// squared edges; 1 for an equilateral triangle): slivers thinner than this are not made.
constexpr double min_quality = 1e-6;
constexpr int max_passes = 64;
// No edge made spans more than this many of the smallest cell widths along an axis: clipping a
// face into the cells of the metric rounds in proportion to the face's size, and a wall tiled by
// triangles a whole side long lifted the partition defect of heightfield 64^2 x 10 from 1e-15 to
// 7e-13 (the bound is 1e-12).
constexpr double max_edge_cells = 8;

// Bit 2a: the vertex lies on the domain's lower plane along axis a; bit 2a + 1: on the upper.
std::uint8_t planes_of(const Vec3& p, const Box& domain) {
  std::uint8_t planes = 0;
  for (int a = 0; a < 3; ++a) {
    if (p[a] == domain.lo[a]) planes |= std::uint8_t(1u << (2 * a));
    if (p[a] == domain.hi[a]) planes |= std::uint8_t(1u << (2 * a + 1));
  }
  return planes;
}

class WallCoarsening {
 public:
  WallCoarsening(Reconstruction& mesh, const Grid& grid) : mesh_(mesh) {
    const Box domain = grid.bounds();
    for (int a = 0; a < 3; ++a) {
      double smallest = 1e300;
      for (std::size_t i = 0; i + 1 < grid.nodes[a].size(); ++i)
        smallest = std::min(smallest, grid.width(a, int(i)));
      max_extent_[a] = max_edge_cells * smallest;
    }
    planes_.resize(mesh.points.size());
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
      planes_[v] = planes_of(mesh.points[v], domain);
    faces_of_.resize(mesh.points.size());
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
      for (const std::uint32_t v : mesh.faces[f].vertex)
        if (planes_[v] != 0) faces_of_[v].push_back(f);
  }

  std::size_t run() {
    std::size_t merged = 0;
    for (int pass = 0; pass < max_passes; ++pass) {
      std::size_t this_pass = 0;
      for (std::uint32_t v = 0; v < mesh_.points.size(); ++v)
        if (inside_a_patch(v) && merge_into_best_neighbour(v)) ++this_pass;
      merged += this_pass;
      if (this_pass == 0) break;
    }
    if (merged > 0) compact();
    return merged;
  }

 private:
  // The plane all three vertices of f lie on (a bit of planes_of), or 0.
  std::uint8_t face_plane(const Face& f) const {
    return planes_[f.vertex[0]] & planes_[f.vertex[1]] & planes_[f.vertex[2]];
  }

  // Inside one material's patch of the walls: on one plane, or on a domain edge (two planes)
  // with every face in one of them. Corners (three planes) stay.
  bool inside_a_patch(std::uint32_t v) const {
    const int planes = std::popcount(unsigned(planes_[v]));
    if (planes < 1 || planes > 2 || faces_of_[v].empty()) return false;
    const MaterialId material = inside_of(mesh_.faces[faces_of_[v].front()]);
    if (material == outside_material) return false;
    for (const std::uint32_t f : faces_of_[v]) {
      const Face& face = mesh_.faces[f];
      if (std::popcount(unsigned(face_plane(face))) != 1 || inside_of(face) != material)
        return false;
    }
    return true;
  }

  // The material inside a wall face (the other side is outside), or outside_material for a face
  // with materials on both sides. Opposite walls carry it on opposite sides.
  static MaterialId inside_of(const Face& f) {
    if (f.front == outside_material) return f.back;
    if (f.back == outside_material) return f.front;
    return outside_material;
  }

  // Twice the signed area of the face in its plane, with vertex `from` at `to`'s position.
  double plane_area(const Face& f, std::uint32_t from, std::uint32_t to) const {
    const int axis = std::countr_zero(unsigned(face_plane(f))) / 2;
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh_.points[f.vertex[k] == from ? to : f.vertex[k]];
    return (p[1][b] - p[0][b]) * (p[2][c] - p[0][c]) - (p[1][c] - p[0][c]) * (p[2][b] - p[0][b]);
  }

  double quality(const Face& f, std::uint32_t from, std::uint32_t to, double area2) const {
    double squares = 0;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = f.vertex[k], j = f.vertex[(k + 1) % 3];
      const Vec3 e = mesh_.points[j == from ? to : j] - mesh_.points[i == from ? to : i];
      squares += dot(e, e);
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

  // The link condition of edge (v, u): exactly two faces on it, and the vertices adjacent to both
  // are their third vertices. u's faces off the walls are listed too: u may lie on an interface.
  bool link_condition(std::uint32_t v, std::uint32_t u) {
    third_.clear();
    for (const std::uint32_t f : faces_of_[v]) {
      const Face& face = mesh_.faces[f];
      if (!has(face, u)) continue;
      for (const std::uint32_t w : face.vertex)
        if (w != u && w != v) third_.push_back(w);
    }
    if (third_.size() != 2) return false;
    std::sort(third_.begin(), third_.end());
    neighbours(v, around_v_);
    neighbours(u, around_u_);
    common_.clear();
    std::set_intersection(around_v_.begin(), around_v_.end(), around_u_.begin(), around_u_.end(),
                          std::back_inserter(common_));
    return common_ == third_;
  }

  // The least quality of v's faces left after merging v into u, or -1 when one would flip or
  // vanish.
  double merge_quality(std::uint32_t v, std::uint32_t u) const {
    for (const std::uint32_t f : faces_of_[v])
      for (const std::uint32_t w : mesh_.faces[f].vertex)
        for (int a = 0; a < 3; ++a)
          if (std::abs(mesh_.points[w][a] - mesh_.points[u][a]) > max_extent_[a]) return -1;
    double least = 1;
    for (const std::uint32_t f : faces_of_[v]) {
      const Face& face = mesh_.faces[f];
      if (has(face, u)) continue;
      const double before = plane_area(face, v, v), after = plane_area(face, v, u);
      if (!(before * after > 0)) return -1;
      least = std::min(least, quality(face, v, u, after));
    }
    return least;
  }

  bool merge_into_best_neighbour(std::uint32_t v) {
    neighbours(v, candidates_);
    std::uint32_t best = dead;
    double best_quality = min_quality;
    for (const std::uint32_t u : candidates_) {
      // u on every plane v is on: along the domain edge when v lies on one.
      if ((planes_[u] & planes_[v]) != planes_[v]) continue;
      const double q = merge_quality(v, u);
      if (q > best_quality && link_condition(v, u)) best = u, best_quality = q;
    }
    if (best == dead) return false;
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
        face.vertex = {dead, dead, dead};
        continue;
      }
      for (auto& k : face.vertex)
        if (k == v) k = u;
      faces_of_[u].push_back(f);
    }
    faces_of_[v].clear();
  }

  void compact() {
    std::vector<Face> faces;
    faces.reserve(mesh_.faces.size());
    for (const Face& f : mesh_.faces)
      if (f.vertex[0] != dead) faces.push_back(f);
    std::vector<std::uint32_t> index(mesh_.points.size(), dead);
    for (const Face& f : faces)
      for (const std::uint32_t k : f.vertex) index[k] = 0;
    std::vector<Vec3> points;
    for (std::size_t v = 0; v < mesh_.points.size(); ++v)
      if (index[v] == 0) index[v] = std::uint32_t(points.size()), points.push_back(mesh_.points[v]);
    for (Face& f : faces)
      for (auto& k : f.vertex) k = index[k];
    mesh_.points = std::move(points);
    mesh_.faces = std::move(faces);
  }

  Reconstruction& mesh_;
  Vec3 max_extent_;
  std::vector<std::uint8_t> planes_;
  std::vector<std::vector<std::uint32_t>> faces_of_;  // vertices on a wall only
  std::vector<std::uint32_t> candidates_, third_, around_v_, around_u_, common_;
};

}  // namespace

std::size_t coarsen_walls(Reconstruction& mesh, const Grid& grid) {
  if (mesh.dimension != 3 || mesh.faces.empty()) return 0;
  return WallCoarsening(mesh, grid).run();
}

}  // namespace vamir::mesh
