#include "vamir/cases/polytope.h"

#include <algorithm>
#include <cassert>

namespace vamir::inline cases {
namespace {

// The slot of `vertex` among the neighbours of `of`.
template <class Vertices>
int slot_of(const Vertices& vertices, int of, int vertex) {
  const auto& n = vertices[of].neighbours;
  const int slot = n[0] == vertex ? 0 : (n[1] == vertex ? 1 : 2);
  assert(n[slot] == vertex);
  return slot;
}

}  // namespace

ConvexPolytope::ConvexPolytope(const Box& box) : origin_((box.lo + box.hi) * 0.5) {
  const Vec3 lo = box.lo - origin_, hi = box.hi - origin_;
  // Corners numbered as in r3d_init_box: bit 0 of (0,1,2,3) is x going round the bottom face,
  // 4..7 the same on the top face.
  const std::array<Vec3, 8> corners = {Vec3{lo.x, lo.y, lo.z}, Vec3{hi.x, lo.y, lo.z},
                                       Vec3{hi.x, hi.y, lo.z}, Vec3{lo.x, hi.y, lo.z},
                                       Vec3{lo.x, lo.y, hi.z}, Vec3{hi.x, lo.y, hi.z},
                                       Vec3{hi.x, hi.y, hi.z}, Vec3{lo.x, hi.y, hi.z}};
  constexpr std::array<std::array<int, 3>, 8> neighbours = {
      {{1, 4, 3}, {2, 5, 0}, {3, 6, 1}, {0, 7, 2}, {7, 0, 5}, {4, 1, 6}, {5, 2, 7}, {6, 3, 4}}};
  vertices_.reserve(32);
  for (int v = 0; v < 8; ++v) vertices_.push_back({corners[v], neighbours[v]});
}

void ConvexPolytope::clip(const HalfSpace& half_space) {
  const int old_count = int(vertices_.size());
  if (old_count == 0) return;
  const double offset = half_space.offset - dot(half_space.normal, origin_);
  distances_.resize(old_count);
  bool any_inside = false, any_outside = false;
  for (int v = 0; v < old_count; ++v) {
    distances_[v] = offset - dot(half_space.normal, vertices_[v].position);
    (distances_[v] < 0 ? any_outside : any_inside) = true;
  }
  if (!any_outside) return;
  if (!any_inside) {
    vertices_.clear();
    return;
  }
  // A new vertex on every edge from a kept vertex to a removed one.
  for (int v = 0; v < old_count; ++v) {
    if (distances_[v] < 0) continue;
    for (int slot = 0; slot < 3; ++slot) {
      const int u = vertices_[v].neighbours[slot];
      if (distances_[u] >= 0) continue;
      const double t = distances_[v] / (distances_[v] - distances_[u]);
      const Vec3 p = vertices_[v].position + t * (vertices_[u].position - vertices_[v].position);
      vertices_[v].neighbours[slot] = int(vertices_.size());
      vertices_.push_back({p, {v, -1, -1}});
    }
  }
  // Link the new vertices around the new face: walk from each one along the face on its left
  // through kept vertices until the next new vertex.
  for (int start = old_count; start < int(vertices_.size()); ++start) {
    int current = start, next = vertices_[start].neighbours[0];
    do {
      const int slot = slot_of(vertices_, next, current);
      current = next;
      next = vertices_[current].neighbours[(slot + 1) % 3];
    } while (current < old_count);
    vertices_[start].neighbours[2] = current;
    vertices_[current].neighbours[1] = start;
  }
  // Drop the removed vertices and renumber.
  std::vector<int> renumbered(vertices_.size(), -1);
  int kept = 0;
  for (int v = 0; v < int(vertices_.size()); ++v)
    if (v >= old_count || distances_[v] >= 0) renumbered[v] = kept++;
  for (int v = 0; v < int(vertices_.size()); ++v) {
    if (renumbered[v] < 0) continue;
    Vertex vertex = vertices_[v];
    for (int& n : vertex.neighbours) n = renumbered[n];
    vertices_[renumbered[v]] = vertex;
  }
  vertices_.resize(kept);
}

double ConvexPolytope::volume() const {
  // Fan-triangulate every face (traced by always turning to the next neighbour) from its first
  // vertex; each triangle with the origin spans a signed tetrahedron.
  const int count = int(vertices_.size());
  std::vector<std::array<bool, 3>> traced(count, {false, false, false});
  double six_volume = 0;
  for (int first = 0; first < count; ++first) {
    for (int first_slot = 0; first_slot < 3; ++first_slot) {
      if (traced[first][first_slot]) continue;
      const Vec3& p0 = vertices_[first].position;
      int current = first, slot = first_slot;
      traced[current][slot] = true;
      int next = vertices_[current].neighbours[slot];
      const auto advance = [&] {
        const int back = slot_of(vertices_, next, current);
        current = next;
        slot = (back + 1) % 3;
        traced[current][slot] = true;
        next = vertices_[current].neighbours[slot];
      };
      advance();
      while (next != first) {
        six_volume += dot(p0, cross(vertices_[next].position, vertices_[current].position));
        advance();
      }
    }
  }
  return six_volume / 6;
}

Box ConvexPolytope::bounds() const {
  Box box{vertices_.front().position, vertices_.front().position};
  for (const Vertex& v : vertices_) {
    for (int axis = 0; axis < 3; ++axis) {
      box.lo[axis] = std::min(box.lo[axis], v.position[axis]);
      box.hi[axis] = std::max(box.hi[axis], v.position[axis]);
    }
  }
  return {box.lo + origin_, box.hi + origin_};
}

double clipped_box_volume(const Box& box, std::span<const HalfSpace> half_spaces) {
  ConvexPolytope polytope(box);
  for (const HalfSpace& h : half_spaces) {
    polytope.clip(h);
    if (polytope.empty()) return 0;
  }
  return polytope.volume();
}

}  // namespace vamir::cases
