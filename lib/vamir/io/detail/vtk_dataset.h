#pragma once
// The VTK side of a fraction file, shared by the legacy (.vtk) and XML (.vti, .vtr) readers and
// writers: a grid and its named cell arrays, before the material rules of fraction_io.h apply.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vamir/budget.h"
#include "vamir/grid.h"

namespace vamir::inline io::detail {

/// A cell array as read: values[cell * components + k].
struct VtkCellArray {
  std::string name;
  int components = 1;
  std::vector<std::string> component_names;  ///< empty, or one per component ("" where unnamed)
  bool floating_point = true;                ///< false for integer-typed arrays
  std::vector<double> values;
};

struct VtkCellData {
  Grid grid;
  std::vector<VtkCellArray> arrays;
};

/// A cell array to write, Float64, produced one tuple at a time so that no dense copy of the
/// fractions is made: tuple(cell, out) fills `components` values.
struct VtkCellArrayOut {
  std::string name;
  int components = 1;
  std::vector<std::string> component_names;  ///< empty, or one per component
  std::function<void(std::int64_t cell, double* out)> tuple;
};

struct VtkCellDataOut {
  const Grid* grid = nullptr;
  std::vector<VtkCellArrayOut> arrays;
};

/// The binary value types of VTK files.
enum class VtkScalar { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64 };
int size_of(VtkScalar type);
bool is_floating_point(VtkScalar type);
/// Converts `count` packed values of `type` in the given byte order to doubles.
void decode_values(const std::uint8_t* bytes, VtkScalar type, bool big_endian, std::int64_t count,
                   double* out);
/// True on big-endian machines (VTK files name their byte order; the host's may differ).
bool host_is_big_endian();

/// Checks point counts read from a file before anything is allocated: x and y at least 2 points,
/// z at least 1 (one point means a 2D grid), at most max_cells_per_axis cells per axis and
/// max_cells in all (limits.h); then charges the cells to `budget` (reader_bytes_per_cell each,
/// plus the run's own cost per cell). \throw InputError naming `source`.
void check_point_counts(const std::array<std::int64_t, 3>& points, const std::string& source,
                        MemoryBudget& budget);

/// What reading holds per cell (the problem's per-cell offsets) and per value of a cell array
/// (the decoded double, and the problem's sparse entry it may become: material id and fraction).
inline constexpr std::int64_t reader_bytes_per_cell = 8;
inline constexpr std::int64_t reader_bytes_per_value = 8 + 16;

/// Checks an array's declared shape before its values are allocated: 1 to max_materials
/// components, at most max_dense_values values, and at most `available` values where the
/// remaining file can hold no more; then charges its values to `budget`
/// (reader_bytes_per_value each). \throw InputError naming `source` and the array.
void check_array_shape(const std::string& array, std::int64_t components, std::int64_t tuples,
                       std::int64_t available, const std::string& source, MemoryBudget& budget);

/// The grid of point coordinates read from a file; a single z point makes it 2D.
/// \throw InputError (via make_grid) when coordinates are not finite and increasing.
Grid grid_from_points(std::array<std::vector<double>, 3> points, const std::string& source);

/// Point counts and uniform origin/spacing of a grid as VTK writes them (2D: one z point at 0).
std::array<std::int64_t, 3> point_counts(const Grid& grid);
Vec3 uniform_origin(const Grid& grid);
Vec3 uniform_spacing(const Grid& grid);
/// The node coordinates VTK writes per axis (2D: z is {0}).
const std::vector<double>& written_nodes(const Grid& grid, int axis);

/// The number `text` spells in full, or nullopt. Values beyond the range of doubles read as
/// infinities, values below it as (subnormal) numbers near 0, as strtod reads them.
std::optional<double> to_double(std::string_view text);

/// Shortest text that reads back as the same double.
std::string format_double(double value);

}  // namespace vamir::io::detail
