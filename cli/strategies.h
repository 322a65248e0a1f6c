#pragma once
// The CLI's registry of every strategy: the paper's method, the level-set evolution and the
// baselines, registered by explicit calls.
#include <string>

#include "vamir/strategy/strategy.h"

namespace vamir::cli {

struct RegistryOptions {
  std::string save_levelsets;  ///< levelset: write the final level sets here (.vdb) when not empty
};

StrategyRegistry strategy_registry(const RegistryOptions& options = {});

}  // namespace vamir::cli
