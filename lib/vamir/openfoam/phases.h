#pragma once
// The phases of a volume-of-fluid case and their alpha fields.
//
// interFoam (two phases) names them in constant/transportProperties, `phases (water air);`, and
// writes alpha.<first phase> only: the second is 1 - alpha. OpenFOAM.org's VoF solvers name them
// in constant/phaseProperties the same way. multiphaseInterFoam lists a dictionary per phase,
// `phases ( water { ... } oil { ... } ... );`, and writes alpha.<phase> for every one.
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/openfoam/cleanup.h"

namespace vamir::inline openfoam {

/// The phase names of the case, in the order of its `phases` entry, from
/// constant/transportProperties or, when that has none, constant/phaseProperties.
/// \throw InputError naming the files when neither has a `phases` list of at least two phases, or
/// a file is malformed or names a phase twice.
std::vector<std::string> phase_names(const std::string& case_dir);

/// The alpha.<phase> fields of `time_dir` for a mesh of `cells` cells, as read (not yet cleaned);
/// at most one phase may lack its file and is then derived as 1 - the sum of the others (the
/// second phase of interFoam). Each source names its file, or the derivation.
/// \throw InputError naming `time_dir` when more than one alpha file is missing, or as
/// read_cell_values (fields.h) for a bad file.
PhaseFractions read_phase_fractions(const std::string& time_dir,
                                    const std::vector<std::string>& phases, std::int64_t cells);

}  // namespace vamir::openfoam
