#pragma once
// The discrete method of Anderson et al. (2008), a baseline of the paper's Table 2: the
// discretized boundary method (section 3.3) on every mixed cell, not only on those the rule-based
// marching leaves, and its blocky subcell faces as the result. Its error is quantized: a
// material's share of a cell is a whole number of the D^dim subcells.
#include <cstdint>

#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/topology/seed.h"
#include "vamir/strategy/strategy.h"

namespace vamir::inline baselines {

struct DiscreteOptions {
  int subdivisions = 5;           ///< D: subcells per cell axis (paper section 7: D = 5)
  std::uint64_t random_seed = 1;  ///< keys the quenched Potts model's random choices
  int max_sweeps = 64;            ///< cap on Potts sweeps
};

/// The Seed of the discrete method: pure cells (vamir::is_mixed false) whole with their dominant
/// material, every mixed cell marked SeedStage::discrete and labeled by the discretized boundary
/// method's own steps, place_discrete_subcells (subcell_placement.h) then quench
/// (discrete_boundary.h), without the pipeline's sliver dropping, so every mixed cell keeps its
/// subcell_counts exactly. With N = D^dim and t the number of the cell's materials whose
/// fraction is below 1/(2N) yet above mixed_threshold (each gets one subcell all the same), every
/// material's share is within (1 + t)/N of its fraction: within 1/N when t = 0 (largest-remainder
/// rounding), and within 1/(2N) in a cell of two materials with t = 0.
/// Statistics: mixed_cells, discrete_cells, potts_sweeps and potts_energy.
/// Deterministic for a given random seed, whatever the thread count.
/// \throw UsageError when subdivisions is outside 1..max_subdivisions (limits.h: 16) or
/// max_sweeps < 0.
Seed discrete_seed(const Problem& problem, const DiscreteOptions& options = {});

/// The blocky reconstruction: seed_mesh (seed_mesh.h) of discrete_seed.
Reconstruction discrete_reconstruction(const Problem& problem, const DiscreteOptions& options = {});

/// The discrete method behind the Strategy interface, "discrete": D from the given Seed, the
/// random seed and the sweep cap (max_sweeps, when set) from the evolution parameters; the Seed's
/// labels are not used (every mixed cell is relabeled).
class DiscreteStrategy : public Strategy {
 public:
  explicit DiscreteStrategy(const EvolutionParameters& parameters);
  std::string name() const override { return "discrete"; }
  /// stage_seconds holds "discrete_seed" and "seed_mesh"; iterations is the Potts sweep count.
  StrategyResult evolve(const Problem& problem, const Seed& seed,
                        const RunControl& control = {}) const override;
  ParameterList parameters() const override;

 private:
  DiscreteOptions options_;
};

/// Adds "discrete" to `registry`.
void register_discrete_strategy(StrategyRegistry& registry);

}  // namespace vamir::baselines
