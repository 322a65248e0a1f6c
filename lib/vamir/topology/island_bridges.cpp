#include "vamir/topology/island_bridges.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include "vamir/limits.h"
#include "vamir/topology/detail/subcell_grid.h"

namespace vamir::inline topology {
namespace {

using topology::detail::neighbour_cell;
using topology::detail::SubcellGrid;

constexpr int cost_where_present = 1;
constexpr int cost_where_absent = 3;

/// A subcell of a mixed cell.
struct Subcell {
  CellIndex cell;
  int s;
};

/// One material's pieces over the mixed cells that hold it: union-find over its subcells, with
/// per piece whether it is anchored and its members.
class Pieces {
 public:
  Pieces(const Seed& seed, const SubcellGrid& sub, MaterialId m) : seed_(seed), sub_(sub), m_(m) {}

  void add_cell(CellIndex c) {
    if (position_.count(c)) return;
    position_[c] = int(cells_.size());
    cells_.push_back(c);
    const int base = int(parent_.size());
    parent_.resize(parent_.size() + sub_.count);
    anchored_.resize(parent_.size(), 0);
    members_.resize(parent_.size());
    for (int s = 0; s < sub_.count; ++s) {
      parent_[base + s] = base + s;
      if (label(c, s) == m_) members_[base + s] = {base + s};
    }
  }
  /// Joins the material's subcells of the cells added so far across faces and marks the pieces
  /// touching a marching cell or a pure cell of the material.
  void connect() {
    for (std::size_t p = 0; p < cells_.size(); ++p)
      for (int s = 0; s < sub_.count; ++s)
        if (label(cells_[p], s) == m_) connect_subcell({cells_[p], s});
  }
  void connect_subcell(Subcell x) {
    const int i = id(x);
    if (seed_.stage[x.cell] == SeedStage::marching) anchor(i);
    for (int dir = 0; dir < sub_.directions; ++dir) {
      const int t = sub_.inner[x.s * sub_.directions + dir];
      if (t >= 0) {
        if (label(x.cell, t) == m_) unite(i, id({x.cell, t}));
        continue;
      }
      const CellIndex nc = neighbour_cell(seed_.grid, x.cell, dir);
      if (nc < 0) continue;
      if (seed_.subcell_offset[nc] < 0) {
        if (seed_.cell_material[nc] == m_) anchor(i);
        continue;
      }
      const int f = sub_.facing[x.s * sub_.directions + dir];
      if (label(nc, f) == m_ && position_.count(nc)) unite(i, id({nc, f}));
    }
  }
  int id(Subcell x) const { return position_.at(x.cell) * sub_.count + x.s; }
  Subcell subcell(int i) const { return {cells_[i / sub_.count], i % sub_.count}; }
  int size() const { return int(parent_.size()); }
  bool holds(CellIndex c) const { return position_.count(c) > 0; }
  int find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (members_[a].size() < members_[b].size()) std::swap(a, b);
    parent_[b] = a;
    anchored_[a] |= anchored_[b];
    members_[a].insert(members_[a].end(), members_[b].begin(), members_[b].end());
    members_[b].clear();
    members_[b].shrink_to_fit();
  }
  /// Makes subcell x, just relabelled to the material, a member of its (so far lone) piece.
  void adopt(Subcell x) {
    const int i = id(x);
    if (find(i) == i && members_[i].empty()) members_[i] = {i};
  }
  void anchor(int i) { anchored_[find(i)] = 1; }
  bool anchored(int i) { return anchored_[find(i)]; }
  const std::vector<int>& members(int root) const { return members_[root]; }
  MaterialId label(CellIndex c, int s) const {
    return seed_.subcell_labels[seed_.subcell_offset[c] + s];
  }

 private:
  const Seed& seed_;
  const SubcellGrid& sub_;
  MaterialId m_;
  std::unordered_map<CellIndex, int> position_;
  std::vector<CellIndex> cells_;
  std::vector<int> parent_;
  std::vector<char> anchored_;
  std::vector<std::vector<int>> members_;
};

/// Where a cheapest path from a piece ended.
struct Bridge {
  std::vector<Subcell> path;   ///< the subcells to relabel
  Subcell reached{-1, 0};      ///< a subcell of the material reached, cell -1 when a pure cell
  bool found = false;
};

std::int64_t key(const Seed& seed, Subcell x) { return seed.subcell_offset[x.cell] + x.s; }

/// Dijkstra from the piece with root `root` over subcells of discrete cells to the nearest
/// subcell of m outside it (ties by subcell order).
Bridge cheapest_bridge(const Problem& problem, const Seed& seed, const SubcellGrid& sub,
                       Pieces& pieces, int root, MaterialId m, int max_cost) {
  using Entry = std::pair<int, std::int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::unordered_map<std::int64_t, int> dist;
  std::unordered_map<std::int64_t, std::int64_t> parent;
  std::unordered_map<std::int64_t, Subcell> where;
  for (int i : pieces.members(root)) {
    const Subcell x = pieces.subcell(i);
    const std::int64_t k = key(seed, x);
    dist[k] = 0, parent[k] = -1, where[k] = x;
    queue.push({0, k});
  }
  const auto path_to = [&](std::int64_t k) {
    Bridge b;
    for (; k >= 0 && pieces.label(where[k].cell, where[k].s) != m; k = parent[k])
      b.path.push_back(where[k]);
    b.found = true;
    return b;
  };
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (d != dist[k]) continue;
    const Subcell x = where[k];
    for (int dir = 0; dir < sub.directions; ++dir) {
      Subcell y{x.cell, sub.inner[x.s * sub.directions + dir]};
      if (y.s < 0) {
        y.cell = neighbour_cell(seed.grid, x.cell, dir);
        if (y.cell < 0) continue;
        if (seed.subcell_offset[y.cell] < 0) {
          if (seed.cell_material[y.cell] != m) continue;
          return path_to(k);  // reached a pure cell of m: `reached` stays -1
        }
        y.s = sub.facing[x.s * sub.directions + dir];
      }
      int step = 0;
      if (pieces.label(y.cell, y.s) == m) {
        if (!pieces.holds(y.cell) || pieces.find(pieces.id(y)) != root) {
          Bridge b = path_to(k);
          b.reached = y;
          return b;
        }
      } else {
        if (seed.stage[y.cell] != SeedStage::discrete) continue;
        step = problem.fractions.of(y.cell, m) > mixed_threshold ? cost_where_present
                                                                  : cost_where_absent;
      }
      const std::int64_t ky = key(seed, y);
      const auto it = dist.find(ky);
      if (d + step > max_cost || (it != dist.end() && it->second <= d + step)) continue;
      dist[ky] = d + step, parent[ky] = k, where[ky] = y;
      queue.push({d + step, ky});
    }
  }
  return {};
}

/// Whether relabelling `path` would take the last subcell of some material from a cell.
bool empties_a_material(const Seed& seed, const Pieces& pieces, const std::vector<Subcell>& path) {
  std::vector<std::pair<std::pair<CellIndex, MaterialId>, int>> taken;
  for (const Subcell& x : path) {
    const std::pair<CellIndex, MaterialId> k{x.cell, pieces.label(x.cell, x.s)};
    auto it = std::find_if(taken.begin(), taken.end(), [&](const auto& e) { return e.first == k; });
    if (it == taken.end()) taken.push_back({k, 1});
    else ++it->second;
  }
  const int per_cell = seed.subcells_per_cell();
  for (const auto& [k, n] : taken) {
    const MaterialId* own = seed.subcell_labels.data() + seed.subcell_offset[k.first];
    if (std::count(own, own + per_cell, k.second) <= n) return true;
  }
  return false;
}

/// Relabels the path to m and merges it, the piece and what it reached.
void build_bridge(Seed& seed, Pieces& pieces, int root, const Bridge& b, MaterialId m) {
  for (const Subcell& x : b.path) {
    seed.subcell_labels[seed.subcell_offset[x.cell] + x.s] = m;
    pieces.add_cell(x.cell);
    pieces.adopt(x);
  }
  for (const Subcell& x : b.path) pieces.connect_subcell(x);
  if (b.reached.cell < 0) pieces.anchor(root);
  else pieces.unite(root, pieces.id(b.reached));
}

/// The bridges of one material.
IslandBridges bridge_material(const Problem& problem, Seed& seed, const SubcellGrid& sub,
                              MaterialId m, const std::vector<CellIndex>& cells, int max_cost) {
  Pieces pieces(seed, sub, m);
  for (CellIndex c : cells) pieces.add_cell(c);
  pieces.connect();
  IslandBridges done;
  const int initial = pieces.size();
  std::vector<char> tried;
  for (int i = 0; i < initial; ++i) {
    tried.resize(pieces.size(), 0);
    const Subcell x = pieces.subcell(i);
    if (pieces.label(x.cell, x.s) != m || seed.stage[x.cell] != SeedStage::discrete) continue;
    int root = pieces.find(i);
    if (tried[root]) continue;
    while (!pieces.anchored(root)) {
      const Bridge b = cheapest_bridge(problem, seed, sub, pieces, root, m, max_cost);
      if (!b.found || empties_a_material(seed, pieces, b.path)) break;
      build_bridge(seed, pieces, root, b, m);
      ++done.bridges;
      done.subcells += std::int64_t(b.path.size());
      root = pieces.find(root);
    }
    tried.resize(pieces.size(), 0);
    tried[root] = 1;
  }
  return done;
}

}  // namespace

IslandBridges bridge_islands(const Problem& problem, Seed& seed,
                             const IslandBridgeOptions& options) {
  const SubcellGrid sub(seed.grid.dimension, seed.subdivisions);
  std::vector<std::vector<CellIndex>> cells_of(problem.materials.size());
  std::vector<bool> has_discrete(problem.materials.size(), false);
  for (CellIndex c = 0; c < seed.grid.cell_count(); ++c) {
    if (seed.subcell_offset[c] < 0) continue;
    const MaterialId* own = seed.subcell_labels.data() + seed.subcell_offset[c];
    for (int s = 0; s < sub.count; ++s) {
      std::vector<CellIndex>& list = cells_of[own[s]];
      if (list.empty() || list.back() != c) list.push_back(c);
      if (seed.stage[c] == SeedStage::discrete) has_discrete[own[s]] = true;
    }
  }
  IslandBridges total;
  const int max_cost = options.max_cost_per_subdivision * seed.subdivisions;
  for (MaterialId m = 0; m < MaterialId(cells_of.size()); ++m) {
    if (!has_discrete[m]) continue;
    const IslandBridges done = bridge_material(problem, seed, sub, m, cells_of[m], max_cost);
    total.bridges += done.bridges;
    total.subcells += done.subcells;
  }
  return total;
}

}  // namespace vamir::topology
