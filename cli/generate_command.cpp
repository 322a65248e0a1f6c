// `vamir generate CASE [--res N] [--materials K] [--seed S] -o FILE [--format F] [--layout L]`
#include <iostream>
#include <memory>

#include "commands.h"
#include "vamir/cases.h"
#include "vamir/fraction_io.h"

namespace vamir::cli {
namespace {

struct GenerateArguments {
  std::string name;
  CaseOptions options;
  std::string output;
  std::string format = "auto";
  std::string layout = "array_per_material";
};

std::string case_list() {
  std::string text = "Cases:\n";
  for (const auto& name : case_names()) text += "  " + name + ": " + case_description(name) + "\n";
  return text;
}

void run_generate(const GenerateArguments& args) {
  const Problem problem = generate_case(args.name, args.options);
  WriteOptions write;
  write.format = format_from_name(args.format);
  write.layout = layout_from_name(args.layout);
  write_fractions(problem, args.output, write);
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* cmd = app.add_subcommand("generate", "Write one of the paper's analytic cases as a fraction file");
  cmd->footer(case_list());
  cmd->add_option("CASE", args->name, "Case name (see the list below)")
      ->required()
      ->check(CLI::IsMember(case_names()));
  cmd->add_option("--res", args->options.resolution,
                  "Cells per axis (0: the case's default; heightfield scales x and y)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--materials", args->options.materials, "Number of materials for voronoi (0: default 8)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", args->options.random_seed, "Random seed of the random cases (voronoi)");
  cmd->add_option("-o,--output", args->output, "Output fraction file (.vtk, .vti or .vtr)")->required();
  std::vector<std::string> formats;
  for (const auto name : format_names()) formats.emplace_back(name);
  cmd->add_option("--format", args->format,
                  "File format and encoding (auto: by extension, .vtk binary, .vti/.vtr raw appended)")
      ->check(CLI::IsMember(formats));
  cmd->add_option("--layout", args->layout,
                  "array_per_material (one array vf_<name> each) or multi_component (one array "
                  "`fractions`)")
      ->check(CLI::IsMember({"array_per_material", "multi_component"}));
  cmd->callback([args] { run_generate(*args); });
}

}  // namespace vamir::cli
