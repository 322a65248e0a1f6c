#include "vamir/analysis/interface_stats.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "vamir/error.h"
#include "vamir/analysis/region_surfaces.h"

namespace vamir::analysis {
namespace {

constexpr double pi = 3.14159265358979323846;
/// A triangle whose doubled area is below this share of its longest edge squared has no usable
/// angles (the cotangents blow up); it is counted as degenerate.
constexpr double degenerate_share = 1e-14;
/// The histogram spans these percentiles, so a few outliers do not squeeze the bins.
constexpr double histogram_low = 0.01, histogram_high = 0.99;

using Triangle = std::array<std::uint32_t, 3>;

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t x, std::size_t y) {
    x = find(x);
    y = find(y);
    if (x != y) parent_[std::max(x, y)] = std::min(x, y);
  }
  int roots() {
    int n = 0;
    for (std::size_t x = 0; x < parent_.size(); ++x) n += find(x) == x;
    return n;
  }

 private:
  std::vector<std::size_t> parent_;
};

void check_input(const Reconstruction& r) {
  if (r.dimension != 2 && r.dimension != 3)
    throw UsageError("interface statistics need a 2D or 3D reconstruction; got dimension " +
                     std::to_string(r.dimension));
  const int n = r.dimension == 3 ? 3 : 2;
  for (std::size_t f = 0; f < r.faces.size(); ++f) {
    const Face& face = r.faces[f];
    for (int k = 0; k < n; ++k)
      if (face.vertex[k] >= r.points.size())
        throw InputError("face " + std::to_string(f) + " names point " +
                         std::to_string(face.vertex[k]) + " but there are " +
                         std::to_string(r.points.size()) + " points");
    if (face.front < outside_material || face.back < outside_material)
      throw InputError("face " + std::to_string(f) + " names a material below " +
                       std::to_string(outside_material));
  }
}

double quantile(const std::vector<double>& sorted, double level) {
  const double at = level * double(sorted.size() - 1);
  const std::size_t i = std::size_t(at);
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - double(i)) * (sorted[i + 1] - sorted[i]);
}

// ---- Interfaces of one material pair --------------------------------------------------------

/// The faces between materials a < b, each oriented so its normal points from a to b.
struct PairFaces {
  MaterialId a = 0, b = 0;
  std::vector<Triangle> faces;  ///< 2D: vertex[2] unused
};

std::vector<PairFaces> pair_faces(const Reconstruction& r) {
  std::map<std::pair<MaterialId, MaterialId>, std::size_t> index;
  std::vector<PairFaces> pairs;
  for (const Face& f : r.faces) {
    if (f.front < 0 || f.back < 0 || f.front == f.back) continue;
    const auto key = std::minmax(f.front, f.back);
    const auto [it, added] = index.try_emplace(key, pairs.size());
    if (added) pairs.push_back({key.first, key.second, {}});
    Triangle t = f.vertex;
    if (f.front != key.second) std::swap(t[1], r.dimension == 3 ? t[2] : t[0]);
    pairs[it->second].faces.push_back(t);
  }
  std::sort(pairs.begin(), pairs.end(), [](const PairFaces& x, const PairFaces& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  return pairs;
}

/// The pair's vertices renumbered 0..n-1 (sorted global ids).
struct LocalVertices {
  std::vector<std::uint32_t> global;
  int local(std::uint32_t v) const {
    return int(std::lower_bound(global.begin(), global.end(), v) - global.begin());
  }
};

LocalVertices local_vertices(const std::vector<Triangle>& faces, int corners) {
  LocalVertices v;
  for (const Triangle& t : faces)
    for (int k = 0; k < corners; ++k) v.global.push_back(t[k]);
  std::sort(v.global.begin(), v.global.end());
  v.global.erase(std::unique(v.global.begin(), v.global.end()), v.global.end());
  return v;
}

/// An undirected edge of face `face`, by local vertex ids lo < hi.
struct EdgeUse {
  int lo = 0, hi = 0;
  std::size_t face = 0;
};

/// Components through shared edges, and the vertices where some edge is not shared by exactly
/// two faces (the patch's boundary, junctions, non-manifold edges).
struct PatchTopology {
  int components = 0;
  std::vector<std::uint8_t> open_vertex;
};

PatchTopology patch_topology(const std::vector<Triangle>& faces, const LocalVertices& v) {
  std::vector<EdgeUse> uses;
  uses.reserve(faces.size() * 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int p = v.local(faces[f][k]), q = v.local(faces[f][(k + 1) % 3]);
      uses.push_back({std::min(p, q), std::max(p, q), f});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.lo, x.hi, x.face) < std::tie(y.lo, y.hi, y.face);
  });
  PatchTopology t;
  t.open_vertex.assign(v.global.size(), 0);
  UnionFind components(faces.size());
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) {
      components.unite(uses[i].face, uses[j].face);
      ++j;
    }
    if (j - i != 2) t.open_vertex[uses[i].lo] = t.open_vertex[uses[i].hi] = 1;
    i = j;
  }
  t.components = components.roots();
  return t;
}

/// Per-vertex sums of the discrete operators over a pair's triangles.
struct VertexSums {
  std::vector<Vec3> laplacian;  ///< sum of (cot alpha + cot beta)(x_j - x_i)
  std::vector<Vec3> normal;     ///< sum of the face normals scaled by twice their areas
  std::vector<double> area;     ///< mixed Voronoi area
  std::vector<double> angle;    ///< sum of corner angles
};

VertexSums vertex_sums(const std::vector<Triangle>& faces, const LocalVertices& v,
                       const std::vector<Vec3>& points, std::vector<std::uint8_t>& unusable) {
  const std::size_t n = v.global.size();
  VertexSums s{std::vector<Vec3>(n), std::vector<Vec3>(n), std::vector<double>(n, 0.0),
               std::vector<double>(n, 0.0)};
  for (const Triangle& t : faces) {
    const std::array<int, 3> id{v.local(t[0]), v.local(t[1]), v.local(t[2])};
    const std::array<Vec3, 3> x{points[t[0]], points[t[1]], points[t[2]]};
    const Vec3 normal = cross(x[1] - x[0], x[2] - x[0]);
    const double doubled_area = norm(normal);
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, dot(x[(k + 1) % 3] - x[k], x[(k + 1) % 3] - x[k]));
    if (!(doubled_area > degenerate_share * longest)) {
      for (const int i : id) unusable[i] = 1;
      continue;
    }
    std::array<double, 3> angle{}, cot{};
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = x[(k + 1) % 3] - x[k], e2 = x[(k + 2) % 3] - x[k];
      angle[k] = std::atan2(norm(cross(e1, e2)), dot(e1, e2));
      cot[k] = dot(e1, e2) / norm(cross(e1, e2));
    }
    const bool obtuse =
        std::any_of(angle.begin(), angle.end(), [](double a) { return a > pi / 2; });
    const double area = doubled_area / 2;
    for (int k = 0; k < 3; ++k) {
      const int i = id[k], j = id[(k + 1) % 3], l = id[(k + 2) % 3];
      const Vec3 xi = x[k], xj = x[(k + 1) % 3], xl = x[(k + 2) % 3];
      // The corner at i weighs the opposite edge (j, l) in the Laplacian of j and of l.
      s.laplacian[j] += cot[k] * (xl - xj);
      s.laplacian[l] += cot[k] * (xj - xl);
      s.normal[i] += normal;
      s.angle[i] += angle[k];
      if (!obtuse)
        s.area[i] +=
            (dot(xj - xi, xj - xi) * cot[(k + 2) % 3] + dot(xl - xi, xl - xi) * cot[(k + 1) % 3]) /
            8;
      else
        s.area[i] += angle[k] > pi / 2 ? area / 2 : area / 4;
    }
  }
  return s;
}

struct Samples {
  std::vector<double> values, weights;
};

void curvature_3d(const PairFaces& pair, const std::vector<Vec3>& points, int bins,
                  InterfacePairStats& out) {
  const LocalVertices v = local_vertices(pair.faces, 3);
  PatchTopology topology = patch_topology(pair.faces, v);
  out.components = topology.components;
  std::vector<std::uint8_t>& skip = topology.open_vertex;
  const VertexSums s = vertex_sums(pair.faces, v, points, skip);
  Samples mean, gauss;
  for (std::size_t i = 0; i < v.global.size(); ++i) {
    const double n = norm(s.normal[i]);
    if (skip[i] || !(s.area[i] > 0) || !(n > 0)) continue;
    const Vec3 laplace = (1 / (2 * s.area[i])) * s.laplacian[i];
    mean.values.push_back(-dot(laplace, (1 / n) * s.normal[i]) / 2);
    gauss.values.push_back((2 * pi - s.angle[i]) / s.area[i]);
    mean.weights.push_back(s.area[i]);
  }
  gauss.weights = mean.weights;
  out.mean_curvature = distribution(std::move(mean.values), mean.weights, bins);
  out.gaussian_curvature = distribution(std::move(gauss.values), gauss.weights, bins);
}

double cross_z(const Vec3& a, const Vec3& b) { return a.x * b.y - a.y * b.x; }

void curvature_2d(const PairFaces& pair, const std::vector<Vec3>& points, int bins,
                  InterfacePairStats& out) {
  const LocalVertices v = local_vertices(pair.faces, 2);
  const std::size_t n = v.global.size();
  std::vector<int> in_count(n, 0), out_count(n, 0), previous(n, -1), next(n, -1);
  UnionFind components(n);
  for (const Triangle& t : pair.faces) {
    const int p = v.local(t[0]), q = v.local(t[1]);
    components.unite(std::size_t(p), std::size_t(q));
    ++out_count[p];
    next[p] = q;
    ++in_count[q];
    previous[q] = p;
  }
  out.components = components.roots();
  Samples curvature;
  for (std::size_t i = 0; i < n; ++i) {
    if (in_count[i] != 1 || out_count[i] != 1) continue;
    const Vec3 a = points[v.global[previous[i]]], x = points[v.global[i]],
               b = points[v.global[next[i]]];
    const Vec3 d1 = x - a, d2 = b - x;
    const double chord = norm(b - a);
    if (!(chord > 0) || !(norm(d1) > 0) || !(norm(d2) > 0)) continue;
    // The normal (towards b) is on the right of the direction of travel, so the boundary of a
    // convex region of a runs counterclockwise and turns left (a positive turn).
    const double turn = std::atan2(cross_z(d1, d2), dot(d1, d2));
    curvature.values.push_back(2 * std::sin(turn) / chord);
    curvature.weights.push_back((norm(d1) + norm(d2)) / 2);
  }
  out.mean_curvature = distribution(std::move(curvature.values), curvature.weights, bins);
}

double face_measure(const Reconstruction& r, const Face& f) {
  const Vec3& p = r.points[f.vertex[0]];
  if (r.dimension == 2) return norm(r.points[f.vertex[1]] - p);
  return norm(cross(r.points[f.vertex[1]] - p, r.points[f.vertex[2]] - p)) / 2;
}

InterfacePairStats pair_stats(const Reconstruction& r, const PairFaces& pair, int bins) {
  InterfacePairStats s;
  s.a = pair.a;
  s.b = pair.b;
  s.faces = std::int64_t(pair.faces.size());
  for (const Triangle& t : pair.faces) s.area += face_measure(r, Face{t, pair.b, pair.a});
  if (r.dimension == 3)
    curvature_3d(pair, r.points, bins, s);
  else
    curvature_2d(pair, r.points, bins, s);
  return s;
}

// ---- Materials and quality ------------------------------------------------------------------

std::vector<MaterialStats> material_stats(const Reconstruction& r) {
  MaterialId count = MaterialId(r.materials.size());
  for (const Face& f : r.faces) count = std::max({count, f.front + 1, f.back + 1});
  std::vector<MaterialStats> stats(static_cast<std::size_t>(count));
  for (const Face& f : r.faces) {
    if (f.front == f.back) continue;
    const double a = face_measure(r, f);
    const bool boundary = f.front == outside_material || f.back == outside_material;
    for (const MaterialId m : {f.front, f.back}) {
      if (m < 0) continue;
      stats[m].surface_area += a;
      if (boundary) stats[m].boundary_area += a;
    }
  }
  tbb::parallel_for(MaterialId(0), count, [&](MaterialId m) {
    const RegionComponents c = region_components(r, m);
    stats[m].material = m;
    stats[m].volume = c.volume;
    stats[m].surface_components = c.surface_components;
    stats[m].solid_components = c.solid_components;
    stats[m].open_sides = c.open_sides;
  });
  return stats;
}

MeshQuality mesh_quality(const Reconstruction& r, int bins) {
  MeshQuality q;
  q.faces = std::int64_t(r.faces.size());
  const int corners = r.dimension == 3 ? 3 : 2;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::vector<double> min_angle, aspect;
  for (const Face& f : r.faces) {
    for (int k = 0; k < (corners == 3 ? 3 : 1); ++k) {
      const std::uint32_t p = f.vertex[k], w = f.vertex[(k + 1) % corners];
      edges.push_back(std::minmax(p, w));
    }
    if (r.dimension == 2) {
      q.degenerate_faces += !(face_measure(r, f) > 0);
      continue;
    }
    const std::array<Vec3, 3> x{r.points[f.vertex[0]], r.points[f.vertex[1]],
                                r.points[f.vertex[2]]};
    const std::array<double, 3> side{norm(x[1] - x[2]), norm(x[2] - x[0]), norm(x[0] - x[1])};
    const double area = face_measure(r, f);
    const double longest = *std::max_element(side.begin(), side.end());
    if (!(2 * area > degenerate_share * longest * longest)) {
      ++q.degenerate_faces;
      continue;
    }
    double smallest = pi;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = x[(k + 1) % 3] - x[k], e2 = x[(k + 2) % 3] - x[k];
      smallest = std::min(smallest, std::atan2(norm(cross(e1, e2)), dot(e1, e2)));
    }
    min_angle.push_back(smallest * 180 / pi);
    const double semi = (side[0] + side[1] + side[2]) / 2;
    aspect.push_back(side[0] * side[1] * side[2] * semi / (8 * area * area));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> lengths;
  std::vector<double> valence(r.points.size(), 0.0);
  for (const auto& [p, w] : edges) {
    if (p == w) continue;
    lengths.push_back(norm(r.points[w] - r.points[p]));
    ++valence[p];
    ++valence[w];
  }
  std::vector<std::uint8_t> used(r.points.size(), 0);
  for (const Face& f : r.faces)
    for (int k = 0; k < corners; ++k) used[f.vertex[k]] = 1;
  std::vector<double> used_valence;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) used_valence.push_back(valence[v]);
  q.vertices = std::int64_t(used_valence.size());
  q.min_angle = distribution(std::move(min_angle), {}, bins);
  q.aspect_ratio = distribution(std::move(aspect), {}, bins);
  q.edge_length = distribution(std::move(lengths), {}, bins);
  q.valence = distribution(std::move(used_valence), {}, bins);
  return q;
}

void check_bins(int bins) {
  if (bins < 1 || bins > 1000)
    throw UsageError("histogram_bins is " + std::to_string(bins) + "; the rule is 1 to 1000");
}

}  // namespace

Distribution distribution(std::vector<double> values, const std::vector<double>& weights,
                          int bins) {
  check_bins(bins);
  if (!weights.empty() && weights.size() != values.size())
    throw UsageError("a distribution needs one weight per value (" + std::to_string(values.size()) +
                     "); got " + std::to_string(weights.size()));
  Distribution d;
  d.count = std::int64_t(values.size());
  if (values.empty()) return d;
  double sum = 0, total = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    sum += w * values[i];
    total += w;
  }
  d.mean = total > 0 ? sum / total : 0;
  std::sort(values.begin(), values.end());
  d.min = values.front();
  d.max = values.back();
  for (std::size_t k = 0; k < distribution_levels.size(); ++k)
    d.quantiles[k] = quantile(values, distribution_levels[k]);
  d.histogram.lo = quantile(values, histogram_low);
  d.histogram.hi = quantile(values, histogram_high);
  d.histogram.counts.assign(std::size_t(bins), 0);
  const double width = d.histogram.hi - d.histogram.lo;
  for (const double v : values) {
    const double at = width > 0 ? (v - d.histogram.lo) / width * bins : 0;
    ++d.histogram.counts[std::size_t(std::clamp(at, 0.0, double(bins - 1)))];
  }
  return d;
}

InterfaceStats interface_stats(const Reconstruction& reconstruction,
                               const InterfaceStatsOptions& options) {
  check_bins(options.histogram_bins);
  check_input(reconstruction);
  InterfaceStats stats;
  stats.dimension = reconstruction.dimension;
  stats.materials = reconstruction.materials;
  stats.material_stats = material_stats(reconstruction);
  const std::vector<PairFaces> pairs = pair_faces(reconstruction);
  stats.interfaces.resize(pairs.size());
  tbb::parallel_for(std::size_t(0), pairs.size(), [&](std::size_t i) {
    stats.interfaces[i] = pair_stats(reconstruction, pairs[i], options.histogram_bins);
  });
  stats.quality = mesh_quality(reconstruction, options.histogram_bins);
  return stats;
}

}  // namespace vamir::analysis
