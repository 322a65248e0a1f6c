#include "series.h"

#include <filesystem>
#include <iostream>
#include <ostream>
#include <utility>
#include <vector>

#include "interrupt.h"
#include "vamir/error.h"

namespace vamir::cli {
namespace {

constexpr std::string_view placeholder = "{time}";

std::string with_time(std::string pattern, const std::string& time) {
  for (std::size_t at = pattern.find(placeholder); at != std::string::npos;
       at = pattern.find(placeholder, at + time.size()))
    pattern.replace(at, placeholder.size(), time);
  return pattern;
}

void check_pattern(const char* option, const std::string& pattern) {
  if (!pattern.empty() && pattern.find(placeholder) == std::string::npos)
    throw UsageError(std::string(option) + " " + pattern +
                     ": a series of times needs {time} in the file name (e.g. out_{time}.vtp)");
}

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text)
    out += c == '&' ? "&amp;" : c == '"' ? "&quot;" : c == '<' ? "&lt;" : std::string(1, c);
  return out;
}

/// ParaView's collection format (VTKFile type="Collection"): one DataSet per time, the file
/// relative to the collection.
void write_collection(const std::string& path,
                      const std::vector<std::pair<std::string, std::string>>& steps,
                      OutputTransaction& outputs) {
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  outputs.write(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
        << "  <Collection>\n";
    for (const auto& [time, file] : steps)
      out << "    <DataSet timestep=\"" << escape(time) << "\" part=\"0\" file=\""
          << escape(std::filesystem::path(file)
                        .lexically_relative(base.empty() ? "." : base)
                        .generic_string())
          << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace

std::string collection_path(const std::string& output_pattern) {
  std::filesystem::path path(output_pattern);
  std::string stem = path.stem().string();
  const std::size_t at = stem.find(placeholder);
  if (at != std::string::npos) {
    std::size_t from = at;
    if (from > 0 && (stem[from - 1] == '_' || stem[from - 1] == '-' || stem[from - 1] == '.'))
      --from;
    stem.erase(from, at + placeholder.size() - from);
  }
  if (stem.empty()) stem = "series";
  return (path.parent_path() / (stem + ".pvd")).string();
}

void run_series(
    const std::vector<std::string>& inputs, const ReadOptions& options, const SeriesStep& patterns,
    FunctionRef<std::string(const SeriesInput&, const SeriesStep&, OutputTransaction&)> step) {
  check_pattern("-o", patterns.output);
  check_pattern("--report", patterns.report);
  check_pattern("--trace", patterns.trace);
  const std::string collection = collection_path(patterns.output);
  std::error_code ec;
  for (const std::string& input : inputs)
    if (std::filesystem::equivalent(input, collection, ec))
      throw UsageError("-o " + patterns.output + ": its collection " + collection +
                       " is the input " + input + "; name the outputs otherwise");
  std::vector<std::pair<std::string, std::string>> finished;
  for (const SeriesInput& input : series_inputs(inputs, options)) {
    const std::string& time = input.time;
    const SeriesStep one{time, with_time(patterns.output, time),
                         patterns.report.empty() ? "" : with_time(patterns.report, time),
                         patterns.trace.empty() ? "" : with_time(patterns.trace, time)};
    OutputTransaction outputs;
    std::string summary;
    try {
      summary = step(input, one, outputs);
      finished.emplace_back(time, one.output);
      write_collection(collection, finished, outputs);
      outputs.commit(interrupt_flag());
    } catch (const InputError& e) {
      throw InputError("time " + time + ": " + e.what());
    }
    std::cout << summary;
  }
}

}  // namespace vamir::cli
