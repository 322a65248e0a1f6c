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

/// The range of grid geometry, world units (grid.h: make_grid). Far inside the range of doubles, so
/// that a cell's volume (up to a width cubed) and the metric's sums of volumes neither overflow nor
/// fall into subnormal numbers: a spacing of 1e-300 or 1e200 gives nonsense volumes otherwise.
/// Every node coordinate is within [-max_coordinate, max_coordinate], every cell width within
/// [min_spacing, max_coordinate], and every width at least min_relative_spacing times the largest
/// magnitude of the axis's coordinates, so that a cell's corners differ in their leading ~10
/// digits (a step of 1 at 1e15 is not representable relative to the origin).
inline constexpr double min_spacing = 1e-200;
inline constexpr double max_coordinate = 1e150;
inline constexpr double min_relative_spacing = 1e-10;

/// Largest D, the Seed's subcells per cell axis: a mixed cell holds D^dim subcells (16^3 = 4096),
/// whose labels, case-table lookups and seed mesh grow with it (6^3 cells at D = 16: 11 s and
/// 118 MB; D = 32 takes over a minute and 1.2 GB). The paper uses D = 5 (section 7).
inline constexpr int max_subdivisions = 16;

/// Smallest subdivision threshold tau (paper section 5; mesh/active_interface.h): faces are split
/// until none exceeds tau cell widths (2D) or tau cell widths squared (3D), so a mixed cell's
/// interface of about one cell width squared becomes about 1/tau faces. Below 1e-3 (a thousand
/// faces per cell) the splitting has no useful end (tau = 1e-300 subdivides until memory runs out).
inline constexpr double min_tau = 1e-3;

}  // namespace vamir
