#pragma once
// Fraction files as OpenVDB volumes (.vdb): one scalar grid per material whose fog values are the
// material's fractions, the common Houdini/VDB workflow. OpenVDB stays inside the .cpp.
//
// Voxels are cells: voxel (i, j, k) of index space, centred at the grid transform's image of
// (i, j, k), is the cell spanning (i, j, k) -/+ 1/2 voxel along each axis. The transform must be
// linear and axis-aligned (a scale and a translation: no rotation or shear) and the same for
// every grid read. The domain is the union of the material grids' bounding boxes of active voxels;
// within it every voxel's value is read, active or not, so a material is absent (fraction 0) where
// its grid holds the background 0. Each cell's fractions must still sum to 1 (vamir::validate),
// so a cell of the domain that no material covers is an error naming it.
//
// Which grids are materials (as for VTK files, fraction_io.h): when some float or double grid is
// named `vf_<name>`, those grids are the materials `<name>` and the other float and double grids
// are fields; otherwise every float and double grid is a material named after the grid. Grids of
// other value types (vectors, integers, booleans, points) are ignored. A file-level integer
// metadata item `vamir_dimension` of 2 marks a 2D problem (one layer of voxels in z).
//
// Damage: a file cut anywhere fails with an InputError (the reader stops at the end of the data).
// OpenVDB trusts the lengths it reads and allocates what they declare before reading, so the
// whole file is walked in OpenVDB's layout first (detail/vdb_structure.h), every length checked
// against the file's size; files whose grids hold other than plain values (bool, mask, point
// grids) are refused there.
//
// Precision: vamir writes FloatGrids (float32, the type other tools expect of fog volumes), so
// fractions read back rounded to float32 (a relative change of at most 2^-24 per value, after
// which validate renormalizes each cell's sum); fields are written as float32 too. Materials are
// written under their names as fog volumes, active where their fraction is nonzero; when the
// problem has fields (written as grids under their names) or a material's name starts with
// `vf_`, the material grids are named `vf_<name>` so that they read back as materials.
#include <string>

#include "vamir/budget.h"
#include "vamir/problem.h"

namespace vamir::levelset {

/// Reads a .vdb fraction file and validates it (vamir::validate).
/// \throw InputError, with a one-line message starting with `path`, when OpenVDB cannot read the
/// file (missing, not a VDB file, truncated, corrupt), it holds no float or double grid, every
/// material grid is empty, the grids' transforms differ or are not axis-aligned scales and
/// translations, the domain exceeds limits.h (cells per axis, cells, materials, dense values),
/// two grids give the same material, `vamir_dimension` is not 2 or 3 (or 2 with more than one
/// layer of voxels), or the fractions break a rule (the message then names the cell).
/// Charged to `memory` (budget.h) before they are allocated: the file, the OpenVDB trees it can
/// hold (48 bytes per byte of file, an upper bound), and the dense problem of the domain.
Problem read_vdb_fractions(const std::string& path, const MemoryLimit& memory = {});

/// Writes `problem` as a .vdb file of FloatGrids through write_atomically (see above for the
/// names). \throw UsageError when the grid is not uniform (a VDB transform is one scale per axis);
/// InputError when the problem is inconsistent (fractions or fields not matching the grid,
/// duplicate or empty names) or the file cannot be written.
void write_vdb_fractions(const Problem& problem, const std::string& path);

}  // namespace vamir::levelset
