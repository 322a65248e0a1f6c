#pragma once
// The registry of every strategy vamir has: the paper's method, the level-set evolution and the
// baselines, registered by explicit calls (strategy/strategy.h).
#include <string>

#include "vamir/strategy/strategy.h"

namespace vamir::inline api {

struct RegistryOptions {
  std::string save_levelsets;  ///< levelset: write the final level sets here (.vdb) when not empty
};

/// `explicit`, `levelset`, `plic`, `isosurface`, `isosurface-iterated`, `discrete`, in that order.
StrategyRegistry default_registry(const RegistryOptions& options = {});

}  // namespace vamir::api
