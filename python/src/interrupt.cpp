#include "interrupt.h"

#include <csignal>

namespace vamir::python {
namespace {

// The flags of the runs in progress; the signal handler sets them all, lock-free.
constexpr int max_runs = 64;
std::atomic<CancelFlag*> running[max_runs];
static_assert(std::atomic<CancelFlag*>::is_always_lock_free && CancelFlag::is_always_lock_free,
              "the flags are set from a signal handler");

// The handler that was there before the first run (Python's own), restored after the last. The
// count changes with the GIL held, so installs and restores are serialized.
int active_runs = 0;
struct sigaction previous {};
bool installed = false;

extern "C" void on_sigint(int signal, siginfo_t* info, void* context) {
  for (auto& slot : running)
    if (CancelFlag* flag = slot.load()) flag->store(true);
  // Python's handler marks the signal, so that its SIGINT handler runs once the GIL is back.
  if (previous.sa_flags & SA_SIGINFO) {
    if (previous.sa_sigaction) previous.sa_sigaction(signal, info, context);
  } else if (previous.sa_handler != SIG_DFL && previous.sa_handler != SIG_IGN) {
    previous.sa_handler(signal);
  }
}

void install_handler() {
  struct sigaction current {};
  sigaction(SIGINT, nullptr, &current);
  // A process that ignores SIGINT, or that Python does not handle it in, keeps its disposition.
  if (!(current.sa_flags & SA_SIGINFO) &&
      (current.sa_handler == SIG_IGN || current.sa_handler == SIG_DFL))
    return;
  struct sigaction action {};
  action.sa_sigaction = on_sigint;
  action.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&action.sa_mask);
  previous = current;
  installed = sigaction(SIGINT, &action, nullptr) == 0;
}

void restore_handler() {
  if (installed) sigaction(SIGINT, &previous, nullptr);
  installed = false;
}

}  // namespace

InterruptibleRun::InterruptibleRun(py::object progress) : progress_(std::move(progress)) {
  std::promise<void> ready;
  ready.set_value();
  finished_ = ready.get_future().share();
}

Observer InterruptibleRun::observer() const {
  if (progress_.is_none()) return {};
  // The callable stays alive while the call is on; after it returned it is not touched.
  PyObject* callable = progress_.ptr();
  return [shared = shared_, callable](const TracePoint& point) {
    std::lock_guard lock(shared->mutex);
    if (shared->returned || shared->callback_error) return;
    py::gil_scoped_acquire gil;
    try {
      const py::handle function(callable);
      function(point.sweep, point.error);
    } catch (...) {
      shared->callback_error = std::current_exception();
      shared->cancel.store(true);
    }
  };
}

InterruptibleRun::SigintScope::SigintScope(CancelFlag* flag) {
  if (active_runs++ == 0) install_handler();
  for (int s = 0; s < max_runs; ++s) {
    CancelFlag* empty = nullptr;
    if (running[s].compare_exchange_strong(empty, flag)) {
      slot_ = s;
      break;
    }
  }
}

InterruptibleRun::SigintScope::~SigintScope() {
  if (slot_ >= 0) running[slot_].store(nullptr);
  if (--active_runs == 0) restore_handler();
}

void InterruptibleRun::raise_cancelled() {
  std::exception_ptr callback_error;
  {
    py::gil_scoped_release release;  // the worker may hold the mutex while it waits for the GIL
    std::lock_guard lock(shared_->mutex);
    shared_->returned = true;
    callback_error = shared_->callback_error;
  }
  if (callback_error) std::rethrow_exception(callback_error);
  // Python's SIGINT handler raises KeyboardInterrupt (or does what the script installed).
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted");
  throw py::error_already_set();
}

}  // namespace vamir::python
