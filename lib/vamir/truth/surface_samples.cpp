#include "vamir/truth/detail/surface_samples.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vamir::inline truth::detail {
namespace {

int pieces(double length, double spacing) { return std::max(1, int(std::ceil(length / spacing))); }

void sample_segment(const Vec3& a, const Vec3& b, double spacing, Samples& out) {
  const double length = norm(b - a);
  const int m = pieces(length, spacing);
  for (int k = 0; k <= m; ++k) {
    out.points.push_back(a + (double(k) / m) * (b - a));
    out.weights.push_back((k == 0 || k == m ? 0.5 : 1.0) * length / m);
  }
}

// Corners of the m^2 small triangles of the lattice a + (i/m) ab + (j/m) ac, i + j <= m: a
// corner touches 1 small triangle, a point inside an edge 3, an interior point 6.
void sample_triangle(const TreeFace& f, double spacing, Samples& out) {
  const Vec3 ab = f.b - f.a, ac = f.c - f.a;
  const double area = norm(cross(ab, ac)) / 2;
  const double longest = std::max({norm(ab), norm(ac), norm(f.c - f.b)});
  const int m = pieces(longest, spacing);
  const double share = area / (3.0 * m * m);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i + j <= m; ++i) {
      const int edges = (i == 0) + (j == 0) + (i + j == m);
      const int touching = edges == 0 ? 6 : (edges == 1 ? 3 : 1);
      out.points.push_back(f.a + (double(i) / m) * ab + (double(j) / m) * ac);
      out.weights.push_back(touching * share);
    }
}

}  // namespace

void sample_face(const TreeFace& face, double spacing, Samples& out) {
  if (face.c == face.b)
    sample_segment(face.a, face.b, spacing, out);
  else
    sample_triangle(face, spacing, out);
}

void sample_sphere(const TruthSphere& sphere, int dimension, double spacing, Samples& out) {
  const double r = sphere.radius;
  const double tau = 2 * std::numbers::pi;
  if (dimension == 2) {
    const int n = pieces(tau * r, spacing);
    for (int k = 0; k < n; ++k) {
      const double phi = tau * (k + 0.5) / n;
      out.points.push_back(sphere.centre + Vec3{r * std::cos(phi), r * std::sin(phi), 0});
      out.weights.push_back(tau * r / n);
    }
    return;
  }
  const int bands = pieces(2 * r, spacing), sectors = pieces(tau * r, spacing);
  const double weight = 2 * tau * r * r / (double(bands) * sectors);
  for (int b = 0; b < bands; ++b) {
    const double z = -r + 2 * r * (b + 0.5) / bands;
    const double ring = std::sqrt(std::max(0.0, r * r - z * z));
    for (int s = 0; s < sectors; ++s) {
      const double phi = tau * (s + 0.5) / sectors;
      out.points.push_back(sphere.centre + Vec3{ring * std::cos(phi), ring * std::sin(phi), z});
      out.weights.push_back(weight);
    }
  }
}

}  // namespace vamir::inline truth::detail
