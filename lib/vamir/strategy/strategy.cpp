#include "vamir/strategy/strategy.h"

#include <cmath>
#include <sstream>

#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir::inline strategy {
namespace {

void require(const std::optional<double>& value, const char* name, double least, const char* rule) {
  if (!value || (std::isfinite(*value) && *value >= least)) return;
  std::ostringstream msg;
  msg << name << " is " << *value << "; it must be " << rule;
  throw UsageError(msg.str());
}

}  // namespace

void check_parameters(const EvolutionParameters& p) {
  require(p.alpha, "alpha", 0, "a finite number >= 0");
  require(p.beta, "beta", 0, "a finite number >= 0");
  require(p.tolerance, "the tolerance", 0, "a finite number >= 0");
  require(p.tau, "tau", min_tau,
          "a finite number >= 0.001 (smaller thresholds split faces without useful end)");
  if (p.max_sweeps && *p.max_sweeps < 0)
    throw UsageError("max_sweeps is " + std::to_string(*p.max_sweeps) + "; it must be >= 0");
}

void StrategyRegistry::add(const std::string& name, StrategyFactory factory) {
  if (name.empty()) throw UsageError("A strategy needs a non-empty name.");
  if (contains(name)) throw UsageError("The strategy '" + name + "' is registered twice.");
  entries_.emplace_back(name, std::move(factory));
}

std::unique_ptr<Strategy> StrategyRegistry::create(const std::string& name,
                                                   const EvolutionParameters& parameters) const {
  check_parameters(parameters);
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
