#include "strategies.h"

#include "vamir/baseline_isosurface.h"
#include "vamir/baseline_plic.h"
#include "vamir/mesh/baseline_discrete.h"
#include "vamir/mesh/explicit_strategy.h"

namespace vamir::cli {

StrategyRegistry strategy_registry() {
  StrategyRegistry registry;
  mesh::register_explicit_strategy(registry);
  register_plic_strategy(registry);
  register_isosurface_strategies(registry);
  mesh::register_discrete_strategy(registry);
  return registry;
}

}  // namespace vamir::cli
