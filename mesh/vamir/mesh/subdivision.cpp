#include "vamir/mesh/subdivision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

namespace vamir::mesh {
namespace {

struct EdgeFace {
  std::uint32_t a, b;  // a < b
  std::uint32_t face;
};

bool too_long(const Vec3& p, const Vec3& q, const Vec3& limit) {
  return std::abs(p.x - q.x) > limit.x || std::abs(p.y - q.y) > limit.y ||
         std::abs(p.z - q.z) > limit.z;
}

double length_squared(const Vec3& p, const Vec3& q) { return dot(p - q, p - q); }

// The edges one pass splits: edges beyond the extent limit and the longest edge of every
// oversized face, as (a, b) pairs, a < b, sorted and unique.
std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_to_split(
    const Reconstruction& mesh, const SubdivisionOptions& options) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  const auto add = [&](std::uint32_t a, std::uint32_t b) {
    edges.emplace_back(std::min(a, b), std::max(a, b));
  };
  for (const Face& f : mesh.faces) {
    if (mesh.dimension == 2) {
      const Vec3 &p = mesh.points[f.vertex[0]], &q = mesh.points[f.vertex[1]];
      if (too_long(p, q, options.max_edge_extent) ||
          std::sqrt(length_squared(p, q)) > options.max_face_size)
        add(f.vertex[0], f.vertex[1]);
      continue;
    }
    int longest = 0;
    double longest_length = -1;
    for (int k = 0; k < 3; ++k) {
      const Vec3 &p = mesh.points[f.vertex[k]], &q = mesh.points[f.vertex[(k + 1) % 3]];
      if (too_long(p, q, options.max_edge_extent)) add(f.vertex[k], f.vertex[(k + 1) % 3]);
      const double l = length_squared(p, q);
      if (l > longest_length) longest_length = l, longest = k;
    }
    const Vec3 &p0 = mesh.points[f.vertex[0]], &p1 = mesh.points[f.vertex[1]],
               &p2 = mesh.points[f.vertex[2]];
    if (0.5 * norm(cross(p1 - p0, p2 - p0)) > options.max_face_size)
      add(f.vertex[longest], f.vertex[(longest + 1) % 3]);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// The faces holding each of `edges` (sorted), sorted by edge, then face. Only the few edges of a
// pass are sorted, not every edge of the mesh.
std::vector<EdgeFace> edge_faces(
    const Reconstruction& mesh, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  const int n = mesh.dimension == 3 ? 3 : 2;
  std::vector<char> starts_an_edge(mesh.points.size(), 0);
  for (const auto& e : edges) starts_an_edge[e.first] = 1;
  std::vector<EdgeFace> result;
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < (n == 3 ? 3 : 1); ++k) {
      const std::uint32_t a = mesh.faces[f].vertex[k], b = mesh.faces[f].vertex[(k + 1) % n];
      const std::pair<std::uint32_t, std::uint32_t> e{std::min(a, b), std::max(a, b)};
      if (starts_an_edge[e.first] && std::binary_search(edges.begin(), edges.end(), e))
        result.push_back({e.first, e.second, f});
    }
  std::sort(result.begin(), result.end(), [](const EdgeFace& x, const EdgeFace& y) {
    return std::tie(x.a, x.b, x.face) < std::tie(y.a, y.b, y.face);
  });
  return result;
}

// Splits face f at the midpoint m of its edge (a, b): f keeps the part at a, a new face the part
// at b. Orientation and materials are kept.
void split_face(Reconstruction& mesh, std::uint32_t f, std::uint32_t a, std::uint32_t b,
                std::uint32_t m) {
  Face original = mesh.faces[f];
  Face first = original, second = original;
  const int n = mesh.dimension == 3 ? 3 : 2;
  for (int k = 0; k < n; ++k) {
    if (original.vertex[k] == b) first.vertex[k] = m;
    if (original.vertex[k] == a) second.vertex[k] = m;
  }
  if (mesh.dimension == 2) first.vertex[2] = first.vertex[1], second.vertex[2] = second.vertex[1];
  mesh.faces[f] = first;
  mesh.faces.push_back(second);
}

}  // namespace

int subdivide(Reconstruction& mesh, const SubdivisionOptions& options) {
  constexpr int max_passes = 64;
  int splits = 0;
  for (int pass = 0; pass < max_passes; ++pass) {
    const auto edges = edges_to_split(mesh, options);
    if (edges.empty()) break;
    const auto incidence = edge_faces(mesh, edges);
    std::vector<char> touched(mesh.faces.size(), 0);
    std::size_t cursor = 0;
    for (const auto& [a, b] : edges) {
      while (cursor < incidence.size() &&
             std::tie(incidence[cursor].a, incidence[cursor].b) < std::tie(a, b))
        ++cursor;
      std::size_t end = cursor;
      bool free = true;
      for (; end < incidence.size() && incidence[end].a == a && incidence[end].b == b; ++end)
        if (touched[incidence[end].face]) free = false;
      if (!free || end == cursor) continue;
      const auto m = std::uint32_t(mesh.points.size());
      mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
      for (std::size_t i = cursor; i < end; ++i) {
        touched[incidence[i].face] = 1;
        split_face(mesh, incidence[i].face, a, b, m);
      }
      ++splits;
    }
  }
  return splits;
}

}  // namespace vamir::mesh
