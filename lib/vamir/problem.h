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

struct Problem {
  Grid grid;
  std::vector<std::string> materials;  ///< material names; MaterialId indexes this
  Fractions fractions;
  std::vector<CellField> fields;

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
