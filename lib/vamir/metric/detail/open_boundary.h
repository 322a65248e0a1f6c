#pragma once
// Internal to the metric: the open edges of a reconstruction's regions (Score::open_edges).
#include <array>
#include <cstdint>

#include "vamir/reconstruction.h"

namespace vamir::inline metric::detail {

struct OpenBoundary {
  std::int64_t count = 0;  ///< open edges (3D) or endpoints (2D)
  double measure = 0;      ///< total length of the open edges (3D); their count (2D)
  /// The first open edge by (lowest vertex, other vertex); 2D: {vertex, vertex}. Valid if count >
  /// 0.
  std::array<std::uint32_t, 2> first{};
};

/// The undirected edges (3D) or vertices (2D), matched by vertex index, where for some material
/// the uses by its faces oriented outward (as given for the back material, reversed for the
/// front) do not cancel. Deterministic for any thread count.
/// \pre every face names existing vertices (check_reconstruction).
OpenBoundary open_boundary(const Reconstruction& r);

}  // namespace vamir::inline metric::detail
