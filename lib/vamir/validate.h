#pragma once
// Validation of a problem's fractions: the rules every reader and generator applies.
#include <string>

#include "vamir/problem.h"

namespace vamir {

struct ValidationReport {
  CellIndex renormalized_cells = 0;  ///< cells whose small rounding deviation was corrected
  double max_sum_deviation = 0;      ///< largest |sum - 1| seen before renormalizing
};

/// Checks and repairs `problem` in place. Rules (tolerances in limits.h): there is one fraction
/// list per cell; material ids are within the names; every fraction is finite and not below
/// -negative_tolerance; each cell's fractions sum to 1 within sum_tolerance. Small negative values
/// are set to 0, and cells whose sums deviate (by at most sum_tolerance) are renormalized and counted.
/// \throw InputError naming `source`, the cell (index and i,j,k), its fractions and the rule broken.
ValidationReport validate(Problem& problem, const std::string& source);

}  // namespace vamir
