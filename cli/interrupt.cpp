#include "interrupt.h"

#include <unistd.h>

#include <csignal>

namespace vamir::cli {
namespace {

CancelFlag interrupted{false};
static_assert(CancelFlag::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void on_signal(int) {
  if (interrupted.exchange(true)) _exit(130);
}

}  // namespace

const CancelFlag* interrupt_flag() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
  return &interrupted;
}

}  // namespace vamir::cli
