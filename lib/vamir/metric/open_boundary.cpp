#include "vamir/metric/detail/open_boundary.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "vamir/error.h"
#include "vamir/metric/score.h"

// Each material's region, bounded by its faces oriented outward, is closed when every edge (3D)
// or endpoint (2D) is used as often in each direction.

namespace vamir::inline metric::detail {
namespace {

// Fixed work units, so that every sum runs in the same order whatever the thread count.
constexpr std::size_t vertices_per_block = 16384;

struct Use {
  std::uint32_t other;  // the edge's other vertex (3D); unused in 2D
  MaterialId material;
  int sign;
};

// Uses bucketed by their lowest vertex (counting sort, face order kept within a bucket).
struct UsesByVertex {
  std::vector<std::int64_t> start;
  std::vector<Use> items;
};

template <class ForEachUse>
UsesByVertex bucket_uses(std::size_t vertex_count, ForEachUse&& for_each_use) {
  UsesByVertex u;
  u.start.assign(vertex_count + 1, 0);
  for_each_use([&](std::uint32_t v, const Use&) { ++u.start[v + 1]; });
  for (std::size_t v = 0; v < vertex_count; ++v) u.start[v + 1] += u.start[v];
  u.items.resize(u.start.back());
  std::vector<std::int64_t> cursor(u.start.begin(), u.start.end() - 1);
  for_each_use([&](std::uint32_t v, const Use& use) { u.items[cursor[v]++] = use; });
  return u;
}

// Calls use(lowest vertex, Use) for every directed use of an edge (3D) or endpoint (2D) by a
// material's outward-oriented faces (a face is oriented outward for its back material).
template <class Visit>
void for_each_boundary_use(const Reconstruction& r, Visit&& use) {
  for (const Face& face : r.faces) {
    if (face.front == face.back) continue;
    for (const auto& [m, orientation] : {std::pair{face.back, 1}, std::pair{face.front, -1}}) {
      if (m < 0) continue;
      if (r.dimension == 2) {
        use(face.vertex[0], Use{0, m, orientation});
        use(face.vertex[1], Use{0, m, -orientation});
        continue;
      }
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = face.vertex[i], b = face.vertex[i == 2 ? 0 : i + 1];
        if (a < b)
          use(a, Use{b, m, orientation});
        else if (b < a)
          use(b, Use{a, m, -orientation});  // a == b: a collapsed edge, closed by itself
      }
    }
  }
}

bool by_edge(const Use& a, const Use& b) {
  return a.other != b.other ? a.other < b.other : a.material < b.material;
}

}  // namespace

OpenBoundary open_boundary(const Reconstruction& r) {
  const UsesByVertex uses =
      bucket_uses(r.points.size(), [&](auto&& visit) { for_each_boundary_use(r, visit); });
  const std::size_t n = r.points.size();
  const std::size_t blocks = (n + vertices_per_block - 1) / vertices_per_block;
  std::vector<OpenBoundary> partial(blocks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks), [&](const auto& range) {
    std::vector<Use> local;
    for (std::size_t block = range.begin(); block != range.end(); ++block) {
      OpenBoundary& result = partial[block];
      const std::size_t end = std::min(n, (block + 1) * vertices_per_block);
      for (std::size_t v = block * vertices_per_block; v < end; ++v) {
        local.assign(uses.items.begin() + uses.start[v], uses.items.begin() + uses.start[v + 1]);
        std::sort(local.begin(), local.end(), by_edge);
        // One edge (3D: one `other` vertex; 2D: the vertex itself, `other` being 0) at a time.
        for (std::size_t i = 0; i < local.size();) {
          std::size_t j = i;
          bool open = false;
          while (j < local.size() && local[j].other == local[i].other) {
            const MaterialId m = local[j].material;
            int net = 0;
            for (; j < local.size() && local[j].other == local[i].other && local[j].material == m;
                 ++j)
              net += local[j].sign;
            open |= net != 0;
          }
          if (open) {
            // Vertices run in increasing order and `local` is sorted: the first is the lowest.
            if (result.count == 0)
              result.first = {std::uint32_t(v),
                              r.dimension == 2 ? std::uint32_t(v) : local[i].other};
            ++result.count;
            result.measure += r.dimension == 2 ? 1.0 : norm(r.points[local[i].other] - r.points[v]);
          }
          i = j;
        }
      }
    }
  });
  OpenBoundary total;
  for (const auto& p : partial) {
    if (total.count == 0) total.first = p.first;
    total.count += p.count;
    total.measure += p.measure;
  }
  return total;
}

}  // namespace vamir::inline metric::detail

namespace vamir::inline metric {

std::optional<std::array<std::uint32_t, 2>> first_open_edge(const Reconstruction& r) {
  const std::size_t used = r.dimension == 2 ? 2 : 3;
  for (std::size_t f = 0; f < r.faces.size(); ++f)
    for (std::size_t i = 0; i < used; ++i)
      if (r.faces[f].vertex[i] >= r.points.size())
        throw UsageError("face " + std::to_string(f) + " names vertex " +
                         std::to_string(r.faces[f].vertex[i]) + " but the reconstruction has " +
                         std::to_string(r.points.size()) + " vertices");
  const detail::OpenBoundary open = detail::open_boundary(r);
  if (open.count == 0) return std::nullopt;
  return open.first;
}

}  // namespace vamir::inline metric
