#include "vamir/grid.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir {
namespace {

const char* axis_name(int axis) { return axis == 0 ? "x" : (axis == 1 ? "y" : "z"); }

void check_size(const std::array<std::vector<double>, 3>& nodes, const std::string& source) {
  std::int64_t total = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const std::int64_t n = std::int64_t(nodes[axis].size()) - 1;
    if (n < 1 || n > max_cells_per_axis) {
      std::ostringstream msg;
      msg << source << ": the grid has " << n << " cells along " << axis_name(axis)
          << "; the rule is 1 to " << max_cells_per_axis << " cells per axis";
      throw InputError(msg.str());
    }
    total *= n;
    if (total > max_cells) {
      std::ostringstream msg;
      msg << source << ": the grid would have more than " << max_cells
          << " cells; refusing to allocate it";
      throw InputError(msg.str());
    }
  }
}

void check_increasing(const std::vector<double>& x, int axis, const std::string& source) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1]))) {
      std::ostringstream msg;
      msg.precision(17);
      msg << source << ": " << axis_name(axis) << " coordinate " << i << " is " << x[i];
      if (i > 0) msg << " after " << x[i - 1];
      msg << "; the rule is finite, strictly increasing coordinates";
      throw InputError(msg.str());
    }
  }
}

// The shortest text that reads back as v (1e-250, not 1.0000000000000001e-250).
std::string number(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

void check_axis_range(const std::vector<double>& x, int axis, const std::string& source) {
  double magnitude = 0;
  for (const double v : x) magnitude = std::max(magnitude, std::abs(v));
  if (!(magnitude <= max_coordinate))
    throw InputError(source + ": a " + axis_name(axis) + " coordinate is " +
                     number(std::abs(x.front()) > std::abs(x.back()) ? x.front() : x.back()) +
                     "; the rule is coordinates within +-" + number(max_coordinate));
  const double least = std::max(min_spacing, min_relative_spacing * magnitude);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double width = x[i + 1] - x[i];
    if (!(width >= least))
      throw InputError(source + ": cell " + std::to_string(i) + " along " + axis_name(axis) +
                       " is " + number(width) + " wide (" + number(x[i]) + " to " +
                       number(x[i + 1]) + "); the rule is widths of at least " +
                       number(min_spacing) + " and " + number(min_relative_spacing) +
                       " times the largest coordinate's magnitude");
  }
}

}  // namespace

void check_geometry_range(const Grid& grid, const std::string& source) {
  for (int axis = 0; axis < grid.dimension; ++axis)
    check_axis_range(grid.nodes[axis], axis, source);
}

double Grid::domain_volume() const {
  const Box b = bounds();
  return (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z);
}

bool Grid::is_uniform() const {
  for (const auto& x : nodes) {
    const double h = (x.back() - x.front()) / double(x.size() - 1);
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
      if (std::abs((x[i + 1] - x[i]) - h) > 1e-12 * std::abs(x.back() - x.front())) return false;
  }
  return true;
}

// A guess from the mean spacing, corrected by a short walk (exact on uniform grids up to
// rounding), with the binary search only where the guess is far off (strongly graded axes): the
// active interface's sweeps and the clipping locate points so often that the binary search alone
// was a tenth of a sweep.
int Grid::locate(int axis, double x) const {
  const auto& n = nodes[axis];
  const int cells = int(n.size()) - 1;
  const double t = (x - n.front()) / (n.back() - n.front()) * cells;
  if (!(t > 0)) {
    if (std::isnan(t)) return cells - 1;  // as the binary search: NaN is below no node
    return 0;
  }
  int i = t < cells ? int(t) : cells - 1;
  for (int step = 0; step < 3; ++step) {
    if (n[i] > x) {
      if (i == 0) return 0;
      --i;
    } else if (i + 1 < cells && n[i + 1] <= x) {
      ++i;
    } else {
      return i;
    }
  }
  const auto it = std::upper_bound(n.begin(), n.end(), x);
  return std::clamp(int(it - n.begin()) - 1, 0, cells - 1);
}

Grid make_uniform_grid(int dimension, CellCoord cells, Vec3 origin, Vec3 spacing,
                       const std::string& source) {
  if (dimension == 2) {
    cells[2] = 1;
    origin.z = 0;
    spacing.z = 1;
  }
  std::array<std::vector<double>, 3> nodes;
  for (int axis = 0; axis < 3; ++axis) {
    if (cells[axis] < 1 || cells[axis] > max_cells_per_axis) {
      std::ostringstream msg;
      msg << "the grid has " << cells[axis] << " cells along " << axis_name(axis)
          << "; the rule is 1 to " << max_cells_per_axis << " cells per axis";
      throw InputError(msg.str());
    }
    if (!(spacing[axis] > 0) || !std::isfinite(spacing[axis]) || !std::isfinite(origin[axis]))
      throw InputError(std::string("the grid spacing along ") + axis_name(axis) +
                       " must be finite and positive");
  }
  {
    std::int64_t total = std::int64_t(cells[0]) * cells[1] * cells[2];
    if (total > max_cells)
      throw InputError("the grid would have " + std::to_string(total) + " cells, more than " +
                       std::to_string(max_cells) + "; refusing to allocate it");
  }
  for (int axis = 0; axis < 3; ++axis) {
    nodes[axis].resize(cells[axis] + 1);
    for (int i = 0; i <= cells[axis]; ++i) nodes[axis][i] = origin[axis] + i * spacing[axis];
  }
  Grid grid{dimension, std::move(nodes)};
  check_geometry_range(grid, source);
  return grid;
}

Grid make_grid(int dimension, std::array<std::vector<double>, 3> nodes, const std::string& source) {
  if (dimension != 2 && dimension != 3)
    throw InputError(source + ": dimension " + std::to_string(dimension) + " is neither 2 nor 3");
  if (dimension == 2) nodes[2] = {0.0, 1.0};
  check_size(nodes, source);
  for (int axis = 0; axis < 3; ++axis) check_increasing(nodes[axis], axis, source);
  Grid grid{dimension, std::move(nodes)};
  check_geometry_range(grid, source);
  return grid;
}

}  // namespace vamir
