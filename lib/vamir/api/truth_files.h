#pragma once
// The truth a reconstruction is measured against, named as the command line names it: closed
// surface files (those generate mesh read) or an analytic case's model.
#include <string>
#include <vector>

#include "vamir/budget.h"
#include "vamir/problem.h"
#include "vamir/truth/truth_surface.h"

namespace vamir::inline api {

/// The truth for `problem` from `specs`, each one of:
/// - `case:NAME`: the model of the generated case NAME (truth/case_truth.h), alone;
///   `case:voronoi:SEED` for sites drawn with generate's --seed SEED (default 1);
/// - `MATERIAL=FILE`: a closed surface (OBJ, OFF, STL, PLY, VTK polydata) bounding the solid of
///   MATERIAL (a name or an id of the problem's);
/// - `FILE`: the same, for the material named after the file's stem (as generate mesh names it).
/// Surfaces bound solids in one background (the one material no spec names when there is exactly
/// one, else the material named `background`), later ones winning where they nest, as generate
/// mesh makes them (cases::surface_partition).
/// \throw UsageError when `specs` is empty, mixes a case with files, names an unknown material
///        (listing the known ones) or one twice, or no background can be told, or a case's SEED
///        is not an unsigned 64-bit integer; as case_truth.
/// \throw InputError when a file cannot be read or its declared sizes exceed `memory`
///        (meshio::read_region), or as surface_partition (open, misoriented or crossing surfaces).
TruthSurface read_truth(const Problem& problem, const std::vector<std::string>& specs,
                        const MemoryLimit& memory = {});

}  // namespace vamir::inline api
