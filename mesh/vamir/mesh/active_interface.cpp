#include "vamir/mesh/active_interface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vamir/error.h"
#include "vamir/fractions.h"
#include "vamir/limits.h"
#include "vamir/mesh/detail/active_interface_state.h"
#include "vamir/strategy/annealing.h"

namespace vamir::mesh {

// The state and its operations live in detail/active_interface_state.h.
struct ActiveInterface::State : detail::ActiveInterfaceState {
  using ActiveInterfaceState::ActiveInterfaceState;
};

namespace {

// Cap on the smoothing sweeps before the volume force starts (ActiveInterfaceOptions).
constexpr int max_smoothing_sweeps = 30;

void check_options(const Problem& problem, const Reconstruction& mesh,
                   const ActiveInterfaceOptions& o) {
  if (mesh.dimension != problem.grid.dimension)
    throw UsageError("The seed mesh is " + std::to_string(mesh.dimension) + "D but the grid is " +
                     std::to_string(problem.grid.dimension) + "D.");
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw UsageError("Active interface: " + what + ".");
  };
  require(std::isfinite(o.alpha) && o.alpha >= 0, "alpha must be a finite number >= 0");
  require(std::isfinite(o.beta) && o.beta >= 0, "beta must be a finite number >= 0");
  require(std::isfinite(o.tau) && o.tau >= min_tau, "tau must be a finite number >= 0.001");
  require(std::isfinite(o.tolerance) && o.tolerance >= 0 && std::isfinite(o.tolerance_2d) &&
              o.tolerance_2d >= 0,
          "the tolerances must be >= 0");
  require(o.max_sweeps >= 0, "max_sweeps must be >= 0");
  require(o.stall_sweeps >= 1, "stall_sweeps must be >= 1");
  require(o.smoothing_sweeps >= 0, "smoothing_sweeps must be >= 0");
  require(o.anneal_factor > 0 && o.anneal_factor < 1, "anneal_factor must be in (0, 1)");
  require(o.alpha_anneal_factor >= 0 && o.alpha_anneal_factor < 1,
          "alpha_anneal_factor must be in [0, 1)");
  require(o.max_anneals >= 0, "max_anneals must be >= 0");
  require(o.subdivision_interval >= 1, "subdivision_interval must be >= 1");
  require(o.min_face_size >= 0 && o.min_quality >= 0, "min_face_size and min_quality must be >= 0");
  require(o.coarsening >= 0 && o.coarsen_after >= 0, "coarsening and coarsen_after must be >= 0");
  require(o.keep_material_above >= 0 && o.keep_material_above_2d >= 0,
          "the keep limits must be >= 0");
  require(o.regrow_share_2d >= 0 && o.regrow_share_2d <= 1, "regrow_share_2d must be in [0, 1]");
  require(o.regrow_share_3d >= 0 && o.regrow_share_3d <= 1, "regrow_share_3d must be in [0, 1]");
  require(o.regrow_reach_3d >= 0 && o.regrow_reach_3d <= 1.0 / 3,
          "regrow_reach_3d must be in [0, 1/3]");
}

}  // namespace

ActiveInterface::ActiveInterface(const Problem& problem, Reconstruction seed_mesh,
                                 const ActiveInterfaceOptions& options) {
  check_options(problem, seed_mesh, options);
  state_ = std::make_unique<State>(problem, std::move(seed_mesh), options);
}

ActiveInterface::~ActiveInterface() = default;

SweepStatistics ActiveInterface::sweep(double alpha, double beta) {
  return state_->sweep(alpha, beta);
}
int ActiveInterface::subdivide() { return state_->subdivide_mesh(); }

void ActiveInterface::set_tau(double tau) {
  if (!std::isfinite(tau) || !(tau >= min_tau))
    throw UsageError("Active interface: tau must be a finite number >= 0.001.");
  state_->set_tau(tau);
}

double ActiveInterface::tau() const { return state_->options.tau; }
int ActiveInterface::coarsen() { return state_->coarsen(); }
double ActiveInterface::error() const { return state_->error(); }
const Reconstruction& ActiveInterface::mesh() const { return state_->mesh; }
RegionVolumes ActiveInterface::volumes() const { return state_->region_volume_table(); }
int ActiveInterface::sweeps() const { return state_->sweeps; }

namespace {

// Mean over the mixed cells of the longest over the shortest cell width (1 on cubic cells).
double mean_mixed_aspect(const Problem& problem) {
  const Grid& grid = problem.grid;
  double sum = 0;
  std::int64_t mixed = 0;
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    if (!is_mixed(problem.fractions.cell(c))) continue;
    const CellCoord cell = grid.coord(c);
    double shortest = 1e300, longest = 0;
    for (int a = 0; a < grid.dimension; ++a) {
      shortest = std::min(shortest, grid.width(a, cell[a]));
      longest = std::max(longest, grid.width(a, cell[a]));
    }
    sum += longest / shortest;
    ++mixed;
  }
  return mixed > 0 ? sum / double(mixed) : 1.0;
}

}  // namespace

int smoothing_only_sweeps(const Problem& problem, const ActiveInterfaceOptions& options) {
  const double aspect = mean_mixed_aspect(problem);
  return int(std::lround(
      std::min(double(max_smoothing_sweeps), options.smoothing_sweeps * aspect * aspect)));
}

void coarsen_fully(ActiveInterface& interface, const RunControl& control) {
  constexpr int max_passes = 8;
  for (int pass = 0; pass < max_passes; ++pass) {
    const std::size_t before = interface.mesh().points.size();
    if (interface.coarsen() * 100 < int(before)) break;
    control.check();
  }
}

ActiveInterfaceResult evolve_active_interface(const Problem& problem, Reconstruction seed_mesh,
                                              const ActiveInterfaceOptions& options,
                                              const RunControl& control) {
  ActiveInterface interface(problem, std::move(seed_mesh), options);
  control.check();
  ActiveInterfaceResult result;
  AnnealingSchedule schedule({.stall_sweeps = options.stall_sweeps,
                              .stall_improvement = options.stall_improvement,
                              .alpha_factor = options.alpha_anneal_factor,
                              .beta_factor = options.anneal_factor,
                              .max_anneals = options.max_anneals},
                             options.alpha, options.beta, interface.error());
  const bool coarsening = problem.grid.dimension == 3 && options.coarsening > 0;
  const double tolerance = problem.grid.dimension == 3 ? options.tolerance : options.tolerance_2d;
  result.smoothing_sweeps = smoothing_only_sweeps(problem, options);
  while (interface.sweeps() < options.max_sweeps && schedule.best() > tolerance) {
    if (coarsening && interface.sweeps() == options.coarsen_after)
      coarsen_fully(interface, control);
    const bool smoothing_only = interface.sweeps() < result.smoothing_sweeps;
    const SweepStatistics s =
        interface.sweep(schedule.alpha(), smoothing_only ? 0.0 : schedule.beta());
    result.attempted += s.attempted;
    result.accepted += s.accepted;
    const double e = interface.error();
    result.trace.push_back({interface.sweeps(), e});
    control.report(result.trace.back());
    if (smoothing_only) {
      schedule.restart_from(e);  // the schedule judges the volume force, which starts after these
    } else if (e <= tolerance || !schedule.next(e)) {
      break;
    }
    if (interface.sweeps() % options.subdivision_interval == 0) {
      if (coarsening && interface.sweeps() > options.coarsen_after) interface.coarsen();
      control.check();
      interface.subdivide();
      control.check();
    }
  }
  result.sweeps = interface.sweeps();
  result.final_alpha = schedule.alpha();
  result.final_beta = schedule.beta();
  result.mesh = interface.mesh();
  result.mesh.materials = problem.materials;
  return result;
}

}  // namespace vamir::mesh
