#pragma once
// Shared by the case generators (cases_*.cpp): unit grids, the parallel assembly of fractions,
// and one generator per case. The public entry point is cases.h.
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/function_ref.h"
#include "vamir/grid.h"
#include "vamir/problem.h"

namespace vamir::inline cases::generators {

/// Fractions below this are rounding noise of exact volumes (of cells the model only grazes) and
/// are dropped; the cell is then renormalized.
inline constexpr double fraction_noise = 1e-13;

/// The `cells` + 1 nodes i / cells of [0, 1] (both ends exact).
std::vector<double> unit_nodes(int cells);

/// The unit square (dimension 2) or cube (3) with `cells` cells per axis.
Grid unit_grid(int dimension, int cells, const std::string& source);

/// Writes the fractions of one cell into `out` (empty on entry), in any order; the materials must
/// be distinct, and their fractions sum to 1 up to rounding.
using CellFractions = FunctionRef<void(const CellCoord&, std::vector<MaterialFraction>&)>;

/// Calls `cell_fractions` for every cell, in parallel over rows of cells (the result does not
/// depend on the thread count), clamps each fraction to [0, 1], drops those below fraction_noise
/// and renormalizes the cell. Material ids are in [0, materials).
Fractions collect_fractions(const Grid& grid, int materials, CellFractions cell_fractions);

// One generator per case, at a resolution already checked against the limits.
Problem sphere_box_case(int resolution);
Problem spheres_case(int resolution);
Problem bubble_case(int resolution);
Problem letter_a_case(int resolution);
Problem junction_case(int resolution);
Problem heightfield_case(int resolution);
Problem swirler_case(int resolution);
Problem voronoi_case(int resolution, int sites, std::uint64_t seed);

}  // namespace vamir::cases::generators
