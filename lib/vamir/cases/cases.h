#pragma once
// The paper's analytic cases (section 6) as generators of exact volume fractions.
//
// Every case is defined by a model geometry with a closed-form (or exactly integrable) cell
// measure, so the fractions are those of the model to floating-point accuracy; case_description
// and the notes in cases.cpp state each case's accuracy. The domain is the unit square (2D) or
// the unit cube (3D) unless a case states otherwise.
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/problem.h"

namespace vamir::inline cases {

struct CaseOptions {
  int resolution = 0;             ///< cells per axis; 0: the case's default (heightfield: x and y)
  int materials = 0;              ///< voronoi: number of regions K; 0: the default 8
  std::uint64_t random_seed = 1;  ///< voronoi: seed of the sites (the other cases ignore it)
};

/// The known case names, in a fixed order (for --help and error messages).
std::vector<std::string> case_names();

/// One line describing the case: its model, its materials and its default resolution.
/// \throw UsageError on an unknown name, listing the known ones.
std::string case_description(const std::string& name);

/// Generates the named case. The result has named materials and passes validate().
/// Resolution: N cells per axis for the square and cubic cases; heightfield has N x N x 10 cells
/// (default 258, the paper's bathymetry grid). `materials` is only meaningful for voronoi (K in
/// [1, max_materials]); the other cases accept 0 or their own fixed count.
/// \throw UsageError on an unknown name (listing the known ones), a negative or too large
///        resolution (checked against limits.h before anything is allocated), or a bad
///        material count.
/// \throw InputError when the letter-a case cannot read its font.
Problem generate_case(const std::string& name, const CaseOptions& options = {});

}  // namespace vamir::cases
