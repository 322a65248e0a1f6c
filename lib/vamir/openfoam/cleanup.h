#pragma once
// Volume fractions as solvers write them, made into vamir's fractions: in [0, 1], summing to 1.
//
// interFoam's MULES limiter keeps alpha bounded only to within its iteration tolerance: damBreak
// writes alpha down to about -7e-5 and up to 1 + 7e-5, and multiphaseInterFoam's phase sums are
// off by about 1e-8; ascii output rounds every value to writePrecision (6) digits on top. Such
// values are accepted within a solver tolerance, clipped to [0, 1], and each cell renormalised
// to sum 1, with a report of what changed; values beyond the tolerance are refused.
#include <string>
#include <vector>

#include "vamir/grid.h"

namespace vamir::inline openfoam {

struct CleanupOptions {
  /// How far a fraction may lie outside [0, 1], and a cell's sum from 1, before the field is
  /// refused. 1e-3 is over ten times the overshoot interFoam leaves (7e-5 above), yet small enough
  /// to refuse fields that are not volume fractions (percentages, a level set, a corrupt file)
  /// and sums off by a visible part of a cell. Must be in [0, 0.5).
  double solver_tolerance = 1e-3;
};

/// The fractions of every phase in the cells of one mesh, as read.
struct PhaseFractions {
  std::vector<std::string> names;    ///< one per phase, e.g. alpha.water
  std::vector<std::string> sources;  ///< one per phase: the file (or derivation) for messages
  std::string sum_source;            ///< where the cells' sums are reported (the time directory)
  std::vector<std::vector<double>> values;  ///< values[phase][cell]
};

/// What cleaning changed. Cells are counted once each whatever the number of phases.
struct CleanupReport {
  CellIndex cells = 0;               ///< cells examined
  CellIndex clipped_cells = 0;       ///< cells with a fraction outside [0, 1], set to the bound
  CellIndex renormalized_cells = 0;  ///< cells whose clipped fractions' sum was rescaled to 1
  CellIndex changed_cells = 0;       ///< cells with any fraction changed
  double max_outside = 0;            ///< largest distance of a read fraction outside [0, 1]
  double max_sum_deviation = 0;      ///< largest |sum - 1| of a cell's read fractions
  double max_change = 0;             ///< largest |cleaned - read| of any fraction

  /// Adds the counts and takes the maxima of `other` (the report of another processor's cells).
  CleanupReport& operator+=(const CleanupReport& other);
};

/// Clips every fraction to [0, 1] and rescales each cell's fractions to sum 1, in place; a cell
/// is rescaled when its clipped sum is more than 4 machine epsilons from 1 (as vamir::validate).
/// \pre every phase has the same number of cells, and names and sources one entry per phase.
/// \throw UsageError when options.solver_tolerance is not in [0, 0.5).
/// \throw InputError, one line naming the phase's source, the cell and the rule, at the first
/// fraction further than the tolerance outside [0, 1]; or naming sum_source and the cell when a
/// cell's read fractions sum to further than the tolerance from 1.
CleanupReport clean_fractions(PhaseFractions& fractions, const CleanupOptions& options = {});

}  // namespace vamir::openfoam
