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

#include "vamir/budget.h"
#include "vamir/problem.h"

namespace vamir::inline cases {

struct CaseOptions {
  int resolution = 0;             ///< cells per axis; 0: the case's default (heightfield: x and y)
  int materials = 0;              ///< voronoi: number of regions K; 0: the default 8
  std::uint64_t random_seed = 1;  ///< voronoi: seed of the sites (the other cases ignore it)
  /// The memory limit: the case's cells x case_bytes_per_cell are charged before generating.
  MemoryLimit memory{};
};

/// Largest K of voronoi. A cell holds part of every site within reach of it, and each part is the
/// cell clipped by the other candidates, so a cell costs candidates^2 clips: on a coarse grid every
/// site is a candidate and the cost grows as K^2 per cell (K = 4096 at 2^3 cells: 12.5 s, 8192:
/// 52.6 s). At 1024 the coarsest grid takes under a second.
inline constexpr int max_voronoi_sites = 1024;

/// What generating holds per cell at its peak: the per-cell lists the generators collect, the
/// problem's offsets and entries, the writer's share (measured: spheres 128^3, 2.1M cells, peaks
/// near 300 MB).
inline constexpr std::int64_t case_bytes_per_cell = 160;

/// The known case names, in a fixed order (for --help and error messages).
std::vector<std::string> case_names();

/// One line describing the case: its model, its materials and its default resolution.
/// \throw UsageError on an unknown name, listing the known ones.
std::string case_description(const std::string& name);

/// Generates the named case. The result has named materials and passes validate().
/// Resolution: N cells per axis for the square and cubic cases; heightfield has N x N x 10 cells
/// (default 258, the paper's bathymetry grid). `materials` is only meaningful for voronoi (K in
/// [1, max_voronoi_sites]); the other cases accept 0 or their own fixed count.
/// \throw UsageError on an unknown name (listing the known ones), a negative or too large
///        resolution (checked against limits.h before anything is allocated), or a bad
///        material count.
/// \throw InputError when the letter-a case cannot read its font, or when its cells x
/// case_bytes_per_cell exceed options.memory (budget.h), naming the estimate and the limit.
Problem generate_case(const std::string& name, const CaseOptions& options = {});

}  // namespace vamir::cases
