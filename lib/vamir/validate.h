#pragma once
// Validation of a problem's fractions: the rules every reader and generator applies.
//
// Solver output breaks the rules by a little: interFoam's MULES limiter bounds alpha only to
// within its iteration tolerance, and solvers that write each phase on its own round every value
// to their write precision. On the bundled corpus of solver runs (data/corpus) fractions reach
// 9.0e-5 outside [0, 1] (interFoam damBreak 192^2 at t = 0.8 s: alpha.water 1.00009) and
// 4-phase sums are off 1 by up to 1.0e-6 (multiphaseInterFoam, 6 written digits per phase).
// Such fields are accepted within a solver tolerance and repaired: each fraction clipped to
// [0, 1], each cell rescaled to sum 1.
#include <string>

#include "vamir/problem.h"

namespace vamir {

struct ValidationOptions {
  /// How far a fraction may lie outside [0, 1], and a cell's sum from 1, before the problem is
  /// refused. 5e-4 is 5.5 times the largest deviation of the corpus (9.0e-5 above: 1e-4 would
  /// leave 10% to spare, and MULES's bound is not tied to the mesh), yet small enough to refuse
  /// fields that are not volume fractions (percentages, a level set, a corrupt file) and sums off
  /// by 1e-3 of a cell, a mistake rather than rounding. (The OpenFOAM reader cleans a case's
  /// fields within its own 1e-3 first, openfoam/cleanup.h.) Must be in [0, 0.5).
  double solver_tolerance = 5e-4;
};

/// Checks and repairs `problem` in place. Rules: there is one fraction list per cell; material
/// ids are within the names; every fraction is finite and within options.solver_tolerance of
/// [0, 1]; each cell's fractions sum to 1 within options.solver_tolerance; material names are
/// non-empty, valid UTF-8 (utf8.h). Fractions outside
/// [0, 1] are clipped to it, and a cell whose clipped fractions sum to more than 4 machine
/// epsilons from 1 is rescaled to sum 1. Returns what was changed and also adds it to
/// problem.validation, so a problem carries the repairs made since it was read.
/// \throw UsageError when options.solver_tolerance is not in [0, 0.5).
/// \throw InputError naming `source`, the cell (index and i,j,k), its fractions and the rule
/// broken; the problem may then be partly repaired.
ValidationReport validate(Problem& problem, const std::string& source,
                          const ValidationOptions& options = {});

}  // namespace vamir
