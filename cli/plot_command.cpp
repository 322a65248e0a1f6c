// `vamir plot TRACE.csv [TRACE2.csv ...] -o OUT.png [--linear] [--title T] [--width W] [--height H]
//  [--font F]`: convergence curves (error per sweep) as written by `vamir reconstruct --trace`.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "output_paths.h"
#include "vamir/error.h"
#include "vamir/picture/plot.h"

namespace vamir::cli {
namespace {

struct PlotArguments {
  std::vector<std::string> traces;
  std::string output;
  bool linear = false;
  PlotOptions options;
};

std::string spaced(std::string label) {
  for (char& c : label)
    if (c == '_') c = ' ';
  return label;
}

void run_plot(PlotArguments args) {
  if (std::filesystem::path(args.output).extension() != ".png")
    throw UsageError("-o " + args.output + ": plot writes PNG pictures (.png)");
  check_output_file("-o", args.output);
  std::vector<NamedPath> inputs;
  for (const std::string& trace : args.traces) inputs.push_back({"the trace", trace});
  check_distinct_paths(inputs, {{"-o", args.output}});
  std::vector<PlotSeries> series;
  for (const std::string& trace : args.traces)
    for (PlotSeries& s : read_trace(trace)) {
      if (args.traces.size() > 1)
        s.label = std::filesystem::path(trace).stem().string() + ": " + s.label;
      series.push_back(std::move(s));
    }
  args.options.y_scale = args.linear ? AxisScale::linear : AxisScale::log;
  if (series.size() == 1 && args.traces.size() == 1) args.options.y_label = spaced(series[0].label);
  const Image image = plot_series(series, args.options);
  write_png(image, args.output);
  std::cout << args.output << ": " << series.size() << " curve(s), " << image.width << " x "
            << image.height << " pixels\n";
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArguments>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Draw convergence traces (CSV: sweep, error columns) as a PNG plot");
  cmd->add_option(
         "TRACE", args->traces,
         "CSV trace files: a header line, the first column the sweep, every further column a "
         "curve (vamir reconstruct --trace writes sweep,estimated_error)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Output picture (.png)")->required();
  cmd->add_flag("--linear", args->linear, "Linear y axis (default: logarithmic)");
  cmd->add_option("--title", args->options.title, "Title above the plot");
  cmd->add_option("--width", args->options.width, "Width in pixels")->capture_default_str();
  cmd->add_option("--height", args->options.height, "Height in pixels")->capture_default_str();
  cmd->add_option("--font", args->options.font_file, "TrueType font for the labels")
      ->capture_default_str();
  cmd->callback([args] { run_plot(*args); });
}

}  // namespace vamir::cli
