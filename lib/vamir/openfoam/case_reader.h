#pragma once
// OpenFOAM case directories as vamir problems: the volume fractions that
// interFoam (alpha.<phase> of the first phase; the second is 1 - alpha) or multiphaseInterFoam
// (alpha.<phase> of every phase) wrote at one time, on a mesh that is a rectilinear lattice
// (lattice.h), reconstructed or decomposed (processor0/, processor1/, ...), ascii or binary,
// plain or gzip-compressed, as one Problem.
//
// The materials are the phases, named and ordered as the case's `phases` list (phases.h); the
// grid is the mesh's lattice in world units, 2D for a one-cell-thick case with empty front and
// back patches; extra cell fields (p_rgh, T, the components U_x, U_y, U_z of U) come along on
// request. The fractions are cleaned (cleanup.h) and the problem validated (vamir::validate).
#include <string>
#include <vector>

#include "vamir/openfoam/case_layout.h"
#include "vamir/openfoam/cleanup.h"
#include "vamir/openfoam/lattice.h"
#include "vamir/problem.h"

namespace vamir::inline openfoam {

/// Which cell fields besides the phases a case read carries.
enum class CaseFields {
  listed,  ///< CaseReadOptions::fields only
  every,   ///< every volScalarField and volVectorField of the time (as components), then `fields`
};

struct CaseReadOptions {
  /// A time directory's name (or value: "0.10" finds 0.1), or "latest".
  std::string time = "latest";
  /// Cell fields to carry: volScalarField names (p_rgh, T), volVectorField components
  /// (U_x, U_y, U_z), or a volVectorField's name for its three components.
  std::vector<std::string> fields;
  /// Whether the time's other fields come along too (as the VTK readers keep every array).
  CaseFields field_selection = CaseFields::listed;
  /// How far fractions may be outside [0, 1], and sums off 1, before they are refused.
  double solver_tolerance = CleanupOptions{}.solver_tolerance;
  /// Which copy of a case that has both (reconstructed and decomposed) to read.
  CaseLayout layout = CaseLayout::automatic;
  /// How close the mesh's coordinates must be to be one node of the grid.
  LatticeOptions lattice;
};

struct CaseRead {
  Problem problem;
  CleanupReport cleanup;  ///< what was clipped and renormalised (cells of every processor)
  std::string time;       ///< the time directory read
  CaseLayout layout = CaseLayout::reconstructed;  ///< reconstructed or decomposed
  int processors = 0;  ///< the processor directories read (0 for a reconstructed case)
};

/// Reads the case at `case_dir` at options.time.
/// \throw UsageError when options.solver_tolerance or options.lattice is out of range, or a
/// field is asked for twice.
/// \throw InputError, one line naming the file (or the case), when the case or a file is
/// missing, malformed or truncated, sizes exceed limits.h, labels are out of range, the mesh is
/// not a rectilinear lattice (naming the first cell that is not), a fraction is beyond the solver
/// tolerance (naming the cell), or an asked-for field does not exist.
CaseRead read_case(const std::string& case_dir, const CaseReadOptions& options = {});

}  // namespace vamir::openfoam
