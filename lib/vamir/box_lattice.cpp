#include "vamir/box_lattice.h"

#include <algorithm>
#include <limits>

#include "vamir/error.h"

namespace vamir {
namespace {

const char* axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

std::string coord_text(const CellCoord& ijk) {
  return "(" + std::to_string(ijk[0]) + ", " + std::to_string(ijk[1]) + ", " +
         std::to_string(ijk[2]) + ")";
}

[[noreturn]] void reject(const LatticeSource& source, std::size_t part, std::int64_t cell,
                         const std::string& what) {
  throw InputError(source.part_names[part] + ": cell " + std::to_string(cell) + " " + what +
                   source.supported);
}

/// Sorted coordinates grouped into nodes: a gap above `tol` starts a new node, whose value is
/// the median of its group (a value read from the file, not a mean of them).
struct AxisNodes {
  std::vector<double> nodes;
  std::vector<double> lowest;  ///< the smallest coordinate of each node's group
  int index(double x) const {
    return int(std::upper_bound(lowest.begin(), lowest.end(), x) - lowest.begin()) - 1;
  }
};

AxisNodes axis_nodes(std::vector<double> values, double tol) {
  std::sort(values.begin(), values.end());
  AxisNodes axis;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= values.size(); ++i)
    if (i == values.size() || values[i] - values[i - 1] > tol) {
      axis.lowest.push_back(values[start]);
      axis.nodes.push_back(values[start + (i - 1 - start) / 2]);
      start = i;
    }
  return axis;
}

/// Every lattice cell filled by exactly one box.
void check_filled(const BoxLattice& lattice, const LatticeSource& source) {
  Grid grid;
  grid.nodes = lattice.nodes;
  std::vector<std::pair<std::int32_t, std::int64_t>> filler(std::size_t(grid.cell_count()),
                                                            {-1, -1});
  for (std::size_t m = 0; m < lattice.cells.size(); ++m)
    for (std::size_t c = 0; c < lattice.cells[m].size(); ++c) {
      auto& slot = filler[std::size_t(lattice.cells[m][c])];
      if (slot.first >= 0)
        reject(source, m, std::int64_t(c),
               "fills lattice cell " + coord_text(grid.coord(lattice.cells[m][c])) + " as cell " +
                   std::to_string(slot.second) + " of " +
                   source.part_names[std::size_t(slot.first)] + " does");
      slot = {std::int32_t(m), std::int64_t(c)};
    }
  for (std::size_t g = 0; g < filler.size(); ++g)
    if (filler[g].first < 0)
      throw InputError(source.part_names.front() + ": no cell fills lattice cell " +
                       coord_text(grid.coord(CellIndex(g))) + " (a hole, as an obstacle leaves)" +
                       source.supported);
}

}  // namespace

BoxLattice box_lattice(const std::vector<std::vector<Box>>& boxes, double relative_tolerance,
                       const LatticeSource& source) {
  double smallest = std::numeric_limits<double>::infinity();
  std::int64_t total = 0;
  for (const auto& part : boxes) {
    for (const Box& box : part)
      for (int a = 0; a < 3; ++a) smallest = std::min(smallest, box.hi[a] - box.lo[a]);
    total += std::int64_t(part.size());
  }
  if (total == 0)
    throw InputError(
        (source.part_names.empty() ? std::string("the input") : source.part_names.front()) +
        ": the mesh has no cells");
  BoxLattice lattice;
  lattice.tolerance = relative_tolerance * smallest;

  std::array<AxisNodes, 3> axes;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> values;
    values.reserve(2 * std::size_t(total));
    for (const auto& part : boxes)
      for (const Box& box : part) {
        values.push_back(box.lo[a]);
        values.push_back(box.hi[a]);
      }
    axes[a] = axis_nodes(std::move(values), lattice.tolerance);
    lattice.nodes[a] = axes[a].nodes;
  }
  const CellCoord n{int(lattice.nodes[0].size()) - 1, int(lattice.nodes[1].size()) - 1,
                    int(lattice.nodes[2].size()) - 1};
  lattice.cells.resize(boxes.size());
  for (std::size_t m = 0; m < boxes.size(); ++m) {
    lattice.cells[m].resize(boxes[m].size());
    for (std::size_t c = 0; c < boxes[m].size(); ++c) {
      CellCoord ijk{};
      for (int a = 0; a < 3; ++a) {
        const int lo = axes[a].index(boxes[m][c].lo[a]), hi = axes[a].index(boxes[m][c].hi[a]);
        if (hi != lo + 1)
          reject(source, m, std::int64_t(c),
                 "spans " + std::to_string(hi - lo) + " intervals of the " + axis_name(a) +
                     " coordinates of the mesh's points, not 1");
        ijk[a] = lo;
      }
      lattice.cells[m][c] = ijk[0] + CellIndex(n[0]) * (ijk[1] + CellIndex(n[1]) * ijk[2]);
    }
  }
  // Fewer cells than the lattice has means holes, which check_filled names; a lattice far larger
  // than the cells (scattered cells) is refused before its occupancy is allocated.
  if (double(n[0]) * n[1] * n[2] > 8.0 * double(total) + 1024)
    throw InputError(source.part_names.front() + ": the mesh's " + std::to_string(total) +
                     " cells fill little of the " + std::to_string(n[0]) + " x " +
                     std::to_string(n[1]) + " x " + std::to_string(n[2]) +
                     " lattice of their coordinates" + source.supported);
  check_filled(lattice, source);
  return lattice;
}

}  // namespace vamir
