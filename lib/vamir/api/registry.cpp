#include "vamir/api/registry.h"

#include "vamir/baselines/discrete.h"
#include "vamir/baselines/isosurface.h"
#include "vamir/baselines/plic.h"
#include "vamir/levelset/levelset_strategy.h"
#include "vamir/mesh/explicit_strategy.h"

namespace vamir::inline api {

StrategyRegistry default_registry(const RegistryOptions& options) {
  StrategyRegistry registry;
  mesh::register_explicit_strategy(registry);
  levelset::LevelSetOptions levelset_defaults;
  levelset_defaults.save_path = options.save_levelsets;
  levelset::register_levelset_strategy(registry, levelset_defaults);
  register_plic_strategy(registry);
  register_isosurface_strategies(registry);
  register_discrete_strategy(registry);
  return registry;
}

}  // namespace vamir::api
