#pragma once
// The problem: a grid, named materials, and every cell's fractions (docs/ARCHITECTURE.md, "The problem").
#include <string>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/grid.h"

namespace vamir {

/// An extra cell-centered scalar array carried along from the input (temperature, pressure, ...).
struct CellField {
  std::string name;
  std::vector<double> values;  ///< one per cell, in cell-index order
};

/// What validation (validate.h) changed in a problem's fractions to bring solver output within
/// the rules. Cells are counted once each whatever the number of materials.
struct ValidationReport {
  CellIndex clipped_cells = 0;       ///< cells with a fraction outside [0, 1], set to the bound
  CellIndex renormalized_cells = 0;  ///< cells whose clipped fractions were rescaled to sum 1
  CellIndex changed_cells = 0;       ///< cells with any fraction changed
  double max_outside = 0;            ///< largest distance of a given fraction outside [0, 1]
  double max_sum_deviation = 0;      ///< largest |sum - 1| of a cell's given fractions
  double max_change = 0;             ///< largest |repaired - given| of any fraction

  /// Adds the counts and takes the maxima of `other` (a later validation of the same problem).
  ValidationReport& operator+=(const ValidationReport& other);
};

struct Problem {
  Grid grid;
  std::vector<std::string> materials;  ///< material names; MaterialId indexes this
  Fractions fractions;
  std::vector<CellField> fields;
  /// Every repair validate() made to `fractions` (all zero for fractions that kept the rules).
  ValidationReport validation;

  int material_count() const { return int(materials.size()); }
};

/// Summary figures of a problem (what `vamir info` prints).
struct ProblemSummary {
  std::vector<double> material_volumes;  ///< world units (area in 2D)
  CellIndex mixed_cells = 0;
  CellIndex pure_cells = 0;
  int max_materials_per_cell = 0;
};

ProblemSummary summarize(const Problem& problem);

}  // namespace vamir
