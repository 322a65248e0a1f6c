#pragma once
// Exact multi-material meshes for tests: boxes partitioned into labelled axis-aligned blocks, and
// finely triangulated spheres.
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "vamir/reconstruction.h"

namespace vamir::testing {

/// The partition of the lattice of `nodes` (per-axis node coordinates) where block (i, j, k) holds
/// material label(i, j, k): a face (two triangles) between every two blocks of different labels
/// and on the domain boundary (outside_material outside), front on the +axis side.
inline Reconstruction block_reconstruction(const std::array<std::vector<double>, 3>& nodes,
                                           const std::function<MaterialId(int, int, int)>& label,
                                           std::vector<std::string> names = {}) {
  Reconstruction r;
  r.materials = std::move(names);
  const std::array<int, 3> n{int(nodes[0].size()) - 1, int(nodes[1].size()) - 1,
                             int(nodes[2].size()) - 1};
  const auto node = [&](std::array<int, 3> c) {
    return std::uint32_t(c[0] + (n[0] + 1) * (c[1] + (n[1] + 1) * c[2]));
  };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) r.points.push_back({nodes[0][i], nodes[1][j], nodes[2][k]});
  const auto at = [&](std::array<int, 3> c) {
    for (int a = 0; a < 3; ++a)
      if (c[a] < 0 || c[a] >= n[a]) return outside_material;
    return label(c[0], c[1], c[2]);
  };
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int p = 0; p <= n[a]; ++p)
      for (int v = 0; v < n[c]; ++v)
        for (int u = 0; u < n[b]; ++u) {
          std::array<int, 3> above{}, below{};
          above[a] = p;
          above[b] = u;
          above[c] = v;
          below = above;
          below[a] = p - 1;
          const MaterialId front = at(above), back = at(below);
          if (front == back) continue;
          std::array<std::array<int, 3>, 4> q;
          for (int corner = 0; corner < 4; ++corner) {
            q[corner][a] = p;
            q[corner][b] = u + (corner == 1 || corner == 2);
            q[corner][c] = v + (corner >= 2);
          }
          r.faces.push_back({{node(q[0]), node(q[1]), node(q[2])}, front, back});
          r.faces.push_back({{node(q[0]), node(q[2]), node(q[3])}, front, back});
        }
  }
  return r;
}

/// An icosahedron subdivided `levels` times and projected onto the sphere of `radius` around
/// `centre`: inside material `inside` (back), outside `outside` (front).
inline Reconstruction icosphere(Vec3 centre, double radius, int levels, MaterialId inside,
                                MaterialId outside) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  const auto unit = [](Vec3 v) { return (1 / norm(v)) * v; };
  for (Vec3& v : p) v = unit(v);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    const auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      p.push_back(unit(0.5 * (p[a] + p[b])));
      return middle[key] = std::uint32_t(p.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& t3 : f) {
      const std::uint32_t ab = mid(t3[0], t3[1]), bc = mid(t3[1], t3[2]), ca = mid(t3[2], t3[0]);
      next.push_back({t3[0], ab, ca});
      next.push_back({t3[1], bc, ab});
      next.push_back({t3[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  Reconstruction r;
  for (const Vec3& v : p) r.points.push_back(centre + radius * v);
  for (const auto& t3 : f) r.faces.push_back({t3, outside, inside});
  return r;
}

}  // namespace vamir::testing
