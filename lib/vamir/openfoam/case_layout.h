#pragma once
// Where an OpenFOAM case keeps its mesh and its times (OpenFOAM User Guide, "File structure of
// OpenFOAM cases"; "Running applications in parallel"): constant/polyMesh and one directory per
// written time, named by the time (0, 0.025, 0.05); a decomposed case keeps the same layout in
// processor0/, processor1/, ... (one per subdomain), each with its own part of the mesh.
#include <string>
#include <vector>

namespace vamir::inline openfoam {

/// Which copy of the case to read.
enum class CaseLayout {
  automatic,      ///< the root for a time it holds with its mesh, else the processor directories
  reconstructed,  ///< the root's constant/polyMesh and time directories
  decomposed,     ///< processor0 ... processorN-1
};

/// True when `path` holds constant/polyMesh/faces or processor0/constant/polyMesh/faces (either
/// possibly .gz).
bool is_case_directory(const std::string& path);

/// processor0 ... processorN-1 under `case_dir`, consecutive from 0 (empty when there is none).
std::vector<std::string> processor_directories(const std::string& case_dir);

/// The names of the time directories of `case_dir` in the given layout, ordered by their value
/// (automatic: those of the root, when it has a mesh, and of processor0 together, once each).
/// A time directory is a directory whose whole name is a number.
std::vector<std::string> case_times(const std::string& case_dir,
                                    CaseLayout layout = CaseLayout::automatic);

/// A time directory and the copy of the case that holds it.
struct ChosenTime {
  std::string name;                               ///< the directory's name, e.g. 0.025
  CaseLayout layout = CaseLayout::reconstructed;  ///< reconstructed or decomposed, never automatic
};

/// The time directory `time` names among case_times(case_dir, layout): "latest" for the last,
/// else the directory of that name, else the one of that value ("0.10" finds 0.1). In the
/// automatic layout it is read from the root when the root (with its mesh) holds it, else from
/// the processor directories.
/// \throw InputError naming the case when it is not a case directory, has no time directories
/// in the layout, or none matches `time` (the message lists the times there are).
ChosenTime choose_time(const std::string& case_dir, const std::string& time, CaseLayout layout);

}  // namespace vamir::openfoam
