#include "vamir/topology/discrete_boundary.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>

#include "vamir/limits.h"
#include "vamir/topology/detail/subcell_grid.h"
#include "vamir/topology/subcell_placement.h"

namespace vamir::inline topology {
namespace {

using topology::detail::neighbour_cell;
using topology::detail::SubcellGrid;

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Counter-based randomness: the same (seed, sweep, cell, attempt) gives the same number on any
/// thread, in any order.
std::uint64_t random_key(std::uint64_t seed, int sweep, CellIndex cell, int attempt) {
  return mix(mix(mix(mix(seed) ^ std::uint64_t(sweep)) ^ std::uint64_t(cell)) ^
             std::uint64_t(attempt));
}

/// The label of the subcell facing subcell s of a cell across its face in direction dir.
MaterialId facing_label(const Seed& seed, const SubcellGrid& sub, CellIndex neighbour, int s,
                        int dir) {
  const auto& x = sub.coord[sub.facing[s * sub.directions + dir]];
  return seed.label(neighbour, x[0], x[1], x[2]);
}

int parity_colour(const Grid& grid, CellIndex c) {
  const CellCoord x = grid.coord(c);
  return (x[0] & 1) | (x[1] & 1) << 1 | (x[2] & 1) << 2;
}

/// One cell's labels as ranks among its materials, with per subcell the number of face
/// neighbours of each rank (neighbours in adjacent cells included; other materials and the
/// outside count for no rank).
struct CellState {
  std::vector<MaterialId> materials;
  int k = 0;
  std::vector<int> label;
  std::vector<int> like;  ///< count * k

  int rank_of(MaterialId m) const {
    const auto it = std::lower_bound(materials.begin(), materials.end(), m);
    return it != materials.end() && *it == m ? int(it - materials.begin()) : k;
  }
};

CellState load_cell(const Seed& seed, const SubcellGrid& sub, CellIndex c) {
  CellState st;
  const MaterialId* own = seed.subcell_labels.data() + seed.subcell_offset[c];
  st.materials.assign(own, own + sub.count);
  std::sort(st.materials.begin(), st.materials.end());
  st.materials.erase(std::unique(st.materials.begin(), st.materials.end()), st.materials.end());
  st.k = int(st.materials.size());
  st.label.resize(sub.count);
  for (int s = 0; s < sub.count; ++s) st.label[s] = st.rank_of(own[s]);
  st.like.assign(std::size_t(sub.count) * st.k, 0);
  std::array<CellIndex, 6> neighbours{};
  for (int dir = 0; dir < sub.directions; ++dir)
    neighbours[dir] = neighbour_cell(seed.grid, c, dir);
  for (int s = 0; s < sub.count; ++s)
    for (int dir = 0; dir < sub.directions; ++dir) {
      const int t = sub.inner[s * sub.directions + dir];
      int r = st.k;
      if (t >= 0)
        r = st.label[t];
      else if (neighbours[dir] >= 0)
        r = st.rank_of(facing_label(seed, sub, neighbours[dir], s, dir));
      if (r < st.k) ++st.like[s * st.k + r];
    }
  return st;
}

void swap_labels(const SubcellGrid& sub, CellState& st, int s1, int s2) {
  const int a = st.label[s1], b = st.label[s2];
  for (int dir = 0; dir < sub.directions; ++dir) {
    const int t1 = sub.inner[s1 * sub.directions + dir];
    if (t1 >= 0) --st.like[t1 * st.k + a], ++st.like[t1 * st.k + b];
    const int t2 = sub.inner[s2 * sub.directions + dir];
    if (t2 >= 0) --st.like[t2 * st.k + b], ++st.like[t2 * st.k + a];
  }
  st.label[s1] = b;
  st.label[s2] = a;
}

struct PassResult {
  std::int64_t delta = 0;  ///< energy change
  std::int64_t changed = 0;
  std::int64_t improving = 0;
};

/// A pass's candidate subcells with, per candidate and rank r, the change in unlike pairs from
/// that subcell alone taking rank r (so a swap's change is two table entries plus corrections).
struct Candidates {
  std::vector<int> subcell;
  std::vector<int> position;  ///< per subcell: its index among the candidates, or -1
  std::vector<int> label;     ///< per candidate
  std::vector<int> turn;      ///< per candidate * k

  void refresh(const CellState& st, int u) {
    const int s = subcell[u], k = st.k;
    label[u] = st.label[s];
    for (int r = 0; r < k; ++r) turn[u * k + r] = st.like[s * k + label[u]] - st.like[s * k + r];
  }
};

Candidates pass_candidates(const SubcellGrid& sub, const CellState& st) {
  Candidates cand;
  cand.position.assign(sub.count, -1);
  for (int s = 0; s < sub.count; ++s)
    if (st.like[s * st.k + st.label[s]] < sub.directions) {
      cand.position[s] = int(cand.subcell.size());
      cand.subcell.push_back(s);
    }
  const int m = int(cand.subcell.size());
  cand.label.resize(m);
  cand.turn.resize(std::size_t(m) * st.k);
  for (int u = 0; u < m; ++u) cand.refresh(st, u);
  return cand;
}

/// After a swap, the candidates whose table entries may have changed: the pair and their
/// neighbours in the cell.
void refresh_around(const SubcellGrid& sub, const CellState& st, Candidates& cand, int s) {
  if (cand.position[s] >= 0) cand.refresh(st, cand.position[s]);
  for (int dir = 0; dir < sub.directions; ++dir) {
    const int t = sub.inner[s * sub.directions + dir];
    if (t >= 0 && cand.position[t] >= 0) cand.refresh(st, cand.position[t]);
  }
}

/// One quench pass over cell c (3.3): for each candidate subcell, in a random order, the swap
/// with the partner lowering the energy most, taken when it does not raise it (swaps that keep
/// it let regions drift along plateaus; only lowering ones count as progress). Candidates are
/// the subcells with a neighbour of another label: a subcell inside its region would add
/// 2 dim unlike pairs by changing, which no partner can win back, so no improving swap is
/// missed.
PassResult quench_pass(Seed& seed, const SubcellGrid& sub, CellIndex c, std::uint64_t random_seed,
                       int sweep) {
  CellState st = load_cell(seed, sub, c);
  const int k = st.k;
  Candidates cand = pass_candidates(sub, st);
  PassResult result;
  const int m = int(cand.subcell.size());
  if (m < 2) return result;
  constexpr int barred = 1 << 20;  // keeps a partner of the same label from being chosen
  std::vector<int> offset(k), bonus(m, 0);
  const std::uint64_t start = random_key(random_seed, sweep, c, 0) % std::uint64_t(m);
  for (int attempt = 0; attempt < m; ++attempt) {
    const int s1 = cand.subcell[(start + attempt) % m];
    const int a = st.label[s1];
    for (int b = 0; b < k; ++b)
      offset[b] = b == a ? barred : st.like[s1 * k + a] - st.like[s1 * k + b];
    // The pair's own face stays unlike: +2 against the two "like after" counts.
    for (int dir = 0; dir < sub.directions; ++dir)
      if (const int t = sub.inner[s1 * sub.directions + dir]; t >= 0 && cand.position[t] >= 0)
        bonus[cand.position[t]] = 2;
    const int from = int(random_key(random_seed, sweep, c, attempt + 1) % std::uint64_t(m));
    int best = 1, partner = -1;
    const auto scan = [&](int lo, int hi) {
      for (int u = lo; u < hi; ++u) {
        const int change = cand.turn[u * k + a] + offset[cand.label[u]] + bonus[u];
        if (change < best) best = change, partner = u;
      }
    };
    scan(from, m);
    scan(0, from);
    for (int dir = 0; dir < sub.directions; ++dir)
      if (const int t = sub.inner[s1 * sub.directions + dir]; t >= 0 && cand.position[t] >= 0)
        bonus[cand.position[t]] = 0;
    if (partner < 0) continue;
    const int s2 = cand.subcell[partner];
    swap_labels(sub, st, s1, s2);
    refresh_around(sub, st, cand, s1);
    refresh_around(sub, st, cand, s2);
    result.delta += best;
    ++result.changed;
    if (best < 0) ++result.improving;
  }
  if (result.changed > 0) {
    MaterialId* own = seed.subcell_labels.data() + seed.subcell_offset[c];
    for (int s = 0; s < sub.count; ++s) own[s] = st.materials[st.label[s]];
  }
  return result;
}

/// Unlike pairs of cell c: inside it, across its upper faces, and across its lower faces to
/// cells that are not discrete (a discrete lower neighbour counts that face itself).
std::int64_t cell_energy(const Seed& seed, const SubcellGrid& sub, CellIndex c) {
  std::int64_t energy = 0;
  const MaterialId* own = seed.subcell_labels.data() + seed.subcell_offset[c];
  for (int dir = 0; dir < sub.directions; ++dir) {
    const CellIndex nc = neighbour_cell(seed.grid, c, dir);
    const bool counted_here = dir % 2 == 1 || (nc >= 0 && seed.stage[nc] != SeedStage::discrete);
    for (int s = 0; s < sub.count; ++s) {
      const int t = sub.inner[s * sub.directions + dir];
      if (t >= 0) {
        if (dir % 2 == 1 && own[t] != own[s]) ++energy;
      } else if (nc >= 0 && counted_here && facing_label(seed, sub, nc, s, dir) != own[s]) {
        ++energy;
      }
    }
  }
  return energy;
}

/// A material's only subcell in cell c, touching no subcell of it, while a cell around holds the
/// material: a piece of a feature passing the cell's corner, which one subcell cannot join to
/// the rest. Returns the label it should take instead (the most common of the cell's other
/// materials among its face neighbours, lower id on ties; the cell's dominant one if none), or
/// -1 to keep it.
MaterialId sliver_replacement(const Problem& problem, const Seed& seed, const SubcellGrid& sub,
                              CellIndex c, int s, double drop_limit) {
  const MaterialId* own = seed.subcell_labels.data() + seed.subcell_offset[c];
  const MaterialId m = own[s];
  const auto cell = problem.fractions.cell(c);
  if (problem.fractions.of(c, m) > drop_limit) return -1;
  for (int t = 0; t < sub.count; ++t)
    if (t != s && own[t] == m) return -1;
  std::vector<MaterialId> around;
  for (int dir = 0; dir < sub.directions; ++dir) {
    const int t = sub.inner[s * sub.directions + dir];
    if (t >= 0) {
      around.push_back(own[t]);
    } else if (const CellIndex nc = neighbour_cell(seed.grid, c, dir); nc >= 0) {
      around.push_back(facing_label(seed, sub, nc, s, dir));
    }
  }
  if (std::find(around.begin(), around.end(), m) != around.end()) return -1;
  const Grid& grid = seed.grid;
  const CellCoord x = grid.coord(c), n = grid.cells();
  bool elsewhere = false;
  for (int o = 0; o < 27 && !elsewhere; ++o) {
    const int off[3] = {o % 3 - 1, (o / 3) % 3 - 1, o / 9 - 1};
    if (o == 13 || (grid.dimension == 2 && off[2] != 0)) continue;
    CellCoord y = x;
    bool inside = true;
    for (int axis = 0; axis < 3; ++axis) {
      y[axis] += off[axis];
      inside = inside && y[axis] >= 0 && y[axis] < n[axis];
    }
    elsewhere = inside && problem.fractions.of(grid.index(y), m) > mixed_threshold;
  }
  if (!elsewhere) return -1;
  MaterialId best = dominant_material(cell);
  int best_votes = 0;
  for (const MaterialFraction& e : cell) {
    if (e.material == m || e.fraction <= mixed_threshold) continue;
    const int votes = int(std::count(around.begin(), around.end(), e.material));
    if (votes > best_votes) best = e.material, best_votes = votes;
  }
  return best;
}

/// Drops the isolated slivers (sliver_replacement) of every discrete cell; decisions are taken
/// on the labels before any change, so the result does not depend on the order.
std::int64_t drop_isolated_slivers(const Problem& problem, Seed& seed, double drop_limit) {
  const SubcellGrid sub(seed.grid.dimension, seed.subdivisions);
  const std::vector<CellIndex> cells = topology::detail::discrete_cells(seed);
  std::vector<std::vector<std::pair<int, MaterialId>>> changes(cells.size());
  tbb::parallel_for(std::size_t(0), cells.size(), [&](std::size_t i) {
    for (int s = 0; s < sub.count; ++s)
      if (const MaterialId r = sliver_replacement(problem, seed, sub, cells[i], s, drop_limit);
          r >= 0)
        changes[i].push_back({s, r});
  });
  std::int64_t dropped = 0;
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (const auto& [s, r] : changes[i]) {
      seed.subcell_labels[seed.subcell_offset[cells[i]] + s] = r;
      ++dropped;
    }
  return dropped;
}

}  // namespace

std::vector<MaterialCount> subcell_counts(std::span<const MaterialFraction> cell, int subcells) {
  assert(subcells >= 1);
  struct Share {
    MaterialId material;
    double fraction, quota;
    int count;
  };
  std::vector<Share> shares;
  for (const MaterialFraction& e : cell)
    if (e.fraction > mixed_threshold)
      shares.push_back({e.material, e.fraction, e.fraction * subcells, 0});
  if (shares.empty()) shares.push_back({dominant_material(cell), 1.0, double(subcells), 0});
  if (int(shares.size()) > subcells) {
    std::stable_sort(shares.begin(), shares.end(),
                     [](const Share& a, const Share& b) { return a.fraction > b.fraction; });
    shares.resize(subcells);
    std::sort(shares.begin(), shares.end(),
              [](const Share& a, const Share& b) { return a.material < b.material; });
  }
  int total = 0;
  for (Share& s : shares) total += s.count = std::max(1, int(std::floor(s.quota)));
  while (total < subcells) {
    Share* best = &shares[0];
    for (Share& s : shares)
      if (s.quota - s.count > best->quota - best->count) best = &s;
    ++best->count, ++total;
  }
  while (total > subcells) {
    Share* best = nullptr;
    for (Share& s : shares)
      if (s.count > 1 && (!best || s.quota - s.count < best->quota - best->count)) best = &s;
    --best->count, --total;
  }
  std::vector<MaterialCount> counts;
  for (const Share& s : shares) counts.push_back({s.material, s.count});
  return counts;
}

std::int64_t potts_energy(const Seed& seed) {
  const SubcellGrid sub(seed.grid.dimension, seed.subdivisions);
  const std::vector<CellIndex> cells = topology::detail::discrete_cells(seed);
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, cells.size()), std::int64_t(0),
      [&](const tbb::blocked_range<std::size_t>& r, std::int64_t e) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) e += cell_energy(seed, sub, cells[i]);
        return e;
      },
      std::plus<>());
}

DiscreteBoundaryResult discretized_boundary(const Problem& problem, Seed& seed,
                                            const DiscreteBoundaryOptions& options) {
  place_discrete_subcells(problem, seed);
  DiscreteBoundaryResult result = quench(seed, options);
  if (options.bridge_islands) result.bridges = bridge_islands(problem, seed);
  result.dropped_slivers = drop_isolated_slivers(
      problem, seed,
      problem.grid.dimension == 3 ? options.sliver_drop_limit : options.sliver_drop_limit_2d);
  if (result.bridges.bridges > 0 || result.dropped_slivers > 0)
    result.energy.push_back(potts_energy(seed));
  return result;
}

DiscreteBoundaryResult quench(Seed& seed, const DiscreteBoundaryOptions& options) {
  const SubcellGrid sub(seed.grid.dimension, seed.subdivisions);
  const std::vector<CellIndex> cells = topology::detail::discrete_cells(seed);
  DiscreteBoundaryResult result;
  std::int64_t energy = potts_energy(seed);
  result.energy.push_back(energy);
  std::array<std::vector<CellIndex>, 8> colours;
  for (CellIndex c : cells) colours[parity_colour(seed.grid, c)].push_back(c);
  std::vector<std::atomic<std::uint8_t>> dirty(seed.stage.size());
  for (CellIndex c : cells) dirty[c].store(1, std::memory_order_relaxed);

  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    std::int64_t delta = 0, improving = 0;
    for (const std::vector<CellIndex>& colour : colours) {
      const PassResult r = tbb::parallel_reduce(
          tbb::blocked_range<std::size_t>(0, colour.size()), PassResult{},
          [&](const tbb::blocked_range<std::size_t>& range, PassResult sum) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
              const CellIndex c = colour[i];
              if (!dirty[c].exchange(0, std::memory_order_relaxed)) continue;
              const PassResult p = quench_pass(seed, sub, c, options.random_seed, sweep);
              sum.delta += p.delta;
              sum.improving += p.improving;
              if (p.improving == 0) continue;
              dirty[c].store(1, std::memory_order_relaxed);
              for (int dir = 0; dir < sub.directions; ++dir) {
                const CellIndex nc = neighbour_cell(seed.grid, c, dir);
                if (nc >= 0 && seed.stage[nc] == SeedStage::discrete)
                  dirty[nc].store(1, std::memory_order_relaxed);
              }
            }
            return sum;
          },
          [](PassResult a, const PassResult& b) {
            a.delta += b.delta;
            a.improving += b.improving;
            return a;
          });
      delta += r.delta;
      improving += r.improving;
    }
    energy += delta;
    result.energy.push_back(energy);
    result.sweeps = sweep + 1;
    if (improving == 0) break;
  }
  return result;
}

}  // namespace vamir::topology
