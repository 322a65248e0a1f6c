#pragma once
// The explicit strategy: the seed mesh (section 4) evolved by the volume-adaptive active
// interface (section 5), behind the Strategy interface under the name "explicit".
#include "vamir/mesh/active_interface.h"
#include "vamir/strategy/strategy.h"

namespace vamir::mesh {

/// The active interface's options for `parameters`: every set field replaces the default of
/// ActiveInterfaceOptions; when only one of alpha and beta is given, the other keeps the default
/// ratio beta / alpha (the paper's beta = 1.5 alpha, section 7).
/// \throw UsageError on values ActiveInterface rejects (negative weights, tau <= 0, ...).
ActiveInterfaceOptions explicit_options(const EvolutionParameters& parameters);

class ExplicitStrategy : public Strategy {
 public:
  explicit ExplicitStrategy(const EvolutionParameters& parameters);
  std::string name() const override { return "explicit"; }
  /// Builds the seed mesh (seed_mesh.h), evolves it and coarsens its flat wall patches
  /// (flat_patch_coarsening.h); stage_seconds holds "seed_mesh", "evolve" and "walls".
  StrategyResult evolve(const Problem& problem, const Seed& seed,
                        const RunControl& control = {}) const override;
  ParameterList parameters() const override;

 private:
  ActiveInterfaceOptions options_;
};

/// Adds "explicit" to `registry`.
void register_explicit_strategy(StrategyRegistry& registry);

}  // namespace vamir::mesh
