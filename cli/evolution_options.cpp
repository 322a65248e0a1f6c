#include "evolution_options.h"

#include "limit_options.h"
#include "vamir/limits.h"

namespace vamir::cli {

void add_evolution_options(CLI::App* cmd, EvolutionArguments& a) {
  add_seed_option(cmd, a.random_seed, "Seed of every random choice");
  cmd->add_option("-D,--D", a.seed.subdivisions, "Subcells per cell axis (paper: D = 5)")
      ->capture_default_str()
      ->check(CLI::Range(1, max_subdivisions));
  cmd->add_option(
         "--noise-floor", a.seed.noise_floor,
         "Fractions below this are solver haze: set aside before the Seed, so the material "
         "grows no speck region there (0 keeps every fraction)")
      ->capture_default_str();
  cmd->add_flag("--bridge-islands", a.seed.bridge_islands,
                "Join the islands of spray, films and filaments thinner than a cell to their "
                "material by thin bridges: fewer pieces, larger volume errors");
  cmd->add_option("--alpha", a.alpha, "Weight of the smoothing force (strategy default if unset)");
  cmd->add_option("--beta", a.beta, "Weight of the volume force (strategy default if unset)");
  cmd->add_option("--tau", a.tau, "Subdivision threshold (strategy default if unset)");
  cmd->add_option("--max-sweeps", a.max_sweeps, "Cap on sweeps (strategy default if unset)");
  cmd->add_option(
      "--tolerance", a.tolerance,
      "Stop when the error estimate reaches this, in fraction units (strategy default if unset)");
}

ReconstructOptions evolution_options(const EvolutionArguments& a, const CLI::App& cmd) {
  ReconstructOptions options;
  options.seed = a.seed;
  options.seed.random_seed = a.random_seed;
  EvolutionParameters& p = options.evolution;
  p.random_seed = a.random_seed;
  if (cmd.count("--alpha")) p.alpha = a.alpha;
  if (cmd.count("--beta")) p.beta = a.beta;
  if (cmd.count("--tau")) p.tau = a.tau;
  if (cmd.count("--tolerance")) p.tolerance = a.tolerance;
  if (cmd.count("--max-sweeps")) p.max_sweeps = a.max_sweeps;
  return options;
}

}  // namespace vamir::cli
