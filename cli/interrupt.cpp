#include "interrupt.h"

#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <string>
#include <thread>

#include "vamir/output_transaction.h"

namespace vamir::cli {
namespace {

CancelFlag interrupted{false};
std::atomic<bool> flag_is_read{false};
std::atomic<bool> printed{false};

[[noreturn]] void end_now() {
  remove_temporary_outputs();
  print_interrupted("unfinished outputs removed");
  _exit(130);
}

void watch(sigset_t signals) {
  for (;;) {
    int signal = 0;
    if (sigwait(&signals, &signal) != 0) continue;
    if (flag_is_read.load() && !interrupted.exchange(true)) continue;
    end_now();
  }
}

}  // namespace

void watch_interrupts() {
  sigset_t signals;
  sigemptyset(&signals);
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    if (sigaction(signal, nullptr, &current) == 0 && current.sa_handler != SIG_IGN)
      sigaddset(&signals, signal);
  }
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread(watch, signals).detach();
}

const CancelFlag* interrupt_flag() {
  flag_is_read = true;
  return &interrupted;
}

void print_interrupted(const char* consequence) {
  if (printed.exchange(true)) return;
  const std::string line = std::string("vamir: interrupted; ") + consequence + "\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
}

}  // namespace vamir::cli
