#include "vamir/topology/case_table.h"

#include <algorithm>
#include <cassert>
#include <mutex>
#include <numeric>
#include <sstream>

#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir::inline topology {
namespace {

int vertex_count(int dimension) { return 1 << dimension; }

int bit(int vertex, int axis) { return (vertex >> axis) & 1; }

/// Subcell index of the subcell holding cell vertex v.
int corner_subcell(int vertex, int dimension, int d) {
  int s = 0;
  for (int axis = dimension - 1; axis >= 0; --axis) s = s * d + (bit(vertex, axis) ? d - 1 : 0);
  return s;
}

/// Section 4: the interpolated indicator of each label at each subcell centre, in units of
/// (2D)^-dim so that every probability is an exact integer; the most probable label wins, the
/// lower rank on ties (the paper's slight bias toward the lower index).
std::vector<std::uint8_t> most_probable_labels(int dimension, int d,
                                               std::span<const std::uint8_t> ranks, int labels) {
  const int vertices = vertex_count(dimension);
  const int subcells = dimension == 3 ? d * d * d : d * d;
  std::vector<std::uint8_t> result(subcells);
  std::vector<std::int64_t> p(labels);
  for (int s = 0; s < subcells; ++s) {
    const int coord[3] = {s % d, (s / d) % d, s / (d * d)};
    std::fill(p.begin(), p.end(), 0);
    for (int v = 0; v < vertices; ++v) {
      std::int64_t w = 1;
      for (int axis = 0; axis < dimension; ++axis) {
        const int x = 2 * coord[axis] + 1;  // the centre, in units of 1/(2D)
        w *= bit(v, axis) ? x : 2 * d - x;
      }
      p[ranks[v]] += w;
    }
    result[s] = std::uint8_t(std::max_element(p.begin(), p.end()) - p.begin());
  }
  return result;
}

/// The face ambiguity: a face whose four vertices, taken around it, never repeat a label between
/// neighbours (A B A B, A B A C, A B C D) admits several segmentations.
bool has_face_saddle(int dimension, std::span<const std::uint8_t> ranks) {
  const int normals = dimension == 3 ? 3 : 1;
  for (int normal = 0; normal < normals; ++normal) {
    const int normal_axis = dimension == 3 ? normal : 2;
    int a = -1, b = -1;
    for (int axis = 0; axis < 3; ++axis) {
      if (axis == normal_axis) continue;
      (a < 0 ? a : b) = axis;
    }
    for (int side = 0; side < (dimension == 3 ? 2 : 1); ++side) {
      const int base = dimension == 3 ? side << normal_axis : 0;
      const int around[4] = {base, base | 1 << a, base | 1 << a | 1 << b, base | 1 << b};
      bool saddle = true;
      for (int i = 0; i < 4; ++i) saddle = saddle && ranks[around[i]] != ranks[around[(i + 1) % 4]];
      if (saddle) return true;
    }
  }
  return false;
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// Groups of same-labeled vertices joined by cell edges.
std::vector<int> vertex_groups(int dimension, std::span<const std::uint8_t> ranks) {
  const int vertices = vertex_count(dimension);
  std::vector<int> parent(vertices);
  std::iota(parent.begin(), parent.end(), 0);
  for (int v = 0; v < vertices; ++v)
    for (int axis = 0; axis < dimension; ++axis) {
      const int w = v ^ (1 << axis);
      if (ranks[v] == ranks[w]) parent[find_root(parent, v)] = find_root(parent, w);
    }
  for (int v = 0; v < vertices; ++v) parent[v] = find_root(parent, v);
  return parent;
}

/// Face-connected regions of equal subcell labels; returns a region id per subcell.
std::vector<int> subcell_regions(int dimension, int d, const std::vector<std::uint8_t>& labels,
                                 int* region_count) {
  const int subcells = int(labels.size());
  const int stride[3] = {1, d, d * d};
  std::vector<int> region(subcells, -1);
  std::vector<int> stack;
  int regions = 0;
  for (int start = 0; start < subcells; ++start) {
    if (region[start] >= 0) continue;
    region[start] = regions;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int s = stack.back();
      stack.pop_back();
      const int coord[3] = {s % d, (s / d) % d, s / (d * d)};
      for (int axis = 0; axis < dimension; ++axis)
        for (int step : {-1, 1}) {
          const int c = coord[axis] + step;
          if (c < 0 || c >= d) continue;
          const int n = s + step * stride[axis];
          if (region[n] < 0 && labels[n] == labels[s]) {
            region[n] = regions;
            stack.push_back(n);
          }
        }
    }
    ++regions;
  }
  *region_count = regions;
  return region;
}

/// The subcell regions must realize the vertex labeling's own connectivity: each vertex lies in
/// a region of its label, two vertices share a region exactly when cell edges of their label join
/// them, and no region floats free of the vertices.
bool regions_match_vertices(int dimension, int d, std::span<const std::uint8_t> ranks,
                            const std::vector<std::uint8_t>& labels) {
  const int vertices = vertex_count(dimension);
  int region_count = 0;
  const std::vector<int> region = subcell_regions(dimension, d, labels, &region_count);
  const std::vector<int> group = vertex_groups(dimension, ranks);
  std::vector<char> touched(region_count, 0);
  for (int v = 0; v < vertices; ++v) {
    const int s = corner_subcell(v, dimension, d);
    if (labels[s] != ranks[v]) return false;
    touched[region[s]] = 1;
  }
  for (int u = 0; u < vertices; ++u)
    for (int w = u + 1; w < vertices; ++w) {
      if (ranks[u] != ranks[w]) continue;
      const bool same_region =
          region[corner_subcell(u, dimension, d)] == region[corner_subcell(w, dimension, d)];
      if (same_region != (group[u] == group[w])) return false;
    }
  return std::all_of(touched.begin(), touched.end(), [](char t) { return t != 0; });
}

}  // namespace

CanonicalLabeling canonical_labeling(std::span<const MaterialId> vertex_labels) {
  assert(vertex_labels.size() == 4 || vertex_labels.size() == 8);
  CanonicalLabeling result;
  auto& m = result.materials;
  int& count = result.material_count;
  for (const MaterialId label : vertex_labels) {
    int i = 0;
    while (i < count && m[i] < label) ++i;
    if (i < count && m[i] == label) continue;
    for (int j = count; j > i; --j) m[j] = m[j - 1];
    m[i] = label;
    ++count;
  }
  for (std::size_t v = 0; v < vertex_labels.size(); ++v) {
    const auto rank = std::find(m.begin(), m.begin() + count, vertex_labels[v]) - m.begin();
    result.key |= std::uint32_t(rank) << (3 * v);
  }
  return result;
}

CaseTableEntry case_entry(int dimension, int subdivisions, std::span<const std::uint8_t> ranks) {
  assert(dimension == 2 || dimension == 3);
  assert(int(ranks.size()) == vertex_count(dimension));
  const int labels = *std::max_element(ranks.begin(), ranks.end()) + 1;
  CaseTableEntry entry;
  entry.labels = most_probable_labels(dimension, subdivisions, ranks, labels);
  entry.counts.assign(labels, 0);
  for (std::uint8_t l : entry.labels) ++entry.counts[l];
  if (has_face_saddle(dimension, ranks))
    entry.ambiguity = CaseAmbiguity::face_saddle;
  else if (!regions_match_vertices(dimension, subdivisions, ranks, entry.labels))
    entry.ambiguity = CaseAmbiguity::region_topology;
  return entry;
}

CaseTable::CaseTable(int dimension, int subdivisions)
    : dimension_(dimension), subdivisions_(subdivisions) {
  if (dimension != 2 && dimension != 3) {
    std::ostringstream msg;
    msg << "A case table is built for dimension 2 or 3, not " << dimension << ".";
    throw UsageError(msg.str());
  }
  if (subdivisions < 1 || subdivisions > max_subdivisions) {
    std::ostringstream msg;
    msg << "The subdivision count D is " << subdivisions << "; it must be 1 to " << max_subdivisions
        << ".";
    throw UsageError(msg.str());
  }
}

const CaseTableEntry& CaseTable::entry(const CanonicalLabeling& labeling) const {
  {
    std::shared_lock lock(mutex_);
    const auto it = entries_.find(labeling.key);
    if (it != entries_.end()) return it->second;
  }
  std::array<std::uint8_t, 8> ranks{};
  const int vertices = vertex_count(dimension_);
  for (int v = 0; v < vertices; ++v) ranks[v] = std::uint8_t((labeling.key >> (3 * v)) & 7);
  CaseTableEntry built = case_entry(dimension_, subdivisions_, std::span(ranks.data(), vertices));
  std::unique_lock lock(mutex_);
  return entries_.try_emplace(labeling.key, std::move(built)).first->second;
}

std::size_t CaseTable::size() const {
  std::shared_lock lock(mutex_);
  return entries_.size();
}

}  // namespace vamir::topology
