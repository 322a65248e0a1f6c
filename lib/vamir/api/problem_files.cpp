#include "vamir/api/problem_files.h"

#include <filesystem>

#include "vamir/error.h"
#include "vamir/io/npy_io.h"
#include "vamir/levelset/vdb_fractions.h"

namespace vamir::inline api {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Problem read_problem(const std::string& path, const ReadOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext == ".npy") {
    NpyReadOptions npy;
    npy.spacing = options.spacing.value_or(npy.spacing);
    npy.origin = options.origin.value_or(npy.origin);
    return read_npy_fractions(path, npy);
  }
  if (options.spacing || options.origin)
    throw UsageError("--spacing and --origin (a spacing or origin to read with) apply to .npy "
                     "inputs only; " + path + " carries its own grid");
  if (ext == ".vdb") return levelset::read_vdb_fractions(path);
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
      levelset::write_vdb_fractions(problem, path);
    return;
  }
  if (options.format == FractionFormat::automatic && ext != ".vtk" && ext != ".vti" &&
      ext != ".vtr")
    throw UsageError(path + ": cannot tell the fraction file format from the extension '" + ext +
                     "'; use .vtk, .vti, .vtr, .npy or .vdb, or name a format");
  write_fractions(problem, path, options);
}

}  // namespace vamir::api
