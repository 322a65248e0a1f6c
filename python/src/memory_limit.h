#pragma once
// The `max_memory` keyword of every reading, generating and reconstructing call, as the CLI's
// --max-memory: bytes, or None for the library's default (budget.h: default_memory_share of the
// available memory).
#include <cstdint>
#include <optional>
#include <string>

#include "vamir/budget.h"
#include "vamir/error.h"

namespace vamir::python {

/// The limit `max_memory` names; None: MemoryLimit{} (default_memory_limit()).
/// \throw UsageError unless max_memory is None or a number of bytes in [1, 2^62).
inline MemoryLimit memory_limit(std::optional<std::int64_t> max_memory) {
  if (!max_memory) return {};
  if (*max_memory < 1 || *max_memory >= std::int64_t(1) << 62)
    throw UsageError("max_memory " + std::to_string(*max_memory) +
                     ": expected a number of bytes, at least 1 and below 2^62 (or None)");
  return {.bytes = *max_memory};
}

}  // namespace vamir::python
