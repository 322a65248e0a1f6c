#pragma once
// The level-set strategy: the Seed's labels become one OpenVDB narrow-band level set per material,
// evolved as a multi-region partition (level_set_evolution.h) and extracted as one multi-material
// interface mesh, behind the Strategy interface under the name "levelset".
#include "vamir/levelset/level_set_evolution.h"
#include "vamir/levelset/levelset_options.h"
#include "vamir/strategy/strategy.h"

namespace vamir::levelset {

class LevelSetStrategy : public Strategy {
 public:
  /// The options from `parameters` over `defaults` (levelset_options).
  /// \throw UsageError on out-of-range values.
  explicit LevelSetStrategy(const EvolutionParameters& parameters,
                            const LevelSetOptions& defaults = {});
  std::string name() const override { return "levelset"; }
  /// Builds the level sets, evolves them and extracts the mesh; when options.save_path is set,
  /// writes the final level sets there (LevelSetEvolution::save). stage_seconds holds
  /// "level_sets", "evolve", "extract" and, when saving, "save".
  /// \throw UsageError when the seed does not match the problem; InputError when the level sets
  /// cannot be written.
  StrategyResult evolve(const Problem& problem, const Seed& seed,
                        const RunControl& control = {}) const override;
  /// D, alpha, beta, tolerance, max_sweeps, random_seed (echoed, unused), R, half_width,
  /// max_step, normalize_iterations and the annealing fields.
  ParameterList parameters() const override;
  const LevelSetOptions& options() const { return options_; }

 private:
  LevelSetOptions options_;
};

/// Adds "levelset" to `registry`. Its factory maps the EvolutionParameters over `defaults`, so a
/// caller can set what EvolutionParameters does not carry (save_path, resolution, ...).
void register_levelset_strategy(StrategyRegistry& registry, const LevelSetOptions& defaults = {});

}  // namespace vamir::levelset
