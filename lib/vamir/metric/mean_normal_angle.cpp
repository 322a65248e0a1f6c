#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/metric/score.h"

// Smoothness: the angles between the normals of neighbouring faces of one interface.

namespace vamir::inline metric {
namespace {

// Fixed work units, so that every sum runs in the same order whatever the thread count.
constexpr std::size_t vertices_per_block = 16384;

// A face's unit normal oriented from the lower to the higher of its two materials, so that
// neighbours on the same interface agree; zero for a degenerate face.
Vec3 oriented_normal(const Reconstruction& r, const Face& face) {
  const Vec3& a = r.points[face.vertex[0]];
  const Vec3& b = r.points[face.vertex[1]];
  Vec3 n =
      r.dimension == 2 ? Vec3{b.y - a.y, a.x - b.x, 0} : cross(b - a, r.points[face.vertex[2]] - a);
  const double length = norm(n);
  if (!(length > 0)) return {};
  n *= 1 / length;
  return face.front > face.back ? n : -n;
}

struct Incidence {
  std::uint32_t other;  // 3D: the edge's other vertex; 2D: 0
  std::int64_t pair;    // the two materials
  std::uint32_t face;
};

}  // namespace

double mean_normal_angle(const Reconstruction& r) {
  const int used = r.dimension == 2 ? 2 : 3;
  for (std::size_t f = 0; f < r.faces.size(); ++f)
    for (int i = 0; i < used; ++i)
      if (r.faces[f].vertex[i] >= r.points.size())
        throw UsageError("face " + std::to_string(f) + " names vertex " +
                         std::to_string(r.faces[f].vertex[i]) + " but the reconstruction has " +
                         std::to_string(r.points.size()) + " vertices");
  std::vector<Vec3> normals(r.faces.size());
  for (std::size_t f = 0; f < r.faces.size(); ++f) normals[f] = oriented_normal(r, r.faces[f]);
  // Incidences of faces with edges (3D) or vertices (2D), bucketed by the lowest vertex.
  const auto for_each_incidence = [&](auto&& visit) {
    for (std::size_t f = 0; f < r.faces.size(); ++f) {
      const Face& face = r.faces[f];
      if (face.front == face.back || normals[f] == Vec3{}) continue;
      const std::int64_t pair =
          (std::int64_t(std::min(face.front, face.back)) + 1) * (max_materials + 1) +
          std::max(face.front, face.back) + 1;
      if (r.dimension == 2) {
        for (int i = 0; i < 2; ++i) visit(face.vertex[i], Incidence{0, pair, std::uint32_t(f)});
        continue;
      }
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = face.vertex[i], b = face.vertex[i == 2 ? 0 : i + 1];
        visit(std::min(a, b), Incidence{std::max(a, b), pair, std::uint32_t(f)});
      }
    }
  };
  std::vector<std::int64_t> start(r.points.size() + 1, 0);
  for_each_incidence([&](std::uint32_t v, const Incidence&) { ++start[v + 1]; });
  for (std::size_t v = 0; v < r.points.size(); ++v) start[v + 1] += start[v];
  std::vector<Incidence> items(start.back());
  {
    std::vector<std::int64_t> cursor(start.begin(), start.end() - 1);
    for_each_incidence([&](std::uint32_t v, const Incidence& i) { items[cursor[v]++] = i; });
  }
  const std::size_t n = r.points.size();
  const std::size_t blocks = (n + vertices_per_block - 1) / vertices_per_block;
  std::vector<std::pair<double, std::int64_t>> partial(blocks, {0.0, 0});
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks), [&](const auto& range) {
    std::vector<Incidence> local;
    for (std::size_t block = range.begin(); block != range.end(); ++block) {
      const std::size_t end = std::min(n, (block + 1) * vertices_per_block);
      for (std::size_t v = block * vertices_per_block; v < end; ++v) {
        local.assign(items.begin() + start[v], items.begin() + start[v + 1]);
        std::sort(local.begin(), local.end(), [](const Incidence& a, const Incidence& b) {
          if (a.other != b.other) return a.other < b.other;
          if (a.pair != b.pair) return a.pair < b.pair;
          return a.face < b.face;
        });
        for (std::size_t i = 0; i < local.size();) {
          std::size_t j = i;
          while (j < local.size() && local[j].other == local[i].other &&
                 local[j].pair == local[i].pair)
            ++j;
          // Every two faces of the same interface meeting here.
          for (std::size_t a = i; a < j; ++a)
            for (std::size_t b = a + 1; b < j; ++b) {
              const Vec3& na = normals[local[a].face];
              const Vec3& nb = normals[local[b].face];
              partial[block].first += std::atan2(norm(cross(na, nb)), dot(na, nb));
              ++partial[block].second;
            }
          i = j;
        }
      }
    }
  });
  double sum = 0;
  std::int64_t count = 0;
  for (const auto& [angle, k] : partial) {
    sum += angle;
    count += k;
  }
  return count > 0 ? sum / double(count) : 0.0;
}

}  // namespace vamir::metric
