// vamir.Evolution and vamir.AnnealingSchedule: an evolution stepped from Python
// (api/evolution.h) with the weights changeable between steps, and the built-in schedule
// (strategy/annealing.h) for scripts that follow or vary it.
#include <pybind11/stl.h>

#include <future>
#include <memory>

#include "bindings.h"
#include "interrupt.h"
#include "mesh_object.h"
#include "seed_object.h"
#include "vamir/api/evolution.h"

namespace vamir::python {
namespace {

// The evolution and the worker of its last step: after Ctrl-C that worker finishes its sweep
// on its own, and every call waits for it first.
struct EvolutionObject {
  std::shared_ptr<Evolution> evolution;
  std::shared_future<void> busy;

  Evolution& idle() {
    if (busy.valid()) {
      py::gil_scoped_release release;
      busy.wait();
    }
    return *evolution;
  }
};

std::shared_ptr<EvolutionObject> make_evolution(
    std::shared_ptr<Problem> problem, const SeedObject& seed, const std::string& strategy,
    std::optional<double> alpha, std::optional<double> beta, std::optional<double> tau,
    std::optional<int> max_sweeps, std::optional<double> tolerance,
    std::optional<std::uint64_t> random_seed) {
  const EvolutionOptions options{
      .strategy = strategy,
      .evolution = {.alpha = alpha,
                    .beta = beta,
                    .tau = tau,
                    .tolerance = tolerance,
                    .max_sweeps = max_sweeps,
                    .random_seed = random_seed.value_or(seed.random_seed)}};
  InterruptibleRun run;
  const CancelFlag* flag = run.flag();
  auto object = std::make_shared<EvolutionObject>();
  object->evolution = run.run([problem, labels = seed.seed, options, flag]() mutable {
    return std::make_shared<Evolution>(problem, std::move(labels), options,
                                       RunControl(Observer{}, flag));
  });
  return object;
}

double step(EvolutionObject& object, int n) {
  if (n < 0) throw UsageError("step: n must be >= 0");
  std::shared_ptr<Evolution> evolution = object.evolution;
  object.idle();
  InterruptibleRun run;
  const CancelFlag* flag = run.flag();
  try {
    return run.run([evolution, flag, n] {
      const RunControl control(Observer{}, flag);
      for (int i = 0; i < n; ++i) evolution->step(control);
      return evolution->error();
    });
  } catch (...) {
    object.busy = run.finished();
    throw;
  }
}

py::dict annealing_dict(const AnnealingOptions& a) {
  py::dict d;
  d["stall_sweeps"] = a.stall_sweeps;
  d["stall_improvement"] = a.stall_improvement;
  d["alpha_factor"] = a.alpha_factor;
  d["beta_factor"] = a.beta_factor;
  d["max_anneals"] = a.max_anneals;
  return d;
}

py::dict schedule_dict(const ScheduleSettings& s) {
  py::dict d;
  d["annealing"] = annealing_dict(s.annealing);
  d["alpha"] = s.alpha;
  d["beta"] = s.beta;
  d["tolerance"] = s.tolerance;
  d["max_steps"] = s.max_steps;
  d["smoothing_steps"] = s.smoothing_steps;
  d["subdivision_interval"] = s.subdivision_interval;
  return d;
}

void bind_schedule(py::module_& m) {
  const AnnealingOptions defaults;
  py::class_<AnnealingSchedule>(m, "AnnealingSchedule", R"doc(
The annealing schedule both evolutions follow (paper section 5: alpha and beta decreased "at a
rate relative to the change in error"): a step that improves on the best error by less than
stall_improvement (relative) counts as stalled; after stall_sweeps stalled steps in a row alpha
and beta are multiplied by their factors, until a stall follows max_anneals anneals.

AnnealingSchedule(alpha, beta, error, **Evolution.schedule["annealing"]) is the built-in one.)doc")
      .def(py::init([](double alpha, double beta, double error, int stall_sweeps,
                       double stall_improvement, double alpha_factor, double beta_factor,
                       int max_anneals) {
             return AnnealingSchedule({.stall_sweeps = stall_sweeps,
                                       .stall_improvement = stall_improvement,
                                       .alpha_factor = alpha_factor,
                                       .beta_factor = beta_factor,
                                       .max_anneals = max_anneals},
                                      alpha, beta, error);
           }),
           py::arg("alpha"), py::arg("beta"), py::arg("error"), py::kw_only(),
           py::arg("stall_sweeps") = defaults.stall_sweeps,
           py::arg("stall_improvement") = defaults.stall_improvement,
           py::arg("alpha_factor") = defaults.alpha_factor,
           py::arg("beta_factor") = defaults.beta_factor,
           py::arg("max_anneals") = defaults.max_anneals)
      .def("next", &AnnealingSchedule::next, py::arg("error"),
           "Judges a step that ended with `error`: True to go on, False when the last anneal "
           "stalled.")
      .def("restart_from", &AnnealingSchedule::restart_from, py::arg("error"),
           "Takes `error` as the best so far without judging the step (the explicit "
           "strategy's smoothing-only start).")
      .def_property_readonly("alpha", &AnnealingSchedule::alpha)
      .def_property_readonly("beta", &AnnealingSchedule::beta)
      .def_property_readonly("best", &AnnealingSchedule::best);
}

}  // namespace

void bind_evolution(py::module_& m) {
  bind_schedule(m);
  py::class_<EvolutionObject, std::shared_ptr<EvolutionObject>>(m, "Evolution", R"doc(
An evolution stepped by the caller: the explicit strategy's active interface (paper section 5)
or the level set, from a vamir.Seed, with alpha, beta (and the explicit strategy's tau) writable
between steps, so that a script can run its own annealing schedule.

Evolution(problem, seed, strategy="explicit", *, alpha=None, beta=None, tau=None,
          max_sweeps=None, tolerance=None, random_seed=None)

The options are vamir.reconstruct's (None: the strategy's defaults); random_seed defaults to
the Seed's, as in vamir.reconstruct. `schedule` describes the built-in schedule; a script that
follows it gets vamir.reconstruct's mesh bit for bit:

  s = vamir.AnnealingSchedule(ev.alpha, ev.beta, ev.error(), **ev.schedule["annealing"])
  while ev.steps < ev.schedule["max_steps"] and s.best > ev.schedule["tolerance"]:
      smoothing = ev.steps < ev.schedule["smoothing_steps"]
      ev.alpha, ev.beta = s.alpha, (0.0 if smoothing else s.beta)
      e = ev.step()
      if smoothing: s.restart_from(e)
      elif e <= ev.schedule["tolerance"] or not s.next(e): break
)doc")
      .def(py::init(&make_evolution), py::arg("problem"), py::arg("seed"),
           py::arg("strategy") = "explicit", py::kw_only(), py::arg("alpha") = py::none(),
           py::arg("beta") = py::none(), py::arg("tau") = py::none(),
           py::arg("max_sweeps") = py::none(), py::arg("tolerance") = py::none(),
           py::arg("random_seed") = py::none())
      .def("step", &step, py::arg("n") = 1,
           "Runs n sweeps (level set: steps) with the current weights, the GIL released and "
           "Ctrl-C raising KeyboardInterrupt; returns error().")
      .def(
          "error", [](EvolutionObject& o) { return o.idle().error(); },
          "The paper's E from the evolution's own volumes (fraction units); vamir.score of "
          "mesh() gives the metric's.")
      .def(
          "mesh", [](EvolutionObject& o) { return wrap_mesh(o.idle().mesh()); },
          "The current interface mesh (a vamir.Reconstruction, a copy).")
      .def_property_readonly(
          "steps", [](EvolutionObject& o) { return o.idle().steps(); },
          "Sweeps (steps) run so far.")
      .def_property_readonly("strategy", [](EvolutionObject& o) { return o.idle().strategy(); })
      .def_property(
          "alpha", [](EvolutionObject& o) { return o.idle().alpha(); },
          [](EvolutionObject& o, double a) { o.idle().set_alpha(a); },
          "Weight of the smoothing force, used by the next steps (>= 0).")
      .def_property(
          "beta", [](EvolutionObject& o) { return o.idle().beta(); },
          [](EvolutionObject& o, double b) { o.idle().set_beta(b); },
          "Weight of the volume force, used by the next steps (>= 0).")
      .def_property(
          "tau", [](EvolutionObject& o) { return o.idle().tau(); },
          [](EvolutionObject& o, double t) { o.idle().set_tau(t); },
          "Explicit: the subdivision threshold of the passes to come (the mesh meets it from "
          "the next pass, every schedule['subdivision_interval'] steps); the mesh, its volumes "
          "and the step count, which keys every sweep's random choices, are kept, so a change "
          "undone before that pass changes nothing. Level set: None.")
      .def_property_readonly(
          "schedule", [](EvolutionObject& o) { return schedule_dict(o.idle().schedule()); },
          "The built-in schedule: annealing (AnnealingSchedule's keywords), "
          "the initial alpha and beta, tolerance, max_steps, smoothing_steps, and "
          "subdivision_interval (explicit: steps between subdivision passes; level set: 0).");
}

}  // namespace vamir::python
