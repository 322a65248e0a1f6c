#pragma once
// Problems in every format vamir reads and writes: an OpenFOAM case directory (openfoam/
// case_reader.h), and files chosen by the path's extension: .npy (NumPy arrays, io/npy_io.h),
// .vdb (OpenVDB fog volumes, levelset/vdb_fractions.h), and otherwise the VTK files of
// io/fraction_io.h (recognized by their content).
#include <optional>
#include <string>
#include <vector>

#include "vamir/io/fraction_io.h"
#include "vamir/openfoam/cleanup.h"
#include "vamir/problem.h"
#include "vamir/vec.h"

namespace vamir::inline api {

/// How to read an input. Each option applies to some inputs only; unset means the reader's
/// default, and setting one for an input it does not apply to is a usage error.
struct ReadOptions {
  /// .npy: cell size per axis, world units (2D: z ignored). Unset: 1.
  std::optional<Vec3> spacing;
  /// .npy: world position of the grid's lowest corner (2D: z ignored). Unset: 0.
  std::optional<Vec3> origin;
  /// OpenFOAM case directories: the time directory to read, by name or value ("0.10" finds 0.1),
  /// or "latest". Unset: the latest time.
  std::optional<std::string> time{};
  /// Every file reader: the memory limit and the run's cost per cell after reading (budget.h),
  /// checked against the sizes the file declares before they are allocated. Default: the
  /// default_memory_limit() and nothing after reading.
  MemoryLimit memory{};
};

/// A problem with what reading it involved beyond the file's own values.
struct ProblemRead {
  Problem problem;
  /// OpenFOAM case directories: the time directory read ("" for files).
  std::string time;
  /// OpenFOAM case directories: the processor directories read (0 for a reconstructed case).
  int processors = 0;
  /// OpenFOAM case directories: the cells whose solver-written fractions were clipped to [0, 1]
  /// and renormalised within the solver tolerance (openfoam/cleanup.h); unset for files.
  std::optional<CleanupReport> cleanup;
};

/// Reads and validates the problem at `path`: an OpenFOAM case directory (see
/// openfoam::is_case_directory) with the phases' fractions and every volScalarField and
/// volVectorField (as components _x, _y, _z) of the chosen time as cell fields; else a file by
/// its extension (any letter case).
/// \throw InputError as the format's reader does (one line naming the file, and the cell and the
/// rule where a fraction is wrong, or naming the estimate and the limit where the declared sizes
/// exceed options.memory); UsageError when an option is given for an input it does not apply to.
ProblemRead read_problem_with_report(const std::string& path, const ReadOptions& options = {});

/// The times a time specification names for the input at `path`: "all" for every time directory
/// of an OpenFOAM case (ordered by value), or times separated by commas ("0.1,0.2"), each read
/// later as ReadOptions::time; a single time is a list of one.
/// \throw UsageError when the list has an empty item, or "all" names a file; InputError as
/// openfoam::case_times when the case has no time directories.
std::vector<std::string> input_times(const std::string& path, const std::string& spec);

/// read_problem_with_report(path, options).problem.
Problem read_problem(const std::string& path, const ReadOptions& options = {});

/// Writes `problem` to `path` by its extension, atomically: .npy and .vdb by their writers
/// (options.format must then be automatic), .vtk, .vti and .vtr by write_fractions.
/// \throw UsageError on an extension or format that cannot be written; InputError as the
/// format's writer does.
void write_problem(const Problem& problem, const std::string& path,
                   const WriteOptions& options = {});

/// The extension of `path`'s file name with its dot, in lower case ("" when there is none).
std::string lower_extension(const std::string& path);

}  // namespace vamir::api
