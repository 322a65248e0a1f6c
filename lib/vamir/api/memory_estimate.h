#pragma once
// The peak memory of a reconstruction estimated before the Seed (docs/ARCHITECTURE.md, "The
// budget"), from the problem's size, its mixed cells, D and tau.
#include <cstdint>

#include "vamir/api/reconstruct.h"

namespace vamir::inline api {

/// Bytes the run holds per cell whatever the fractions: the Seed's per-cell label, offset and
/// stage, the metric's per-cell volumes and errors, the output's per-cell share. A reader is given
/// this as MemoryLimit::bytes_per_cell_after, so that a grid too large for a reconstruction is
/// refused from its header.
inline constexpr std::int64_t reconstruct_bytes_per_cell = 64;
/// Bytes per subcell of a mixed cell: its label, the case table's and the Potts model's work, and
/// the seed mesh's faces between subcells (measured: a 6^3 grid of mixed cells at D = 16, 884k
/// subcells, peaks at 118 MB, about 130 bytes each).
inline constexpr std::int64_t reconstruct_bytes_per_subcell = 160;
/// Bytes per face of the evolving mesh (points, faces, adjacency, the active interface's state).
inline constexpr std::int64_t reconstruct_bytes_per_face = 256;

/// The estimated peak of reconstruct(problem, options): the problem itself, every cell's share,
/// and for each mixed cell the larger of its D^dim subcells and the 1/tau faces subdivision makes
/// of its interface (limits.h: min_tau), in bytes, saturated at INT64_MAX.
/// \throw UsageError as check_options for options it cannot read.
std::int64_t reconstruct_memory_estimate(const Problem& problem, const ReconstructOptions& options);

/// Throws when reconstruct_memory_estimate exceeds options.memory.
/// \throw InputError "reconstruct: the Seed and the mesh of N mixed cells at D = d bring the
/// estimated peak memory to X, above the limit of Y (--max-memory)".
void check_reconstruct_memory(const Problem& problem, const ReconstructOptions& options);

}  // namespace vamir::inline api
