// `vamir convert INPUT -o FILE [--spacing H..] [--origin X..] [--time T] [--format F]
//  [--layout L]`: any input vamir reads (an OpenFOAM case directory, a .vtu, ...) written as a
// fraction file, with its materials and cell fields.
#include <memory>

#include "commands.h"
#include "input.h"
#include "output_paths.h"
#include "vamir/api/problem_files.h"

namespace vamir::cli {
namespace {

struct ConvertArguments {
  std::string input;
  ReadOptions input_options;
  std::string output;
  std::string format = "auto";
  std::string layout = "array_per_material";
};

void run_convert(const ConvertArguments& args) {
  WriteOptions write;
  write.format = format_from_name(args.format);
  write.layout = layout_from_name(args.layout);
  check_output_file("-o", args.output);
  check_distinct_paths({{"the input", args.input}}, {{"-o", args.output}});
  write_problem(read_problem(args.input, args.input_options), args.output, write);
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto args = std::make_shared<ConvertArguments>();
  CLI::App* cmd = app.add_subcommand(
      "convert", "Write any input vamir reads (e.g. an OpenFOAM case) as a fraction file");
  cmd->add_option("INPUT", args->input,
                  "Fraction file (.vtk, .vti, .vtr, .vtu, .npy, .vdb) or OpenFOAM case directory")
      ->required();
  add_input_options(cmd, args->input_options);
  cmd->add_option("-o,--output", args->output,
                  "Output fraction file (.vtk, .vti, .vtr, .npy, .vdb)")
      ->required();
  std::vector<std::string> formats;
  for (const auto name : format_names()) formats.emplace_back(name);
  cmd->add_option("--format", args->format,
                  "File format and encoding of VTK files (auto: by extension)")
      ->check(CLI::IsMember(formats));
  cmd->add_option("--layout", args->layout, "array_per_material or multi_component")
      ->check(CLI::IsMember({"array_per_material", "multi_component"}));
  cmd->callback([args] { run_convert(*args); });
}

}  // namespace vamir::cli
