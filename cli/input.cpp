#include "input.h"

#include <charconv>
#include <sstream>
#include <vector>

#include "limit_options.h"
#include "series.h"
#include "vamir/error.h"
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

/// One value for every axis, or one per axis; a missing z takes the reader's default.
Vec3 axis_values(const std::string& text, const char* option, Vec3 fallback) {
  const std::vector<double> values = number_list(text, option);
  if (values.size() > 3)
    throw UsageError(std::string(option) +
                     " takes 1 value (every axis) or 2 or 3 (one per axis); got " +
                     std::to_string(values.size()));
  if (values.size() == 1) return {values[0], values[0], values[0]};
  return {values[0], values[1], values.size() == 3 ? values[2] : fallback.z};
}

}  // namespace

void add_input_options(CLI::App* command, ReadOptions& options, TimeSeries times) {
  // One comma-separated argument each, so that a positional argument after them stays positional.
  command->add_option_function<std::string>(
      "--spacing",
      [&options](const std::string& text) {
        options.spacing = axis_values(text, "--spacing", NpyReadOptions{}.spacing);
      },
      ".npy input: cell size H, or HX,HY[,HZ], world units (default 1)");
  command->add_option_function<std::string>(
      "--origin",
      [&options](const std::string& text) {
        options.origin = axis_values(text, "--origin", NpyReadOptions{}.origin);
      },
      ".npy input: the grid's lowest corner X, or X,Y[,Z] (default 0)");
  add_memory_option(command, options.memory);
  const std::string name = command->get_name();
  command->add_option_function<std::string>(
      "--time",
      [&options, times, name](const std::string& text) {
        options.time = text;
        if (times == TimeSeries::one_time && is_series({}, options))
          throw UsageError(name + " --time " + text +
                           ": only reconstruct takes a series of times (all, or T1,T2,...); " +
                           name + " reads one time, by name or value, or latest");
      },
      times == TimeSeries::series
          ? "OpenFOAM case directory: the time to read, by name or value, or latest (default "
            "latest); all or T1,T2,... for a series (-o OUT_{time}.vtp)"
          : "OpenFOAM case directory: the time to read, by name or value, or latest (default "
            "latest)");
}

}  // namespace vamir::cli
