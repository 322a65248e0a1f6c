#pragma once
// Fraction files as NumPy arrays (.npy, format versions 1.0, 2.0 and 3.0): one dense array of
// every material's fraction in every cell, as simulation scripts save them with numpy.save.
//
// Shape (materials, nz, ny, nx) is a 3D problem, (materials, ny, nx) a 2D one: element
// [m, k, j, i] is the fraction of material m in cell (i, j, k), so with C order each material's
// fractions are contiguous in vamir's cell order (x fastest). Fortran order (fortran_order True,
// the first index fastest) is read as well, by its strides; vamir writes C order. Values are
// float32 or float64 of either byte order ('<f4', '>f4', '<f8', '>f8'); vamir writes '<f8'.
//
// A .npy file holds the array alone: no grid geometry, no names, no extra fields. The grid is
// uniform with the origin and spacing the reader is given (by default origin 0 and spacing 1,
// voxel units), the materials are named `material_<m>`, and the problem has no fields.
// write_npy_fractions therefore drops the names, fields and geometry of what it writes; a file
// read back with the written grid's origin and spacing has the written fractions exactly.
//
// Truncation and size: the header's shape is checked against limits.h (cells per axis, cells,
// materials, dense values) and the data size it implies against the file's length, before
// anything is allocated; a file shorter or longer than header plus data is refused.
#include <string>

#include "vamir/budget.h"
#include "vamir/problem.h"
#include "vamir/vec.h"

namespace vamir::inline io {

struct NpyReadOptions {
  Vec3 origin{0, 0, 0};   ///< world position of the grid's lowest corner (2D: z ignored)
  /// Cell size per axis, world units, in [min_spacing, max_coordinate] of limits.h (1e-200 to
  /// 1e150; 2D: z ignored). The origin is within +-max_coordinate.
  Vec3 spacing{1, 1, 1};
  /// The memory limit; the header's shape is charged (the values as read and as sparse entries)
  /// before anything is allocated.
  MemoryLimit memory{};
};

/// Reads a .npy fraction file (whatever its extension) and validates it (vamir::validate).
/// \throw UsageError when options.origin or options.spacing is outside the range above.
/// \throw InputError, with a one-line message starting with `path`, when the file cannot be read,
/// is not a .npy file, has a malformed header, a shape of another rank, a value type other than
/// float32/float64, sizes beyond limits.h or the memory limit, a grid outside the range of
/// check_geometry_range (grid.h), fewer or more data bytes than the shape needs, or
/// breaks a fraction rule (the message then names the cell).
Problem read_npy_fractions(const std::string& path, const NpyReadOptions& options = {});

/// Writes the fractions of `problem` as a float64, C-order .npy file (version 1.0) through
/// write_atomically: shape (materials, nz, ny, nx) in 3D, (materials, ny, nx) in 2D, zeros where
/// a material is absent.
/// \throw UsageError when the grid is not uniform (a .npy file cannot hold its coordinates) or
/// materials x cells exceeds max_dense_values; InputError when the fractions do not match the
/// grid or the file cannot be written.
void write_npy_fractions(const Problem& problem, const std::string& path);

}  // namespace vamir::io
