#pragma once
// A progress bar on stderr with the strategy's current error estimate, drawn only when stderr is
// a terminal (a pipeline's log stays clean).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "vamir/strategy/strategy.h"

namespace vamir::cli {

class ProgressBar {
 public:
  explicit ProgressBar(int total) : total_(total), enabled_(isatty(STDERR_FILENO) != 0) {}
  void operator()(const TracePoint& t) const {
    if (!enabled_) return;
    constexpr int width = 30;
    const int filled = total_ > 0 ? std::min(width, t.sweep * width / total_) : 0;
    std::fprintf(stderr, "\r[%s%s] sweep %d/%d  E ~ %.4f%% ", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), t.sweep, total_, 100 * t.error);
    std::fflush(stderr);
  }
  void finish() const {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  int total_;
  bool enabled_;
};

}  // namespace vamir::cli
