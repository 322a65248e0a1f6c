// The strategy registry: names to factories, unknown names rejected with the known ones listed.
#include "vamir/strategy/strategy.h"

#include <gtest/gtest.h>

#include "vamir/error.h"
#include "vamir/mesh/explicit_strategy.h"

namespace vamir {
namespace {

StrategyRegistry registry_with_explicit() {
  StrategyRegistry registry;
  mesh::register_explicit_strategy(registry);
  return registry;
}

TEST(StrategyRegistry, CreatesTheExplicitStrategy) {
  const StrategyRegistry registry = registry_with_explicit();
  EXPECT_EQ(registry.names(), std::vector<std::string>{"explicit"});
  const auto strategy = registry.create("explicit");
  EXPECT_EQ(strategy->name(), "explicit");
}

TEST(StrategyRegistry, RejectsUnknownNamesListingTheKnownOnes) {
  StrategyRegistry registry = registry_with_explicit();
  registry.add("other", [](const EvolutionParameters& p) { return std::make_unique<mesh::ExplicitStrategy>(p); });
  try {
    registry.create("levelsett");
    FAIL() << "no exception";
  } catch (const UsageError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("levelsett"), std::string::npos);
    EXPECT_NE(message.find("explicit, other"), std::string::npos);
  }
  EXPECT_THROW(registry.add("explicit", {}), UsageError);
}

TEST(ExplicitStrategy, MapsCommonParametersOntoItsOptions) {
  EvolutionParameters p;
  p.alpha = 0.2;
  p.max_sweeps = 7;
  p.random_seed = 9;
  const mesh::ActiveInterfaceOptions o = mesh::explicit_options(p);
  const mesh::ActiveInterfaceOptions defaults;
  EXPECT_EQ(o.alpha, 0.2);
  EXPECT_DOUBLE_EQ(o.beta / o.alpha, defaults.beta / defaults.alpha);
  EXPECT_EQ(o.max_sweeps, 7);
  EXPECT_EQ(o.random_seed, 9u);
  EXPECT_EQ(o.tau, defaults.tau);
  p.tau = -1;
  EXPECT_THROW(mesh::explicit_options(p), UsageError);
  const mesh::ExplicitStrategy s(EvolutionParameters{});
  bool echoed_alpha = false;
  for (const auto& [name, value] : s.parameters()) echoed_alpha = echoed_alpha || (name == "alpha" && value == defaults.alpha);
  EXPECT_TRUE(echoed_alpha);
}

}  // namespace
}  // namespace vamir
