#pragma once
// The memory budget: a run's peak memory estimated from declared sizes before anything is
// allocated, and refused above a limit (docs/ARCHITECTURE.md, "The budget").
#include <cstdint>
#include <string>
#include <string_view>

namespace vamir {

/// Share of the machine's available memory (MemAvailable of /proc/meminfo) a run may plan to use
/// when no limit is given: the rest stays for the page cache and the other programs.
inline constexpr double default_memory_share = 0.8;
/// The limit used where /proc/meminfo cannot be read (not Linux): 4 GiB.
inline constexpr std::int64_t fallback_memory_limit = std::int64_t(4) << 30;

/// A memory limit and the run's cost per cell after reading, as a reader needs them.
struct MemoryLimit {
  /// Bytes the run may plan to hold at once; 0: default_memory_limit().
  std::int64_t bytes = 0;
  /// Bytes per cell the work after reading will add (the Seed, the mesh, the metric), charged when
  /// a file declares its grid, so that a run too large is refused before its data is read.
  std::int64_t bytes_per_cell_after = 0;
};

/// default_memory_share of MemAvailable, or fallback_memory_limit when it cannot be read.
std::int64_t default_memory_limit();

/// `limit.bytes`, or default_memory_limit() when it is 0.
std::int64_t limit_bytes(const MemoryLimit& limit);

/// A size such as "4G", "512M", "1.5G", "800K" or "1000000" (bytes): K, M, G and T are powers of
/// 1024, an optional trailing "B" or "iB" is allowed, letter case is ignored.
/// \throw UsageError naming `option` unless the size is a positive number of bytes below 2^62.
std::int64_t parse_memory_size(std::string_view text, std::string_view option = "--max-memory");

/// "512 MiB", "4.0 GiB": a size for messages.
std::string memory_text(std::int64_t bytes);

/// a * b, saturated at INT64_MAX for non-negative operands (an estimate never wraps around).
std::int64_t saturating_product(std::int64_t a, std::int64_t b);

/// The estimated peak memory of a run, charged as sizes are declared. Stateful because a reader
/// learns sizes one array at a time and they are all held together at the end.
class MemoryBudget {
 public:
  explicit MemoryBudget(const MemoryLimit& limit = {});

  /// Adds `bytes` to the estimate.
  /// \throw InputError "`source`: `what` brings the estimated peak memory to X, above the limit
  /// of Y (--max-memory)" when the estimate exceeds the limit.
  void charge(std::int64_t bytes, const std::string& source, const std::string& what);
  /// Charges cells x (reader_bytes_per_cell + the limit's bytes_per_cell_after).
  void charge_cells(std::int64_t cells, std::int64_t reader_bytes_per_cell,
                    const std::string& source);

  std::int64_t estimate() const { return estimate_; }
  std::int64_t limit() const { return limit_; }

 private:
  std::int64_t limit_;
  std::int64_t per_cell_after_;
  std::int64_t estimate_ = 0;
};

/// Throws as MemoryBudget::charge when `estimate` alone exceeds `limit`.
void check_memory(std::int64_t estimate, const MemoryLimit& limit, const std::string& source,
                  const std::string& what);

}  // namespace vamir
