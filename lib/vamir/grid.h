#pragma once
// The rectilinear grid of cells the fractions live on (2D or 3D, per-axis node coordinates).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/vec.h"

namespace vamir {

using CellIndex = std::int64_t;
using CellCoord = std::array<int, 3>;

/// An axis-aligned box in world units.
struct Box {
  Vec3 lo, hi;
};

/// A rectilinear grid: cell (i, j, k) spans [nodes[0][i], nodes[0][i+1]] x ... in world units.
/// In 2D the grid has one layer of cells in z with nodes[2] = {0, 1}, so a cell's "volume" is its
/// area. Cells are numbered i + nx * (j + ny * k).
/// \pre every axis has at least 2 strictly increasing, finite node coordinates (see make_grid).
struct Grid {
  int dimension = 3;
  std::array<std::vector<double>, 3> nodes;

  CellCoord cells() const {
    return {int(nodes[0].size()) - 1, int(nodes[1].size()) - 1, int(nodes[2].size()) - 1};
  }
  CellIndex cell_count() const {
    const CellCoord n = cells();
    return CellIndex(n[0]) * n[1] * n[2];
  }
  CellIndex index(const CellCoord& c) const {
    const CellCoord n = cells();
    return c[0] + CellIndex(n[0]) * (c[1] + CellIndex(n[1]) * c[2]);
  }
  CellCoord coord(CellIndex c) const {
    const CellCoord n = cells();
    return {int(c % n[0]), int((c / n[0]) % n[1]), int(c / (CellIndex(n[0]) * n[1]))};
  }
  double width(int axis, int i) const { return nodes[axis][i + 1] - nodes[axis][i]; }
  double cell_volume(const CellCoord& c) const { return width(0, c[0]) * width(1, c[1]) * width(2, c[2]); }
  double cell_volume(CellIndex c) const { return cell_volume(coord(c)); }
  Box cell_box(const CellCoord& c) const {
    return {{nodes[0][c[0]], nodes[1][c[1]], nodes[2][c[2]]},
            {nodes[0][c[0] + 1], nodes[1][c[1] + 1], nodes[2][c[2] + 1]}};
  }
  Box bounds() const {
    return {{nodes[0].front(), nodes[1].front(), nodes[2].front()},
            {nodes[0].back(), nodes[1].back(), nodes[2].back()}};
  }
  double domain_volume() const;
  /// True when every axis has constant spacing (to 1e-12 relative).
  bool is_uniform() const;
  /// The index along `axis` of the cell whose closed span holds x, clamped to [0, n-1].
  int locate(int axis, double x) const;
};

/// A uniform grid of `cells` cells of size `spacing` from `origin` (in 2D pass cells[2] = 1; the
/// z spacing and origin are then ignored). \throw InputError on absurd sizes (see limits.h) or
/// geometry outside the range of check_geometry_range, naming `source`.
Grid make_uniform_grid(int dimension, CellCoord cells, Vec3 origin, Vec3 spacing,
                       const std::string& source = "the grid");

/// A rectilinear grid from node coordinates; in 2D `nodes[2]` is ignored and set to {0, 1}.
/// \throw InputError naming the axis and position when coordinates are not finite and strictly
/// increasing, the size is absurd, or the geometry is outside the range of check_geometry_range.
/// `source` names the file (or case) for the message.
Grid make_grid(int dimension, std::array<std::vector<double>, 3> nodes, const std::string& source);

/// Checks the grid's geometry against the range of limits.h (min_spacing, max_coordinate,
/// min_relative_spacing) on its dim axes: coordinates within +-1e150, cell widths at least 1e-200
/// and 1e-10 of the axis's largest coordinate magnitude.
/// \throw InputError naming `source`, the axis, the cell and its coordinates.
void check_geometry_range(const Grid& grid, const std::string& source);

}  // namespace vamir
