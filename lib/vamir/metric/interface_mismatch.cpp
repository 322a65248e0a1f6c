#include "vamir/metric/interface_mismatch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "vamir/error.h"

namespace vamir::inline metric {
namespace {

/// A one-sided face's part on one grid face: the side its material covers and its polygon in
/// the plane's coordinates (the two other axes in cyclic order; 2D: an interval on the line).
struct Covering {
  std::array<std::int64_t, 4> key;  ///< axis, node index, cell indices along the other axes
  int side = 0;                     ///< 0: the material is below the plane, 1: above
  MaterialId material = 0;
  std::uint32_t begin = 0, size = 0;  ///< in the point store
};

using Point2 = std::array<double, 2>;

double signed_area(std::span<const Point2> p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - u[1] * v[0];
  }
  return 0.5 * a;
}

/// Sutherland-Hodgman: `polygon` kept on the left of the directed line a -> b.
void clip_left(std::vector<Point2>& polygon, const Point2& a, const Point2& b,
               std::vector<Point2>& out) {
  out.clear();
  const auto side = [&](const Point2& p) {
    return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
  };
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % polygon.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
      const double t = sp / (sp - sq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  polygon.swap(out);
}

/// The area of the intersection of two counter-clockwise convex polygons.
double overlap_area(std::span<const Point2> p, std::span<const Point2> q, std::vector<Point2>& work,
                    std::vector<Point2>& out) {
  work.assign(p.begin(), p.end());
  for (std::size_t i = 0; i < q.size() && work.size() >= 3; ++i)
    clip_left(work, q[i], q[(i + 1) % q.size()], out);
  return work.size() >= 3 ? std::max(0.0, signed_area(work)) : 0.0;
}

/// The interior grid plane a face lies in exactly: (axis, node index), or axis -1.
std::pair<int, int> grid_plane(const Grid& grid, std::span<const Vec3> corners) {
  for (int axis = 0; axis < grid.dimension; ++axis) {
    const double x = corners[0][axis];
    if (!std::all_of(corners.begin(), corners.end(), [&](const Vec3& p) { return p[axis] == x; }))
      continue;
    const std::vector<double>& nodes = grid.nodes[axis];
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), x);
    if (it == nodes.end() || *it != x) continue;
    const int g = int(it - nodes.begin());
    if (g > 0 && g + 1 < int(nodes.size())) return {axis, g};
  }
  return {-1, 0};
}

}  // namespace

double interface_mismatch(const Reconstruction& r, const Grid& grid) {
  if (r.dimension != grid.dimension)
    throw UsageError("interface_mismatch: the reconstruction is " + std::to_string(r.dimension) +
                     "D but the grid is " + std::to_string(grid.dimension) + "D.");
  const int used = r.dimension == 3 ? 3 : 2;
  std::vector<Covering> coverings;
  std::vector<Point2> store, polygon, out;
  for (std::size_t fi = 0; fi < r.faces.size(); ++fi) {
    const Face& f = r.faces[fi];
    for (int k = 0; k < used; ++k)
      if (f.vertex[k] >= r.points.size())
        throw UsageError("interface_mismatch: face " + std::to_string(fi) + " names vertex " +
                         std::to_string(f.vertex[k]) + " but the reconstruction has " +
                         std::to_string(r.points.size()) + " vertices.");
    if ((f.front == outside_material) == (f.back == outside_material)) continue;
    Vec3 corners[3];
    for (int k = 0; k < used; ++k) corners[k] = r.points[f.vertex[k]];
    const auto [axis, g] = grid_plane(grid, {corners, std::size_t(used)});
    if (axis < 0) continue;
    const Vec3 normal = used == 3
                            ? cross(corners[1] - corners[0], corners[2] - corners[0])
                            : Vec3{corners[1].y - corners[0].y, corners[0].x - corners[1].x, 0};
    if (normal[axis] == 0) continue;
    // The material is behind the normal when it is the back, in front when it is the front.
    const bool material_in_front = f.back == outside_material;
    const int side = (normal[axis] > 0) == material_in_front ? 1 : 0;
    const MaterialId material = material_in_front ? f.front : f.back;
    const int u = used == 3 ? (axis + 1) % 3 : 1 - axis;
    const int v = (axis + 2) % 3;
    polygon.clear();
    for (int k = 0; k < used; ++k)
      polygon.push_back({corners[k][u], used == 3 ? corners[k][v] : 0});
    if (used == 3 && signed_area(polygon) < 0) std::reverse(polygon.begin(), polygon.end());
    if (used == 2 && polygon[0][0] > polygon[1][0]) std::swap(polygon[0], polygon[1]);
    // Split among the grid faces it covers.
    const int ilo = grid.locate(u, std::min({corners[0][u], corners[1][u], corners[used - 1][u]}));
    const int ihi = grid.locate(u, std::max({corners[0][u], corners[1][u], corners[used - 1][u]}));
    const int jlo =
        used == 3 ? grid.locate(v, std::min({corners[0][v], corners[1][v], corners[2][v]})) : 0;
    const int jhi =
        used == 3 ? grid.locate(v, std::max({corners[0][v], corners[1][v], corners[2][v]})) : 0;
    for (int i = ilo; i <= ihi; ++i)
      for (int j = jlo; j <= jhi; ++j) {
        std::vector<Point2> piece = polygon;
        const double u0 = grid.nodes[u][i], u1 = grid.nodes[u][i + 1];
        if (used == 2) {
          const double a = std::max(piece[0][0], u0), b = std::min(piece[1][0], u1);
          if (!(b > a)) continue;
          piece = {{a, 0}, {b, 0}};
        } else {
          const double v0 = grid.nodes[v][j], v1 = grid.nodes[v][j + 1];
          clip_left(piece, {u0, v0}, {u1, v0}, out);
          clip_left(piece, {u1, v0}, {u1, v1}, out);
          clip_left(piece, {u1, v1}, {u0, v1}, out);
          clip_left(piece, {u0, v1}, {u0, v0}, out);
          if (piece.size() < 3 || !(signed_area(piece) > 0)) continue;
        }
        Covering c;
        c.key = {axis, g, i, j};
        c.side = side;
        c.material = material;
        c.begin = std::uint32_t(store.size());
        c.size = std::uint32_t(piece.size());
        store.insert(store.end(), piece.begin(), piece.end());
        coverings.push_back(c);
      }
  }
  std::stable_sort(coverings.begin(), coverings.end(),
                   [](const Covering& a, const Covering& b) { return a.key < b.key; });
  double total = 0;
  std::vector<Point2> work;
  for (std::size_t i = 0; i < coverings.size();) {
    std::size_t j = i;
    while (j < coverings.size() && coverings[j].key == coverings[i].key) ++j;
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = i; b < j; ++b) {
        const Covering& lower = coverings[a];
        const Covering& upper = coverings[b];
        if (lower.side != 0 || upper.side != 1 || lower.material == upper.material) continue;
        const std::span<const Point2> p{store.data() + lower.begin, lower.size};
        const std::span<const Point2> q{store.data() + upper.begin, upper.size};
        if (used == 2)
          total += std::max(0.0, std::min(p[1][0], q[1][0]) - std::max(p[0][0], q[0][0]));
        else
          total += overlap_area(p, q, work, out);
      }
    i = j;
  }
  return total;
}

}  // namespace vamir::metric
