#pragma once
// `vamir compare`'s table: one row per strategy, every figure from the metric, and a legend.
#include <ostream>
#include <string>

#include "vamir/strategy/compare.h"

namespace vamir::cli {

void print_comparison_table(std::ostream& out, const Comparison& comparison,
                            const std::string& input);

}  // namespace vamir::cli
