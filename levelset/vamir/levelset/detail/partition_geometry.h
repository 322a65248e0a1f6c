#pragma once
// Internal to the levelset library (includes OpenVDB through fields.h).
//
// The explicit partition the level sets stand for, used both to measure per-cell volumes during
// the evolution and to extract the output mesh, so that the volumes the evolution drives are
// exactly the ones the metric will measure:
//
// Multi-material surface nets on the argmin labels. Every voxel is one material (its label), and
// the partition is the voxel lattice with its nodes moved: a lattice node whose surrounding
// domain voxels carry more than one label moves to the mean of the crossings on the edges joining
// differently labelled voxel centres among them (edge p -> q, labels a -> b: where the linear
// interpolant of phi_a - phi_b vanishes); every other node stays put, and nodes on the domain
// boundary keep their boundary coordinates. A moved node stays inside the box of its eight voxel
// centres, so the deformed voxels keep their order along every axis.
//  - Regions: material m's region is the union of its voxels' deformed hexahedra (2D: quads); a
//    quad face is split along the diagonal from its lowest lattice corner, the same way from both
//    sides, so the regions tile the domain exactly: a partition by construction, with every
//    interface shared and non-manifold junctions closed.
//  - Mesh: one face per lattice face between two differently labelled voxels (two triangles in
//    3D, a segment in 2D), oriented along +axis with front = the upper voxel's label, plus the
//    domain boundary with outside_material beyond it. A domain-boundary cell face that no moved
//    node touches is one flat polygon (two triangles, or a fan about its centre through the
//    lattice nodes of neighbouring faces that are emitted voxel by voxel), so the mesh has no
//    T-junctions and no per-voxel boundary faces away from interfaces.
// Limits: the interface's resolution is the voxel (R per cell axis) and its vertices are surface-
// net averages, so sharp model corners are rounded at the voxel scale; a deformed voxel can fold
// where crossings are far apart (the signed volumes then still sum to the cell's).
#include <cstdint>
#include <span>
#include <vector>

#include "vamir/levelset/detail/fields.h"
#include "vamir/reconstruction.h"
#include "vamir/strategy/strategy.h"

namespace vamir::levelset::detail {

/// Per active cell, the index-space volume (voxel units: a cell holds R^dim) of every material's
/// region inside it. Cells not in the table are uniform (uniform_label).
struct CellVolumeTable {
  std::vector<CellIndex> cells;           ///< active cells, ascending
  std::vector<std::int32_t> slot;         ///< per grid cell: its index in `cells`, or -1
  std::vector<std::int64_t> offsets{0};   ///< CSR offsets into entries, one range per slot
  std::vector<MaterialFraction> entries;  ///< sorted by material; .fraction holds the volume

  std::span<const MaterialFraction> volumes(std::int32_t s) const {
    return {entries.data() + offsets[s], std::size_t(offsets[s + 1] - offsets[s])};
  }
};

/// The exact volumes of the partition's regions in `active` cells (from active_cells).
/// Deterministic for any thread count. `control`'s flag is read between blocks of cells (the
/// integration takes seconds on a 64^3 grid).
/// \throw Cancelled when the flag is set.
CellVolumeTable cell_volumes(const Fields& fields, const std::vector<CellIndex>& active,
                             const RunControl& control = {});

/// The partition's interface mesh in world units (VoxelLattice::world), `materials` left empty.
/// Deterministic for any thread count.
Reconstruction partition_mesh(const Fields& fields, const std::vector<CellIndex>& active);

}  // namespace vamir::levelset::detail
