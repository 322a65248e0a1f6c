#pragma once
// The annealing schedule both evolutions follow. Paper section 5: keep alpha proportional to
// beta "and then monotonically decrease alpha and beta at a rate relative to the change in error
// until the material interfaces converge", as in simulated annealing. Here: after every sweep the
// error is judged; a sweep that improves on the best error by less than a relative margin counts
// as stalled, and after a run of stalled sweeps the weights are annealed, until a stall follows
// the last anneal.
#include <algorithm>

namespace vamir::inline strategy {

struct AnnealingOptions {
  int stall_sweeps = 4;            ///< stalled sweeps in a row that trigger an anneal
  double stall_improvement = 0;    ///< a sweep improves when e < best * (1 - this)
  double alpha_factor = 1;         ///< alpha's factor per anneal
  double beta_factor = 1;          ///< beta's factor per anneal
  int max_anneals = 0;             ///< the run stops when a stall follows this many anneals
};

class AnnealingSchedule {
 public:
  AnnealingSchedule(const AnnealingOptions& options, double alpha, double beta, double error)
      : options_(options), alpha_(alpha), beta_(beta), best_(error) {}

  /// Judges a sweep that ended with `error`: true to go on, false when the last anneal stalled.
  bool next(double error) {
    if (error < best_ * (1 - options_.stall_improvement)) {
      best_ = error;
      stalled_ = 0;
    } else if (++stalled_ >= options_.stall_sweeps) {
      if (anneals_++ == options_.max_anneals) return false;
      alpha_ *= options_.alpha_factor;
      beta_ *= options_.beta_factor;
      best_ = std::min(best_, error);
      stalled_ = 0;
    }
    return true;
  }

  /// Takes `error` as the best so far without judging the sweep (sweeps the schedule does not
  /// govern, such as the explicit strategy's smoothing-only start).
  void restart_from(double error) { best_ = error; }

  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  double best() const { return best_; }

 private:
  AnnealingOptions options_;
  double alpha_, beta_, best_;
  int stalled_ = 0, anneals_ = 0;
};

}  // namespace vamir::strategy
