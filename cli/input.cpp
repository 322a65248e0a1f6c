#include "input.h"

#include <charconv>
#include <filesystem>
#include <sstream>

#include "vamir/error.h"
#include "vamir/levelset/vdb_fractions.h"
#include "vamir/io/npy_io.h"

namespace vamir::cli {
namespace {

std::vector<double> number_list(const std::string& text, const char* option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double v = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || error != std::errc() || end != item.data() + item.size())
      throw UsageError(std::string(option) + " expects numbers separated by commas; got '" + text +
                       "'");
    values.push_back(v);
  }
  if (values.empty()) throw UsageError(std::string(option) + " expects a number");
  return values;
}

/// One value for every axis, or one per axis.
Vec3 axis_values(const std::vector<double>& values, const char* option, Vec3 fallback) {
  if (values.empty()) return fallback;
  if (values.size() > 3)
    throw UsageError(std::string(option) +
                     " takes 1 value (every axis) or 2 or 3 (one per axis); got " +
                     std::to_string(values.size()));
  if (values.size() == 1) return {values[0], values[0], values[0]};
  return {values[0], values[1], values.size() == 3 ? values[2] : fallback.z};
}

}  // namespace

void add_input_options(CLI::App* command, InputOptions& options) {
  // One comma-separated argument each, so that a positional argument after them stays positional.
  command->add_option_function<std::string>(
      "--spacing",
      [&options](const std::string& text) { options.spacing = number_list(text, "--spacing"); },
      ".npy input: cell size H, or HX,HY[,HZ], world units (default 1)");
  command->add_option_function<std::string>(
      "--origin",
      [&options](const std::string& text) { options.origin = number_list(text, "--origin"); },
      ".npy input: the grid's lowest corner X, or X,Y[,Z] (default 0)");
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool is_npy_path(const std::string& path) { return lower_extension(path) == ".npy"; }

Problem read_problem(const std::string& path, const InputOptions& options) {
  if (is_npy_path(path)) {
    NpyReadOptions npy;
    npy.spacing = axis_values(options.spacing, "--spacing", npy.spacing);
    npy.origin = axis_values(options.origin, "--origin", npy.origin);
    return read_npy_fractions(path, npy);
  }
  if (!options.spacing.empty() || !options.origin.empty())
    throw UsageError("--spacing and --origin apply to .npy inputs only; " + path +
                     " carries its own grid");
  if (lower_extension(path) == ".vdb") return read_vdb_fractions(path);
  return read_fractions(path);
}

void write_problem(const Problem& problem, const std::string& path, const WriteOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext == ".npy" || ext == ".vdb") {
    if (options.format != FractionFormat::automatic)
      throw UsageError(path + ": --format " + std::string(format_name(options.format)) +
                       " writes VTK files; " + ext + " files have one format (use auto)");
    if (ext == ".npy")
      write_npy_fractions(problem, path);
    else
      write_vdb_fractions(problem, path);
    return;
  }
  if (options.format == FractionFormat::automatic && ext != ".vtk" && ext != ".vti" &&
      ext != ".vtr")
    throw UsageError(path + ": cannot tell the fraction file format from the extension '" + ext +
                     "'; use .vtk, .vti, .vtr, .npy or .vdb, or name a format");
  write_fractions(problem, path, options);
}

}  // namespace vamir::cli
