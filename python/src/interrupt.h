#pragma once
// Long runs from Python: the work runs on a worker thread with the GIL released; Ctrl-C (SIGINT)
// sets the run's cancellation flag, which the strategies check after every sweep and inside
// their long stages (strategy/strategy.h, RunControl), and the call raises KeyboardInterrupt at
// once: a stage between two checks (a sweep, a coarsening pass) may take seconds on a large
// grid, so the worker is left to stop at its next check on its own, owning everything it uses.
// A progress callback runs with the GIL re-acquired, never after the call has returned.
#include <pybind11/pybind11.h>

#include <chrono>
#include <exception>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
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

  /// The flag the work must pass to the library; it outlives this object.
  const CancelFlag* flag() const { return &shared_->cancel; }
  /// Calls the progress callback with the GIL while the call is on; empty when there is none.
  Observer observer() const;

  /// Runs `work` on a worker thread, without the GIL and with SIGINT setting the flag. `work`
  /// must own (or share) everything it touches, since after Ctrl-C it finishes on its own.
  /// When the run was cancelled, raises what the progress callback raised or, for Ctrl-C,
  /// KeyboardInterrupt (Python's own SIGINT handler runs, so signal.signal is honoured).
  /// \throw py::error_already_set as described; whatever `work` throws otherwise.
  template <class Work>
  auto run(Work work) -> decltype(work()) {
    using Result = decltype(work());
    auto promise = std::make_shared<std::promise<Result>>();
    std::future<Result> result = promise->get_future();
    std::promise<void> exited;
    finished_ = exited.get_future().share();
    std::thread([work = std::move(work), promise, exited = std::move(exited),
                 keep = shared_]() mutable {  // keep: the flag the work checks
      try {
        if constexpr (std::is_void_v<Result>) {
          work();
          promise->set_value();
        } else {
          promise->set_value(work());
        }
      } catch (...) {
        promise->set_exception(std::current_exception());
      }
      exited.set_value();
    })
        .detach();
    SigintScope scope(&shared_->cancel);
    if (!wait(result)) raise_cancelled();
    try {
      return result.get();
    } catch (const Cancelled&) {
      raise_cancelled();
    }
  }

  /// Ready once the worker of the last run has exited (at once unless it was abandoned).
  std::shared_future<void> finished() const { return finished_; }

 private:
  struct Shared {
    CancelFlag cancel{false};
    std::mutex mutex;       // held while the callback runs, and to mark the call returned
    bool returned = false;  // the call has returned: the worker calls nothing more
    std::exception_ptr callback_error;
  };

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

  // Waits without the GIL until `result` is ready (true) or the flag is set (false, and the
  // worker is abandoned).
  template <class Result>
  bool wait(std::future<Result>& result) {
    py::gil_scoped_release release;
    while (result.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      if (shared_->cancel.load()) {
        std::lock_guard lock(shared_->mutex);
        shared_->returned = true;
        return false;
      }
    }
    return true;
  }

  [[noreturn]] void raise_cancelled();

  py::object progress_;
  std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
  std::shared_future<void> finished_;
};

}  // namespace vamir::python
