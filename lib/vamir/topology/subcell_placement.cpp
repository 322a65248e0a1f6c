#include "vamir/topology/subcell_placement.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "vamir/topology/discrete_boundary.h"
#include "vamir/topology/detail/subcell_grid.h"

namespace vamir::inline topology {
namespace {

using topology::detail::SubcellGrid;

constexpr int ridge_radius = 3;  ///< subcells, along each axis

int smoothing_steps(const SubcellGrid& sub) { return 4 * sub.d; }

/// Where a material's field reads its values across one face of a discrete cell.
struct FaceSource {
  enum class Kind : std::uint8_t { outside, fixed, discrete } kind = Kind::outside;
  std::int32_t cell = -1;  ///< discrete: the neighbour's index among the discrete cells
  std::int32_t slot = -1;  ///< discrete: the material's index in the neighbour, -1 if absent
};

/// One discrete cell's materials and, per material, its field over the subcells.
struct CellField {
  std::vector<MaterialCount> counts;
  std::array<CellIndex, 6> neighbours{};
  std::vector<FaceSource> source;  ///< k * directions
  std::vector<float> fixed;        ///< k * directions * face_size: indicators of fixed labels
};

struct Fields {
  std::vector<CellIndex> cells;
  std::vector<std::int32_t> position;  ///< per grid cell: its index in `cells`, or -1
  std::vector<CellField> cell;
  std::vector<std::vector<float>> value;  ///< per discrete cell: k * sub.count values
};

/// The trilinear (bilinear) interpolation of the cell-centred fractions of cell c and its
/// neighbours (clamped at the domain boundary) at c's subcell centres.
std::vector<float> interpolated_fractions(const Problem& problem, const SubcellGrid& sub,
                                          CellIndex c, const std::vector<MaterialCount>& counts) {
  const Grid& grid = problem.grid;
  const int k = int(counts.size());
  const CellCoord x = grid.coord(c), n = grid.cells();
  std::vector<double> sample(27 * std::size_t(k), 0.0);
  for (int o = 0; o < 27; ++o) {
    const int off[3] = {o % 3 - 1, (o / 3) % 3 - 1, o / 9 - 1};
    if (grid.dimension == 2 && off[2] != 0) continue;
    CellCoord y = x;
    for (int axis = 0; axis < grid.dimension; ++axis)
      y[axis] = std::clamp(x[axis] + off[axis], 0, n[axis] - 1);
    const CellIndex nc = grid.index(y);
    for (int j = 0; j < k; ++j) sample[o * k + j] = problem.fractions.of(nc, counts[j].material);
  }
  std::vector<float> field(std::size_t(k) * sub.count, 0.0f);
  const int corners = 1 << grid.dimension;
  for (int s = 0; s < sub.count; ++s) {
    int low[3] = {0, 0, 0};
    double high_weight[3] = {0, 0, 0};
    for (int axis = 0; axis < grid.dimension; ++axis) {
      const double t = (sub.coord[s][axis] + 0.5) / sub.d - 0.5;
      low[axis] = t < 0 ? -1 : 0;
      high_weight[axis] = t < 0 ? 1 + t : t;
    }
    for (int j = 0; j < k; ++j) {
      double value = 0;
      for (int corner = 0; corner < corners; ++corner) {
        double w = 1;
        int o = 0, stride = 1;
        for (int axis = 0; axis < 3; ++axis, stride *= 3) {
          const int up = axis < grid.dimension ? corner >> axis & 1 : 0;
          if (axis < grid.dimension) w *= up ? high_weight[axis] : 1 - high_weight[axis];
          o += (low[axis] + up + 1) * stride;
        }
        value += w * sample[o * k + j];
      }
      field[j * sub.count + s] = float(value);
    }
  }
  return field;
}

/// Shifts each material's field so that its mean over the cell is its share of the subcells.
void match_means(const SubcellGrid& sub, const std::vector<MaterialCount>& counts,
                 std::vector<float>& field) {
  for (std::size_t j = 0; j < counts.size(); ++j) {
    float* f = field.data() + j * sub.count;
    double sum = 0;
    for (int s = 0; s < sub.count; ++s) sum += f[s];
    const float shift = float((counts[j].count - sum) / sub.count);
    for (int s = 0; s < sub.count; ++s) f[s] += shift;
  }
}

/// The sources of every material's values across every face of discrete cell i.
void connect_faces(const Seed& seed, const SubcellGrid& sub, Fields& f, std::size_t i) {
  CellField& cf = f.cell[i];
  const int k = int(cf.counts.size()), face = sub.face_size();
  cf.source.assign(std::size_t(k) * sub.directions, {});
  cf.fixed.assign(std::size_t(k) * sub.directions * face, 0.0f);
  for (int dir = 0; dir < sub.directions; ++dir) {
    const CellIndex nc = topology::detail::neighbour_cell(seed.grid, f.cells[i], dir);
    cf.neighbours[dir] = nc;
    if (nc < 0) continue;
    for (int j = 0; j < k; ++j) {
      FaceSource& src = cf.source[j * sub.directions + dir];
      const MaterialId m = cf.counts[j].material;
      const std::int32_t p = f.position[nc];
      if (p >= 0) {
        src.kind = FaceSource::Kind::discrete;
        src.cell = p;
        const auto& other = f.cell[p].counts;
        for (std::size_t q = 0; q < other.size(); ++q)
          if (other[q].material == m) src.slot = std::int32_t(q);
        continue;
      }
      src.kind = FaceSource::Kind::fixed;
      for (int s = 0; s < sub.count; ++s) {
        const int t = sub.facing[s * sub.directions + dir];
        if (t < 0) continue;
        const auto& x = sub.coord[t];
        cf.fixed[(j * sub.directions + dir) * face + sub.face_slot[s * sub.directions + dir]] =
            seed.label(nc, x[0], x[1], x[2]) == m ? 1.0f : 0.0f;
      }
    }
  }
}

/// One Jacobi step for discrete cell i: every value becomes the mean of its face neighbours'
/// values (none outside the domain), then the cell means are restored.
void smooth_cell(const SubcellGrid& sub, const Fields& f, std::size_t i, std::vector<float>& next) {
  const CellField& cf = f.cell[i];
  const std::vector<float>& own = f.value[i];
  const int k = int(cf.counts.size()), face = sub.face_size();
  next.resize(own.size());
  for (int j = 0; j < k; ++j)
    for (int s = 0; s < sub.count; ++s) {
      float sum = 0;
      int n = 0;
      for (int dir = 0; dir < sub.directions; ++dir) {
        const int e = s * sub.directions + dir;
        if (sub.inner[e] >= 0) {
          sum += own[j * sub.count + sub.inner[e]], ++n;
          continue;
        }
        const FaceSource& src = cf.source[j * sub.directions + dir];
        if (src.kind == FaceSource::Kind::fixed) {
          sum += cf.fixed[(j * sub.directions + dir) * face + sub.face_slot[e]], ++n;
        } else if (src.kind == FaceSource::Kind::discrete) {
          if (src.slot >= 0) sum += f.value[src.cell][src.slot * sub.count + sub.facing[e]];
          ++n;
        }
      }
      next[j * sub.count + s] = sum / float(n);
    }
  match_means(sub, cf.counts, next);
}

/// Material j's field at `steps` subcells from s in direction dir, within the cell or its face
/// neighbour; false beyond them.
bool field_along(const Seed& seed, const SubcellGrid& sub, const Fields& f, std::size_t i, int j,
                 int s, int dir, int steps, float* value) {
  const int axis = dir / 2;
  std::array<int, 3> x = sub.coord[s];
  x[axis] += dir % 2 ? steps : -steps;
  const auto index = [&] { return x[0] + sub.d * (x[1] + sub.d * x[2]); };
  if (x[axis] >= 0 && x[axis] < sub.d) {
    *value = f.value[i][j * sub.count + index()];
    return true;
  }
  const CellIndex nc = f.cell[i].neighbours[dir];
  if (nc < 0 || x[axis] < -sub.d || x[axis] >= 2 * sub.d) return false;
  x[axis] = (x[axis] + sub.d) % sub.d;
  const FaceSource& src = f.cell[i].source[j * sub.directions + dir];
  if (src.kind == FaceSource::Kind::fixed)
    *value = seed.label(nc, x[0], x[1], x[2]) == f.cell[i].counts[j].material ? 1.0f : 0.0f;
  else
    *value = src.slot >= 0 ? f.value[src.cell][src.slot * sub.count + index()] : 0.0f;
  return true;
}

/// Each value divided by the largest within ridge_radius subcells along the axes.
std::vector<float> ridge_normalized(const Seed& seed, const SubcellGrid& sub, const Fields& f,
                                    std::size_t i) {
  const std::vector<float>& field = f.value[i];
  std::vector<float> out(field.size());
  const int k = int(f.cell[i].counts.size());
  for (int j = 0; j < k; ++j)
    for (int s = 0; s < sub.count; ++s) {
      const float own = field[j * sub.count + s];
      float top = own, value = 0;
      for (int dir = 0; dir < sub.directions; ++dir)
        for (int steps = 1; steps <= ridge_radius; ++steps)
          if (field_along(seed, sub, f, i, j, s, dir, steps, &value)) top = std::max(top, value);
      out[j * sub.count + s] = top > 0 ? own / top : 0.0f;
    }
  return out;
}

/// Each material's count placed where its score is highest (greedy over (subcell, material)
/// pairs by decreasing score; ties: lower subcell index, then lower material).
std::vector<MaterialId> assign_by_score(const SubcellGrid& sub,
                                        const std::vector<MaterialCount>& counts,
                                        const std::vector<float>& score) {
  const int k = int(counts.size());
  struct Candidate {
    float score;
    int subcell, material;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(std::size_t(sub.count) * k);
  for (int j = 0; j < k; ++j)
    for (int s = 0; s < sub.count; ++s) candidates.push_back({score[j * sub.count + s], s, j});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.subcell != b.subcell) return a.subcell < b.subcell;
    return a.material < b.material;
  });
  std::vector<MaterialId> labels(sub.count, -1);
  std::vector<int> left(k);
  for (int j = 0; j < k; ++j) left[j] = counts[j].count;
  for (const Candidate& c : candidates) {
    if (labels[c.subcell] >= 0 || left[c.material] == 0) continue;
    labels[c.subcell] = counts[c.material].material;
    --left[c.material];
  }
  return labels;
}

}  // namespace

void place_discrete_subcells(const Problem& problem, Seed& seed) {
  const SubcellGrid sub(seed.grid.dimension, seed.subdivisions);
  Fields f;
  f.cells = topology::detail::discrete_cells(seed);
  const std::size_t n = f.cells.size();
  f.position.assign(seed.stage.size(), -1);
  for (std::size_t i = 0; i < n; ++i) f.position[f.cells[i]] = std::int32_t(i);
  f.cell.resize(n);
  f.value.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    f.cell[i].counts = subcell_counts(problem.fractions.cell(f.cells[i]), sub.count);
    f.value[i] = interpolated_fractions(problem, sub, f.cells[i], f.cell[i].counts);
    match_means(sub, f.cell[i].counts, f.value[i]);
  });
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { connect_faces(seed, sub, f, i); });
  std::vector<std::vector<float>> next(n);
  for (int step = 0; step < smoothing_steps(sub); ++step) {
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { smooth_cell(sub, f, i, next[i]); });
    std::swap(f.value, next);
  }
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    const auto labels = assign_by_score(sub, f.cell[i].counts, ridge_normalized(seed, sub, f, i));
    std::copy(labels.begin(), labels.end(),
              seed.subcell_labels.begin() + seed.subcell_offset[f.cells[i]]);
  });
}

}  // namespace vamir::topology
