#include "vamir/api/problem_files.h"

#include <filesystem>

#include "vamir/error.h"
#include "vamir/io/npy_io.h"
#include "vamir/levelset/vdb_fractions.h"
#include "vamir/openfoam/case_layout.h"
#include "vamir/openfoam/case_reader.h"

namespace vamir::inline api {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

namespace {

ProblemRead read_case_directory(const std::string& path, const ReadOptions& options) {
  CaseReadOptions read;
  read.time = options.time.value_or(read.time);
  read.field_selection = CaseFields::every;
  CaseRead c = read_case(path, read);
  return {std::move(c.problem), c.time, c.processors, c.cleanup};
}

Problem read_file(const std::string& path, const ReadOptions& options) {
  const std::string ext = lower_extension(path);
  if (options.time)
    throw UsageError("--time (a time to read) applies to OpenFOAM case directories only; " + path +
                     " is a file");
  if (ext == ".npy") {
    NpyReadOptions npy;
    npy.spacing = options.spacing.value_or(npy.spacing);
    npy.origin = options.origin.value_or(npy.origin);
    npy.memory = options.memory;
    return read_npy_fractions(path, npy);
  }
  if (options.spacing || options.origin)
    throw UsageError("--spacing and --origin (a spacing or origin to read with) apply to .npy "
                     "inputs only; " + path + " carries its own grid");
  if (ext == ".vdb") return levelset::read_vdb_fractions(path, options.memory);
  return read_fractions(path, options.memory);
}

}  // namespace

ProblemRead read_problem_with_report(const std::string& path, const ReadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) return {read_file(path, options), "", 0, {}};
  if (options.spacing || options.origin)
    throw UsageError("--spacing and --origin apply to .npy inputs only; " + path +
                     " is a case directory, whose mesh carries its grid");
  if (!is_case_directory(path))
    throw InputError(path +
                     ": a directory that is not an OpenFOAM case (no constant/polyMesh/"
                     "faces, nor processor0/constant/polyMesh/faces)");
  return read_case_directory(path, options);
}

std::vector<std::string> input_times(const std::string& path, const std::string& spec) {
  if (spec == "all") {
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec) || !is_case_directory(path))
      throw UsageError("--time all applies to OpenFOAM case directories only; " + path +
                       " is not one");
    std::vector<std::string> times = case_times(path);
    if (times.empty()) throw InputError(path + ": the case has no time directories");
    return times;
  }
  std::vector<std::string> times;
  std::size_t start = 0;
  for (std::size_t comma = spec.find(',');; comma = spec.find(',', start)) {
    times.push_back(spec.substr(start, comma == std::string::npos ? comma : comma - start));
    if (times.back().empty()) throw UsageError("--time " + spec + ": an empty time in the list");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return times;
}

Problem read_problem(const std::string& path, const ReadOptions& options) {
  return read_problem_with_report(path, options).problem;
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
