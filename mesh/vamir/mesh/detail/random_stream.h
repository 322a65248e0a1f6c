#pragma once
// Internal to the active interface: the per-vertex random numbers of a sweep, which depend only
// on (seed, sweep, vertex), so that a sweep gives the same result for any thread count.
#include <cstdint>

namespace vamir::mesh::detail {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A counter-based stream: the i-th draw depends only on (seed, sweep, vertex, i).
class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t sweep, std::uint64_t vertex)
      : key_(splitmix64(splitmix64(splitmix64(seed) ^ sweep) ^ vertex)) {}
  std::uint64_t next() { return splitmix64(key_ + 0x632be59bd9b4e019ULL * ++counter_); }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace vamir::mesh::detail
