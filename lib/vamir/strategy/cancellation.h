#pragma once
// Cancellation between the steps of a run: a flag that another thread (or a signal handler) sets,
// checked by the pipeline between its stages and by the strategies' observers after every sweep.
#include <atomic>

#include "vamir/error.h"
#include "vamir/strategy/strategy.h"

namespace vamir::inline strategy {

/// A flag that may be set from a signal handler (std::atomic<bool> is lock-free here).
using CancelFlag = std::atomic<bool>;

/// \throw Cancelled when `flag` is given and set.
inline void throw_if_cancelled(const CancelFlag* flag) {
  if (flag && flag->load(std::memory_order_relaxed)) throw Cancelled();
}

/// `observer` (may be empty), then a check of `flag` after every sweep: a strategy's evolve stops
/// at the end of the sweep in which the flag was set, by throwing Cancelled out of it.
inline Observer cancellable(Observer observer, const CancelFlag* flag) {
  if (!flag) return observer;
  return [observer = std::move(observer), flag](const TracePoint& point) {
    if (observer) observer(point);
    throw_if_cancelled(flag);
  };
}

}  // namespace vamir::strategy
