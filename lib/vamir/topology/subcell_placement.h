#pragma once
// The initial labeling of the discretized boundary method (paper section 3.3): where, inside
// each discrete cell, its subcell counts go before the quenched Potts model improves them.
#include "vamir/problem.h"
#include "vamir/topology/seed.h"

namespace vamir::inline topology {

/// Labels the subcells of every discrete cell of `seed` with its subcell_counts (see
/// discrete_boundary.h), placed by a smooth field per material:
/// 1. start from the trilinear (bilinear in 2D) interpolation of the cell-centred fractions of
///    the cell and its neighbours (clamped at the domain boundary) at the subcell centres;
/// 2. smooth it: 4 D Jacobi steps in which each subcell value becomes the mean of its face
///    neighbours' (across cell faces too, where pure and marching cells give the indicator of
///    their fixed labels and discrete cells their own fields), each step followed by shifting
///    every cell's field so its mean is the material's share of the cell. The field is then
///    close to the smoothest one with the cell's volumes, so a feature split between two cells
///    is drawn toward their common face rather than centred in each;
/// 3. divide each value by the largest value within 3 subcells along the axes, so the crest of a
///    thin feature scores 1 all along even where its height dips between cells;
/// 4. give each subcell to a material greedily by decreasing score, each material taking its
///    count (ties: lower subcell index, then lower material id).
/// Deterministic and parallel over cells (Jacobi steps read only the previous step).
/// \pre the seed's subcell_offset is allocated for the discrete cells; pure and marching cells
/// are final.
void place_discrete_subcells(const Problem& problem, Seed& seed);

}  // namespace vamir::topology
