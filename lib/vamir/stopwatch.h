#pragma once
// Wall time of the stages of a run, for reports.
#include <chrono>

namespace vamir {

class Stopwatch {
 public:
  /// Seconds since the last lap (or since construction), and starts the next lap.
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace vamir
