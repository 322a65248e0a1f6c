#include "vamir/api/evolution.h"

#include <algorithm>
#include <cmath>

#include "vamir/error.h"
#include "vamir/levelset/level_set_evolution.h"
#include "vamir/levelset/levelset_options.h"
#include "vamir/limits.h"
#include "vamir/mesh/active_interface.h"
#include "vamir/mesh/explicit_strategy.h"
#include "vamir/mesh/flat_patch_coarsening.h"
#include "vamir/topology/seed_mesh.h"

namespace vamir::inline api {
namespace {

// One strategy's state behind the common stepping calls.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void step(double alpha, double beta, const RunControl& control) = 0;
  virtual double error() const = 0;
  virtual Reconstruction mesh() const = 0;
  virtual RegionVolumes volumes() const = 0;
  virtual int steps() const = 0;
  virtual std::optional<double> tau() const = 0;
  virtual void set_tau(double tau) = 0;
};

// The active interface stepped as evolve_active_interface steps it (active_interface.cpp).
class ExplicitStepper : public Stepper {
 public:
  ExplicitStepper(std::shared_ptr<const Problem> problem, const Seed& seed,
                  const mesh::ActiveInterfaceOptions& options)
      : problem_(std::move(problem)), options_(options) {
    interface_ = std::make_unique<mesh::ActiveInterface>(*problem_, seed_mesh(seed), options_);
  }

  int smoothing_sweeps() const { return mesh::smoothing_only_sweeps(*problem_, options_); }

  void step(double alpha, double beta, const RunControl& control) override {
    if (pending_pass_) structural_pass(control);
    if (coarsening() && steps_ == options_.coarsen_after) mesh::coarsen_fully(*interface_, control);
    interface_->sweep(alpha, beta);
    ++steps_;
    pending_pass_ = steps_ % options_.subdivision_interval == 0;
  }
  double error() const override { return interface_->error(); }
  // The output form, as the explicit strategy returns it: the walls coarsened (the evolving mesh
  // keeps its fine walls).
  Reconstruction mesh() const override {
    Reconstruction mesh = interface_->mesh();
    mesh::coarsen_walls(mesh, problem_->grid);
    mesh.materials = problem_->materials;
    return mesh;
  }
  RegionVolumes volumes() const override { return interface_->volumes(); }
  int steps() const override { return steps_; }
  std::optional<double> tau() const override { return interface_->tau(); }
  void set_tau(double tau) override {
    if (!(tau >= min_tau) || !std::isfinite(tau))
      throw UsageError("tau must be finite and >= 0.001.");
    interface_->set_tau(tau);
  }

 private:
  bool coarsening() const { return problem_->grid.dimension == 3 && options_.coarsening > 0; }

  // The pass evolve_active_interface makes after every subdivision_interval sweeps.
  void structural_pass(const RunControl& control) {
    if (coarsening() && steps_ > options_.coarsen_after) interface_->coarsen();
    control.check();
    interface_->subdivide();
    control.check();
    pending_pass_ = false;
  }

  std::shared_ptr<const Problem> problem_;
  mesh::ActiveInterfaceOptions options_;
  std::unique_ptr<mesh::ActiveInterface> interface_;
  int steps_ = 0;
  bool pending_pass_ = false;
};

class LevelSetStepper : public Stepper {
 public:
  LevelSetStepper(std::shared_ptr<const Problem> problem, Seed seed,
                  const levelset::LevelSetOptions& options, const RunControl& control)
      : problem_(std::move(problem)),
        seed_(std::move(seed)),
        evolution_(*problem_, seed_, options, control) {}

  void step(double alpha, double beta, const RunControl& control) override {
    control.check();
    evolution_.step(alpha, beta, control);
  }
  double error() const override { return evolution_.error(); }
  Reconstruction mesh() const override { return evolution_.mesh(); }
  RegionVolumes volumes() const override { return evolution_.volumes(); }
  int steps() const override { return evolution_.steps(); }
  std::optional<double> tau() const override { return std::nullopt; }
  void set_tau(double) override {
    throw UsageError("The levelset strategy has no subdivision threshold tau.");
  }

 private:
  std::shared_ptr<const Problem> problem_;  // the evolution keeps references to both
  Seed seed_;
  levelset::LevelSetEvolution evolution_;
};

void check_weight(const char* name, double value) {
  if (!std::isfinite(value) || value < 0)
    throw UsageError(std::string(name) + " must be finite and >= 0.");
}

// A strategy's stepper and its built-in schedule.
struct Started {
  ScheduleSettings schedule;
  std::unique_ptr<Stepper> stepper;
};

Started start_explicit(std::shared_ptr<const Problem> problem, const Seed& seed,
                       const EvolutionParameters& parameters) {
  Started s;
  const mesh::ActiveInterfaceOptions o = mesh::explicit_options(parameters);
  auto stepper = std::make_unique<ExplicitStepper>(problem, seed, o);
  s.schedule = {.annealing = {.stall_sweeps = o.stall_sweeps,
                              .stall_improvement = o.stall_improvement,
                              .alpha_factor = o.alpha_anneal_factor,
                              .beta_factor = o.anneal_factor,
                              .max_anneals = o.max_anneals},
                .alpha = o.alpha,
                .beta = o.beta,
                .tolerance = problem->grid.dimension == 3 ? o.tolerance : o.tolerance_2d,
                .max_steps = o.max_sweeps,
                .smoothing_steps = stepper->smoothing_sweeps(),
                .subdivision_interval = o.subdivision_interval};
  s.stepper = std::move(stepper);
  return s;
}

Started start_levelset(std::shared_ptr<const Problem> problem, Seed seed,
                       const EvolutionParameters& parameters, const RunControl& control) {
  Started s;
  const levelset::LevelSetOptions o = levelset::levelset_options(parameters);
  s.schedule = {.annealing = {.stall_sweeps = o.stall_steps,
                              .stall_improvement = o.stall_improvement,
                              .alpha_factor = o.anneal_factor,
                              .beta_factor = o.anneal_factor,
                              .max_anneals = o.max_anneals},
                .alpha = o.alpha,
                .beta = o.beta,
                .tolerance = o.tolerance,
                .max_steps = o.max_steps,
                .smoothing_steps = 0,
                .subdivision_interval = 0};
  s.stepper = std::make_unique<LevelSetStepper>(std::move(problem), std::move(seed), o, control);
  return s;
}

}  // namespace

struct Evolution::State {
  std::string strategy;
  ScheduleSettings schedule;
  std::unique_ptr<Stepper> stepper;
  double alpha = 0, beta = 0;
};

Evolution::Evolution(std::shared_ptr<const Problem> problem, Seed seed,
                     const EvolutionOptions& options, const RunControl& control)
    : state_(std::make_unique<State>()) {
  if (!problem) throw UsageError("Evolution needs a problem.");
  state_->strategy = options.strategy;
  Started started;
  if (options.strategy == "explicit")
    started = start_explicit(std::move(problem), seed, options.evolution);
  else if (options.strategy == "levelset")
    started = start_levelset(std::move(problem), std::move(seed), options.evolution, control);
  else
    throw UsageError("Unknown evolution '" + options.strategy +
                     "': only the explicit and levelset strategies are stepped (known: explicit, "
                     "levelset).");
  control.check();
  state_->schedule = started.schedule;
  state_->stepper = std::move(started.stepper);
  state_->alpha = state_->schedule.alpha;
  state_->beta = state_->schedule.beta;
}

Evolution::~Evolution() = default;

double Evolution::step(const RunControl& control) {
  control.check();
  state_->stepper->step(state_->alpha, state_->beta, control);
  return error();
}

double Evolution::error() const { return state_->stepper->error(); }
Reconstruction Evolution::mesh() const { return state_->stepper->mesh(); }
RegionVolumes Evolution::volumes() const { return state_->stepper->volumes(); }
int Evolution::steps() const { return state_->stepper->steps(); }
double Evolution::alpha() const { return state_->alpha; }
double Evolution::beta() const { return state_->beta; }
std::optional<double> Evolution::tau() const { return state_->stepper->tau(); }

void Evolution::set_alpha(double alpha) {
  check_weight("alpha", alpha);
  state_->alpha = alpha;
}

void Evolution::set_beta(double beta) {
  check_weight("beta", beta);
  state_->beta = beta;
}

void Evolution::set_tau(double tau) { state_->stepper->set_tau(tau); }
const ScheduleSettings& Evolution::schedule() const { return state_->schedule; }
const std::string& Evolution::strategy() const { return state_->strategy; }

}  // namespace vamir::inline api
