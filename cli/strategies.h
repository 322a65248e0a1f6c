#pragma once
// The full strategy registry the commands use: every strategy vamir knows, registered by explicit
// calls (no static initialization).
#include "vamir/strategy.h"

namespace vamir::cli {

/// "explicit" first, then the others as they are added.
StrategyRegistry strategy_registry();

}  // namespace vamir::cli
