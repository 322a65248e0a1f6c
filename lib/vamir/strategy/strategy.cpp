#include "vamir/strategy/strategy.h"

#include "vamir/error.h"

namespace vamir::inline strategy {

void StrategyRegistry::add(const std::string& name, StrategyFactory factory) {
  if (name.empty()) throw UsageError("A strategy needs a non-empty name.");
  if (contains(name)) throw UsageError("The strategy '" + name + "' is registered twice.");
  entries_.emplace_back(name, std::move(factory));
}

std::unique_ptr<Strategy> StrategyRegistry::create(const std::string& name,
                                                   const EvolutionParameters& parameters) const {
  for (const auto& [known, factory] : entries_)
    if (known == name) return factory(parameters);
  const std::string list = comma_list(names());
  throw UsageError("Unknown strategy '" + name + "' (known: " + (list.empty() ? "none" : list) +
                   ").");
}

bool StrategyRegistry::contains(const std::string& name) const {
  for (const auto& entry : entries_)
    if (entry.first == name) return true;
  return false;
}

std::vector<std::string> StrategyRegistry::names() const {
  std::vector<std::string> result;
  for (const auto& entry : entries_) result.push_back(entry.first);
  return result;
}

}  // namespace vamir::strategy
