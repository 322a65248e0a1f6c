#pragma once
// The cell values of OpenFOAM field files (volScalarField, volVectorField): the `internalField`
// entry, `uniform <value>` or `nonuniform List<scalar|vector> <list>` (OpenFOAM User Guide,
// "Data file format"), ascii or binary, plain or .gz. Boundary values are not read.
#include <cstdint>
#include <string>
#include <vector>

namespace vamir::inline openfoam {

struct CellValues {
  std::string path;            ///< the file read (with .gz when compressed), for messages
  int components = 1;          ///< 1 for a volScalarField, 3 for a volVectorField
  std::vector<double> values;  ///< cells x components, the components of a cell together
};

/// The internalField of the volScalarField or volVectorField file `path` (or `path.gz`), which
/// must have `cells` values. \throw InputError, one line naming the file, when it is missing or
/// malformed, of another class, has no internalField, or has a different number of values.
CellValues read_cell_values(const std::string& path, std::int64_t cells);

/// The names of the cell fields that `name` asks for in `time_dir`: `name` itself for a scalar
/// field file or for `<vector>_x`, `_y`, `_z` (a component of the volVectorField `<vector>`);
/// the three component names when `name` is a volVectorField file.
/// \throw InputError naming the directory when no such file or component exists.
std::vector<std::string> expand_field_name(const std::string& time_dir, const std::string& name);

/// The volScalarField and volVectorField files of `time_dir` (names without .gz, sorted), other
/// than `skipped` (the phases' alpha files); files of other classes (surfaceScalarField phi, ...)
/// and unreadable headers are passed over, since only the fields asked for by name must read.
std::vector<std::string> cell_field_files(const std::string& time_dir,
                                          const std::vector<std::string>& skipped);

/// The values of one cell field named as expand_field_name returns them, read in `time_dir`.
/// \throw InputError as read_cell_values.
std::vector<double> read_cell_field(const std::string& time_dir, const std::string& name,
                                    std::int64_t cells);

}  // namespace vamir::openfoam
