#pragma once
// The strategy interface and its registry (docs/ARCHITECTURE.md, "The strategy interface"):
// every evolution strategy takes the same Problem and Seed and returns the same Reconstruction,
// so the CLI and the comparison code never switch on types.
#include <atomic>
#include <concepts>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vamir/error.h"
#include "vamir/problem.h"
#include "vamir/reconstruction.h"
#include "vamir/topology/seed.h"

namespace vamir::inline strategy {

/// One point of a convergence curve: the strategy's own estimate of the paper's E after a sweep.
/// It comes from the strategy's bookkeeping and serves progress display only; reports take their
/// numbers from the metric (score.h).
struct TracePoint {
  int sweep = 0;
  double error = 0;  ///< fraction units (0.01 = 1% of a cell's volume)
};

/// Receives one TracePoint per iteration (sweep) while a strategy runs: progress bars, curves.
/// May be empty. Called from the thread that called evolve.
using Observer = std::function<void(const TracePoint&)>;

/// A flag that another thread or a signal handler sets to stop a run (lock-free, so a signal
/// handler may set it).
using CancelFlag = std::atomic<bool>;

/// \throw Cancelled when `flag` is given and set.
inline void throw_if_cancelled(const CancelFlag* flag) {
  if (flag && flag->load(std::memory_order_relaxed)) throw Cancelled();
}

/// What a running strategy reports to and is stopped by, in the manner of OpenVDB's
/// interrupters: an observer of every sweep and a cancellation flag, which the strategy checks
/// after every sweep and inside its long stages (seed-mesh coarsening, subdivision, extraction),
/// so that a set flag stops it within a fraction of a second by throwing Cancelled.
struct RunControl {
  Observer observer;                   ///< may be empty
  const CancelFlag* cancel = nullptr;  ///< may be null

  RunControl() = default;
  RunControl(Observer o, const CancelFlag* flag = nullptr) : observer(std::move(o)), cancel(flag) {}
  template <class F>
    requires std::invocable<F&, const TracePoint&> && (!std::same_as<std::decay_t<F>, Observer>)
  RunControl(F&& f) : observer(std::forward<F>(f)) {}

  /// \throw Cancelled when the flag is set.
  void check() const { throw_if_cancelled(cancel); }
  /// The observer, then the check.
  void report(const TracePoint& point) const {
    if (observer) observer(point);
    check();
  }
};

/// A named list of parameter values, echoed into reports.
using ParameterList = std::vector<std::pair<std::string, double>>;

/// The value named `name` in `parameters`, if there is one.
inline std::optional<double> find_parameter(const ParameterList& parameters,
                                            const std::string& name) {
  for (const auto& [key, value] : parameters)
    if (key == name) return value;
  return std::nullopt;
}

struct StrategyResult {
  Reconstruction reconstruction;
  int iterations = 0;                 ///< sweeps run
  std::vector<TracePoint> trace;      ///< one per sweep, from the strategy's own bookkeeping
  std::vector<std::pair<std::string, double>> stage_seconds;  ///< wall time per internal stage
};

/// The parameters the CLI binds to, common to all strategies. An unset optional means "the
/// strategy's own default": each strategy maps these onto its own options struct, whose fields
/// carry the documented defaults (one place per strategy).
struct EvolutionParameters {
  std::optional<double> alpha;      ///< weight of the internal (smoothing) force
  std::optional<double> beta;       ///< weight of the external (volume) force
  std::optional<double> tau;        ///< subdivision threshold (paper section 5), cell units
  std::optional<double> tolerance;  ///< stop when the error estimate reaches this (fraction units)
  std::optional<int> max_sweeps;    ///< cap on iterations
  std::uint64_t random_seed = 1;    ///< seed of the strategy's random choices
};

/// Checks the parameters that are set, before any strategy reads them: alpha, beta and tolerance
/// finite and >= 0, tau finite and >= min_tau (limits.h), max_sweeps >= 0.
/// \throw UsageError naming the parameter and its value.
void check_parameters(const EvolutionParameters& parameters);

/// An evolution strategy: seed labels in, explicit interface mesh out.
class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual std::string name() const = 0;
  /// \pre seed was computed from problem (same grid). Deterministic for given parameters and
  /// random seed, whatever the thread count. \throw UsageError on parameters the strategy rejects;
  /// Cancelled when control.cancel is set.
  virtual StrategyResult evolve(const Problem& problem, const Seed& seed,
                                const RunControl& control = {}) const = 0;
  /// The effective parameter values (defaults filled in), for reports.
  virtual ParameterList parameters() const = 0;
};

using StrategyFactory = std::function<std::unique_ptr<Strategy>(const EvolutionParameters&)>;

/// Names to factories. Filled by explicit calls (register_*_strategy functions), never by static
/// initialization.
class StrategyRegistry {
 public:
  /// \throw UsageError when `name` is empty or already registered.
  void add(const std::string& name, StrategyFactory factory);
  /// A strategy built from `parameters`.
  /// \throw UsageError on an unknown name, listing the known ones; whatever the factory throws for
  /// bad parameters.
  std::unique_ptr<Strategy> create(const std::string& name,
                                   const EvolutionParameters& parameters = {}) const;
  bool contains(const std::string& name) const;
  /// Registered names in registration order.
  std::vector<std::string> names() const;

 private:
  std::vector<std::pair<std::string, StrategyFactory>> entries_;
};

}  // namespace vamir::strategy
