#pragma once
// Problems in every format vamir reads and writes, chosen by the path's extension: .npy (NumPy
// arrays, io/npy_io.h), .vdb (OpenVDB fog volumes, levelset/vdb_fractions.h), and otherwise the
// VTK files of io/fraction_io.h (recognized by their content).
#include <optional>
#include <string>

#include "vamir/io/fraction_io.h"
#include "vamir/problem.h"
#include "vamir/vec.h"

namespace vamir::inline api {

/// How to read inputs that carry no grid geometry (.npy). Unset: the reader's default (origin 0,
/// spacing 1); other formats carry their own grid and must leave both unset.
struct ReadOptions {
  std::optional<Vec3> spacing;  ///< cell size per axis, world units (2D: z ignored)
  std::optional<Vec3> origin;   ///< world position of the grid's lowest corner (2D: z ignored)
};

/// Reads and validates the fraction file at `path`, by its extension (any letter case).
/// \throw InputError as the format's reader does (one line naming the file, and the cell and the
/// rule where a fraction is wrong); UsageError when a spacing or origin is given for a format
/// that carries its own grid.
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
