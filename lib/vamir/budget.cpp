#include "vamir/budget.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "vamir/error.h"

namespace vamir {
namespace {

constexpr std::int64_t max_size = std::int64_t(1) << 62;

// MemAvailable (kB) of /proc/meminfo: the kernel's estimate of what can be allocated without
// swapping (Documentation/filesystems/proc.rst), better than MemFree, which ignores the cache.
std::int64_t available_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::int64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return 0;
}

int suffix_power(std::string_view suffix) {
  std::string s;
  for (char c : suffix) s += char(std::tolower(static_cast<unsigned char>(c)));
  if (s.ends_with("ib"))
    s.resize(s.size() - 2);
  else if (s.size() > 1 && s.ends_with("b"))
    s.resize(s.size() - 1);
  else if (s == "b")
    s.clear();
  if (s.empty()) return 0;
  if (s.size() != 1) return -1;
  switch (s[0]) {
    case 'k':
      return 1;
    case 'm':
      return 2;
    case 'g':
      return 3;
    case 't':
      return 4;
    default:
      return -1;
  }
}

}  // namespace

std::int64_t default_memory_limit() {
  const std::int64_t available = available_bytes();
  if (available <= 0) return fallback_memory_limit;
  return std::int64_t(double(available) * default_memory_share);
}

std::int64_t limit_bytes(const MemoryLimit& limit) {
  return limit.bytes > 0 ? limit.bytes : default_memory_limit();
}

std::int64_t parse_memory_size(std::string_view text, std::string_view option) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  const int power =
      ec == std::errc() ? suffix_power(text.substr(std::size_t(end - text.data()))) : -1;
  const double bytes = power >= 0 ? value * std::pow(1024.0, power) : 0;
  if (power < 0 || !(bytes >= 1) || !(bytes < double(max_size)))
    throw UsageError(std::string(option) + " " + std::string(text) +
                     ": expected a size such as 4G, 512M or 1000000 (bytes), at least 1 byte "
                     "and below 2^62");
  return std::int64_t(bytes);
}

std::string memory_text(std::int64_t bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = double(bytes);
  int u = 0;
  while (v >= 1024 && u < 6) v /= 1024, ++u;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(u == 0 || v >= 100 ? 0 : 1);
  s << v << " " << units[u];
  return s.str();
}

std::int64_t saturating_product(std::int64_t a, std::int64_t b) {
  if (a <= 0 || b <= 0) return 0;
  if (a > std::numeric_limits<std::int64_t>::max() / b)
    return std::numeric_limits<std::int64_t>::max();
  return a * b;
}

MemoryBudget::MemoryBudget(const MemoryLimit& limit)
    : limit_(limit_bytes(limit)),
      per_cell_after_(std::max<std::int64_t>(limit.bytes_per_cell_after, 0)) {}

void MemoryBudget::charge(std::int64_t bytes, const std::string& source, const std::string& what) {
  const std::int64_t max = std::numeric_limits<std::int64_t>::max();
  estimate_ = bytes > max - estimate_ ? max : estimate_ + std::max<std::int64_t>(bytes, 0);
  if (estimate_ > limit_)
    throw InputError(source + ": " + what + " brings the estimated peak memory to " +
                     memory_text(estimate_) + ", above the limit of " + memory_text(limit_) +
                     " (--max-memory)");
}

void MemoryBudget::charge_cells(std::int64_t cells, std::int64_t reader_bytes_per_cell,
                                const std::string& source) {
  charge(saturating_product(cells, reader_bytes_per_cell + per_cell_after_), source,
         "the grid of " + std::to_string(cells) + " cells");
}

void check_memory(std::int64_t estimate, const MemoryLimit& limit, const std::string& source,
                  const std::string& what) {
  MemoryLimit alone = limit;
  alone.bytes_per_cell_after = 0;
  MemoryBudget(alone).charge(estimate, source, what);
}

}  // namespace vamir
