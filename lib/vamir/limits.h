#pragma once
// Sizes vamir refuses before allocating, and the tolerances of the problem model, in one place.
#include <cstdint>

namespace vamir {

/// A cell is mixed when more than one material fraction exceeds this (docs/ARCHITECTURE.md,
/// "The problem"); otherwise it is pure.
inline constexpr double mixed_threshold = 1e-6;

/// Largest accepted number of cells (512^3 x 2: about 24 GiB machines hold this comfortably).
inline constexpr std::int64_t max_cells = std::int64_t(1) << 28;
/// Largest accepted cell count along one axis.
inline constexpr std::int64_t max_cells_per_axis = 1 << 16;
/// Largest accepted number of materials.
inline constexpr std::int64_t max_materials = 1 << 16;
/// Largest accepted product cells x materials for formats that store every material densely.
inline constexpr std::int64_t max_dense_values = std::int64_t(1) << 31;

/// Largest accepted number of points, of faces (or cells), and of vertex references in all cells
/// together, in a mesh file (about 6 GiB of points at the point limit).
inline constexpr std::int64_t max_mesh_points = std::int64_t(1) << 28;
inline constexpr std::int64_t max_mesh_faces = std::int64_t(1) << 28;
inline constexpr std::int64_t max_mesh_indices = std::int64_t(1) << 30;

}  // namespace vamir
