#pragma once
// Options whose values CLI11 would take too loosely: --seed (CLI11 reads "-1" into an unsigned
// integer as 2^64 - 1 and saturates values beyond 2^64) and --max-memory (a size with a unit).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "vamir/budget.h"

namespace vamir::cli {

/// Adds --seed to `command`, bound to `seed`: a decimal integer in [0, 2^64 - 1], anything else
/// (a sign, a fraction, overflow) a usage error naming the option.
void add_seed_option(CLI::App* command, std::uint64_t& seed, const std::string& description);

/// Adds --max-memory SIZE to `command`, bound to limit.bytes (budget.h: parse_memory_size).
void add_memory_option(CLI::App* command, MemoryLimit& limit);

}  // namespace vamir::cli
