#include "truth_options.h"

namespace vamir::cli {

void add_truth_options(CLI::App* command, TruthArguments& arguments) {
  command->add_option(
      "--truth", arguments.specs,
      "The true surface, to measure the distance from the interfaces to it and back: "
      "case:NAME (the model of a generated case: spheres, letter-a, heightfield, bubble), or "
      "closed surfaces, FILE (the material named after its stem, as generate mesh names it) or "
      "MATERIAL=FILE, repeated");
  command
      ->add_option("--samples-per-cell", arguments.distance.samples_per_cell,
                   "Distance samples per cell width along every face (figures stable to 1% at "
                   "the default)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

}  // namespace vamir::cli
