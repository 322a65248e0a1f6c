#pragma once
// Ctrl-C and SIGTERM as the facade's cancellation flag: the first signal sets the flag, so the
// run stops at its next check (between sweeps) and exits 130 with no output written; a second
// one ends the process at once.
#include "vamir/strategy/strategy.h"

namespace vamir::cli {

/// The flag, with the handlers of SIGINT and SIGTERM installed on the first call.
const CancelFlag* interrupt_flag();

}  // namespace vamir::cli
