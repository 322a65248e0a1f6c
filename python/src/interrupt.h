#pragma once
// Long runs from Python: the work runs with the GIL released, Ctrl-C (SIGINT) sets the run's
// cancellation flag, which the strategies check after every sweep and inside their long stages
// (strategy/strategy.h, RunControl), and a progress callback runs with the GIL re-acquired.
#include <pybind11/pybind11.h>

#include <exception>
#include <functional>
#include <utility>

#include "vamir/strategy/strategy.h"

namespace vamir::python {

namespace py = pybind11;

/// One interruptible call. Construct and call run() with the GIL held.
class InterruptibleRun {
 public:
  /// `progress`: None, or a callable progress(sweep: int, error: float); an exception it raises
  /// stops the run and propagates.
  explicit InterruptibleRun(py::object progress = py::none());

  const CancelFlag* flag() const { return &cancel_; }
  /// Calls the progress callback with the GIL; empty when there is none.
  Observer observer();

  /// Runs `work` without the GIL and with SIGINT setting the flag. When the run was cancelled,
  /// raises what the progress callback raised or, for Ctrl-C, KeyboardInterrupt (Python's own
  /// SIGINT handler runs, so a handler installed with signal.signal is honoured).
  /// \throw py::error_already_set as described; whatever `work` throws otherwise.
  template <class Work>
  auto run(Work&& work) -> decltype(work()) {
    SigintScope scope(&cancel_);
    try {
      py::gil_scoped_release release;
      return work();
    } catch (const Cancelled&) {
      raise_cancelled();
    }
  }

 private:
  // Installs the SIGINT handler while a run is on (nested and concurrent runs share it).
  class SigintScope {
   public:
    explicit SigintScope(CancelFlag* flag);
    ~SigintScope();
    SigintScope(const SigintScope&) = delete;
    SigintScope& operator=(const SigintScope&) = delete;

   private:
    int slot_ = -1;
  };

  [[noreturn]] void raise_cancelled();

  py::object progress_;
  CancelFlag cancel_{false};
  std::exception_ptr callback_error_;
};

}  // namespace vamir::python
