#include "vamir/truth/detail/surface_samples.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vamir::inline truth::detail {
namespace {

int pieces(double length, double spacing) { return std::max(1, int(std::ceil(length / spacing))); }

bool is_segment(const TreeFace& f) { return f.c == f.b; }

int triangle_pieces(const TreeFace& f, double spacing) {
  return pieces(std::max({norm(f.b - f.a), norm(f.c - f.a), norm(f.c - f.b)}), spacing);
}

// A sample slot: where one face's samples are written.
struct Slot {
  Vec3* point;
  double* weight;
  void put(const Vec3& p, double w) { *point++ = p, *weight++ = w; }
};

void sample_segment(const Vec3& a, const Vec3& b, double spacing, Slot& out) {
  const double length = norm(b - a);
  const int m = pieces(length, spacing);
  for (int k = 0; k < m; ++k) out.put(a + ((k + 0.5) / m) * (b - a), length / m);
  for (const Vec3& end : {a, b}) out.put(end, 0);
}

// The centroids of the m^2 similar triangles of the lattice a + (i/m) ab + (j/m) ac, each
// weighted its area (the midpoint rule), and the face's corners with no weight: the distance from
// a flat face to a convex surface peaks there, so the maximum sees them without biasing the mean.
void sample_triangle(const TreeFace& f, double spacing, Slot& out) {
  const Vec3 ab = f.b - f.a, ac = f.c - f.a;
  const double area = norm(cross(ab, ac)) / 2;
  const int m = triangle_pieces(f, spacing);
  const double share = area / (double(m) * m);
  const auto at = [&](double i, double j) { return f.a + (i / m) * ab + (j / m) * ac; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i + j < m; ++i) {
      out.put(at(i + 1.0 / 3, j + 1.0 / 3), share);
      if (i + j + 2 > m) continue;
      out.put(at(i + 2.0 / 3, j + 2.0 / 3), share);
    }
  for (const Vec3& corner : {f.a, f.b, f.c}) out.put(corner, 0);
}

std::size_t face_sample_count(const TreeFace& f, double spacing) {
  if (is_segment(f)) return std::size_t(pieces(norm(f.b - f.a), spacing)) + 2;
  const auto m = std::size_t(triangle_pieces(f, spacing));
  return m * m + 3;
}

}  // namespace

void sample_faces(const std::vector<TreeFace>& faces, double spacing, Samples& out) {
  // Each face's samples go to a slot fixed by the counts before it, so the layout (face order)
  // does not depend on how the faces are shared among threads.
  std::vector<std::size_t> first(faces.size() + 1, out.points.size());
  for (std::size_t k = 0; k < faces.size(); ++k)
    first[k + 1] = first[k] + face_sample_count(faces[k], spacing);
  out.points.resize(first.back());
  out.weights.resize(first.back());
  tbb::parallel_for(std::size_t(0), faces.size(), [&](std::size_t k) {
    Slot slot{out.points.data() + first[k], out.weights.data() + first[k]};
    if (is_segment(faces[k]))
      sample_segment(faces[k].a, faces[k].b, spacing, slot);
    else
      sample_triangle(faces[k], spacing, slot);
  });
}

void sample_sphere(const TruthSphere& sphere, int dimension, double spacing, Samples& out) {
  const double r = sphere.radius;
  const double tau = 2 * std::numbers::pi;
  // A piece keeps the samples on its side of the axis planes; with the sectors a multiple of 4
  // (and the bands even) no sample lies on a plane, and the kept weights add up to its area.
  const bool clipped = sphere.octant != std::array<int, 3>{0, 0, 0};
  const auto round_up = [&](int n, int multiple) {
    return clipped ? (n + multiple - 1) / multiple * multiple : n;
  };
  const auto keep = [&](const Vec3& d) {
    for (int a = 0; a < 3; ++a)
      if (sphere.octant[a] * d[a] < 0) return false;
    return true;
  };
  if (dimension == 2) {
    const int n = round_up(pieces(tau * r, spacing), 4);
    for (int k = 0; k < n; ++k) {
      const double phi = tau * (k + 0.5) / n;
      const Vec3 d{r * std::cos(phi), r * std::sin(phi), 0};
      if (!keep(d)) continue;
      out.points.push_back(sphere.centre + d);
      out.weights.push_back(tau * r / n);
    }
    return;
  }
  const int bands = round_up(pieces(2 * r, spacing), 2);
  const int sectors = round_up(pieces(tau * r, spacing), 4);
  const double weight = 2 * tau * r * r / (double(bands) * sectors);
  for (int b = 0; b < bands; ++b) {
    const double z = -r + 2 * r * (b + 0.5) / bands;
    const double ring = std::sqrt(std::max(0.0, r * r - z * z));
    for (int s = 0; s < sectors; ++s) {
      const double phi = tau * (s + 0.5) / sectors;
      const Vec3 d{ring * std::cos(phi), ring * std::sin(phi), z};
      if (!keep(d)) continue;
      out.points.push_back(sphere.centre + d);
      out.weights.push_back(weight);
    }
  }
}

}  // namespace vamir::inline truth::detail
