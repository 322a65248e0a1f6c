#include "strategies.h"

#include "vamir/mesh/explicit_strategy.h"

namespace vamir::cli {

StrategyRegistry strategy_registry() {
  StrategyRegistry registry;
  mesh::register_explicit_strategy(registry);
  return registry;
}

}  // namespace vamir::cli
