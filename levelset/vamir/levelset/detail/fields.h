#pragma once
// Internal to the levelset library: it includes OpenVDB, so only the library's own sources
// include it (the public headers use plain types).
//
// The evolving state: one narrow-band signed distance grid per material and a label grid.
//  - phi[m]: openvdb::FloatGrid, voxel size 1 (index space, voxel units), background = the
//    band's half-width w; negative inside material m. Active voxels form m's narrow band; outside
//    it the value is -w deep inside m and +w elsewhere (OpenVDB's level-set convention).
//  - labels: openvdb::Int32Grid, every domain voxel's material, the argmin of the phi[m] (ties to
//    the lower id); background -1 outside the domain. Uniform regions are tiles.
// Outside the domain the phi grids hold ghost layers mirroring the inside (mirror_ghosts), so
// OpenVDB's stencils see a Neumann condition at the domain faces: interfaces meet the domain
// boundary at right angles, as the explicit strategy's boundary vertices slide within it, and a
// 2D slab (one voxel thick) stays exactly z-invariant.
#include <openvdb/openvdb.h>

#include <cstdint>
#include <vector>

#include "vamir/fractions.h"
#include "vamir/levelset/voxel_lattice.h"
#include "vamir/strategy/strategy.h"
#include "vamir/topology/seed.h"

namespace vamir::levelset::detail {

/// Ghost layers mirrored outside each domain face: the reach of OpenVDB's widest stencil (HJWENO5).
inline constexpr int ghost_layers = 3;

struct Fields {
  VoxelLattice lattice;
  float background = 3;  ///< the narrow band's half-width w, voxels
  std::vector<openvdb::FloatGrid::Ptr> phi;
  openvdb::Int32Grid::Ptr labels;

  int material_count() const { return int(phi.size()); }
};

inline openvdb::Coord coord(const VoxelCoord& v) { return {v[0], v[1], v[2]}; }
inline VoxelCoord voxel(const openvdb::Coord& c) { return {c.x(), c.y(), c.z()}; }

/// The level sets of `seed` on `lattice` (R voxels per cell axis): the labels are the seed's
/// (a voxel takes the label of the subcell holding its centre, exact when R is a multiple of D),
/// and phi[m] is OpenVDB's topologyToLevelSet of material m's voxels (and their mirror images),
/// whose zero crossing lies on the voxel faces between m and the rest: on the seed's interface.
/// \pre the seed's labels are in [0, materials).
/// `control` is checked after every material's level set.
/// \throw Cancelled when control's flag is set.
Fields initial_fields(const Seed& seed, const VoxelLattice& lattice, int materials, int half_width,
                      const RunControl& control = {});

/// A copy sharing nothing with `fields` (every grid deep-copied).
Fields deep_copy(const Fields& fields);

/// Rewrites the ghost layers of `phi` from the domain voxels they mirror (value and active state)
/// and deactivates everything further outside.
void mirror_ghosts(openvdb::FloatGrid& phi, const VoxelLattice& lattice);

struct PartitionCounts {
  std::int64_t band_voxels = 0;    ///< domain voxels in the united band topology
  std::int64_t one_negative = 0;   ///< ... where exactly one material's value is negative
  std::int64_t none_negative = 0;  ///< ... where none is (vacuum)
  std::int64_t many_negative = 0;  ///< ... where several are (overlap)
  std::int64_t unlabeled = 0;      ///< domain voxels of the united topology without a label
};

/// The multi-region coupling of Losasso, Fedkiw and Osher (2006) over the union of the bands'
/// topologies: at every domain voxel where the two smallest values phi1 <= phi2 are both inside a
/// band (phi2 < w), (phi1 + phi2) / 2 is subtracted from every band value, so that exactly one
/// material is negative there and the pairwise interfaces lie where the two smallest meet. Voxels
/// whose second smallest value is the background are left alone: shifting there would drag far
/// materials' background values and grow regions (the "volume inflation" trap). The labels of the
/// united topology's voxels are set to the argmin. Deterministic (each voxel reads only itself).
PartitionCounts project_to_partition(Fields& fields);

/// The same counts, read off without changing anything.
PartitionCounts partition_counts(const Fields& fields);

/// The cells whose voxels, or voxels next to them, lie in a leaf node of any phi grid or of the
/// label grid (ascending). Every other cell is one material and no interface comes within a
/// voxel of it, so the partition's geometry there is the cell itself.
std::vector<CellIndex> active_cells(const Fields& fields);

/// The label of any voxel of a cell that active_cells leaves out (uniform cells).
MaterialId uniform_label(const Fields& fields, CellIndex cell);

}  // namespace vamir::levelset::detail
