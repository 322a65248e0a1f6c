#pragma once
// Fraction files of every format the commands accept, chosen by the path's extension: .npy
// (NumPy arrays, npy_io.h), .vdb (OpenVDB fog volumes, vdb_fractions.h), and otherwise the VTK
// files of fraction_io.h (recognized by their content).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "vamir/io/fraction_io.h"
#include "vamir/problem.h"

namespace vamir::cli {

/// Options of inputs that carry no grid geometry (.npy). Empty: the reader's default.
struct InputOptions {
  std::vector<double> spacing;  ///< 1 value for every axis, or one per axis (2 or 3)
  std::vector<double> origin;   ///< 1 value for every axis, or one per axis (2 or 3)
};

/// Adds --spacing and --origin to `command`.
void add_input_options(CLI::App* command, InputOptions& options);

/// Reads and validates the fraction file at `path`, by its extension (any letter case).
/// \throw InputError as the format's reader does; UsageError when --spacing or --origin are
/// given for a file other than .npy, or hold a number of values other than 1, 2 or 3.
Problem read_problem(const std::string& path, const InputOptions& options = {});

/// Writes `problem` to `path` by its extension: .npy and .vdb by their writers (options.format
/// must then be automatic), anything else by write_fractions.
/// \throw UsageError or InputError as the format's writer does.
void write_problem(const Problem& problem, const std::string& path,
                   const WriteOptions& options = {});

/// The extension of `path`'s file name with its dot, in lower case ("" when there is none).
std::string lower_extension(const std::string& path);

/// True when `path` names a .npy file (which holds no grid geometry).
bool is_npy_path(const std::string& path);

}  // namespace vamir::cli
