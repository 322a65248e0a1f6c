#pragma once
// An evolution stepped by its caller: the explicit strategy's active interface (paper section 5)
// or the level-set evolution, one sweep (step) at a time, with the weights alpha and beta (and,
// for the explicit strategy, the subdivision threshold tau) changeable between steps, so that a
// script can run its own annealing schedule. The built-in schedule, the one reconstruct runs,
// is described by schedule(); a caller that follows it (see the loop below) gets reconstruct's
// mesh bit for bit:
//
//   AnnealingSchedule s(ev.schedule().annealing, ev.alpha(), ev.beta(), ev.error());
//   while (ev.steps() < ev.schedule().max_steps && s.best() > ev.schedule().tolerance) {
//     const bool smoothing = ev.steps() < ev.schedule().smoothing_steps;
//     ev.set_alpha(s.alpha());
//     ev.set_beta(smoothing ? 0 : s.beta());
//     const double e = ev.step();
//     if (smoothing) s.restart_from(e);
//     else if (e <= ev.schedule().tolerance || !s.next(e)) break;
//   }
//
// The mesh's structural passes are not part of the schedule and run inside step() as in
// evolve_active_interface (mesh/active_interface.h): the full coarsening before the sweep
// numbered coarsen_after, and a coarsening and subdivision pass after every subdivision_interval
// sweeps (run at the start of the next step, so that the mesh after a final sweep is the one
// reconstruct returns).
#include <memory>
#include <optional>
#include <string>

#include "vamir/metric/score.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/annealing.h"
#include "vamir/strategy/strategy.h"
#include "vamir/topology/seed.h"

namespace vamir::inline api {

struct EvolutionOptions {
  std::string strategy = "explicit";  ///< "explicit" or "levelset"
  /// As ReconstructOptions::evolution: unset fields take the strategy's own defaults.
  EvolutionParameters evolution;
};

/// The built-in schedule's settings, from the strategy's options (ActiveInterfaceOptions,
/// LevelSetOptions).
struct ScheduleSettings {
  AnnealingOptions annealing;  ///< the stall rule and the factors per anneal
  double alpha = 0;            ///< the initial weights
  double beta = 0;
  double tolerance = 0;     ///< stop when the error is at most this (fraction units)
  int max_steps = 0;        ///< cap on steps
  int smoothing_steps = 0;  ///< the first steps run with beta = 0 (explicit only; else 0)
  /// Explicit: a subdivision pass (and, in 3D, coarsening) follows every this many steps, at the
  /// start of the next one; the level set has none (0).
  int subdivision_interval = 0;
};

class Evolution {
 public:
  /// Starts the named strategy's evolution from `seed`: the explicit strategy from its seed mesh
  /// (topology/seed_mesh.h), the level set from the Seed's labels.
  /// control's flag is checked while the level sets are built (seconds on a 64^3 grid).
  /// \pre seed was computed from *problem.
  /// \throw UsageError on another strategy name or parameter values the strategy rejects.
  /// \throw Cancelled when control's flag is set.
  Evolution(std::shared_ptr<const Problem> problem, Seed seed, const EvolutionOptions& options = {},
            const RunControl& control = {});
  ~Evolution();
  Evolution(const Evolution&) = delete;
  Evolution& operator=(const Evolution&) = delete;

  /// One sweep (level set: one step) with the current weights; returns error().
  /// \throw Cancelled when control's flag is set: explicit, checked between the structural
  /// passes; level set, inside the step (LevelSetEvolution::step), which a cancelled step leaves
  /// as it was.
  double step(const RunControl& control = {});
  /// The paper's E from the evolution's own volumes: mean over mixed cells of max_i |eps(c, i)|
  /// (fraction units). Reports take theirs from the metric (score.h) of mesh().
  double error() const;
  /// The current interface mesh, world units, materials named as the problem's; the explicit
  /// strategy's with its flat wall patches coarsened (mesh/flat_patch_coarsening.h), as reconstruct
  /// returns it.
  Reconstruction mesh() const;
  /// The evolution's own per-cell volumes in the metric's layout.
  RegionVolumes volumes() const;
  int steps() const;  ///< steps run so far

  double alpha() const;
  double beta() const;
  /// The explicit strategy's subdivision threshold (ActiveInterfaceOptions::tau); none for the
  /// level set.
  std::optional<double> tau() const;
  /// \throw UsageError when the weight is not finite or negative.
  void set_alpha(double alpha);
  void set_beta(double beta);
  /// The subdivision threshold of the passes to come: the mesh meets it from the next pass
  /// (schedule().subdivision_interval). The mesh, its volumes and the step count, which keys the
  /// random choices of every sweep (mesh/active_interface.h), are kept, so steps before that
  /// pass are those of an unchanged evolution and a change undone before it changes nothing.
  /// \throw UsageError for the level set (it has no tau) or when tau is not finite and > 0.
  void set_tau(double tau);

  const ScheduleSettings& schedule() const;
  const std::string& strategy() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vamir::inline api
