#include "vamir/io/detail/vtk_dataset.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir::inline io::detail {
namespace {

const char* axis_name(int axis) { return axis == 0 ? "x" : (axis == 1 ? "y" : "z"); }

template <class T>
void decode_as(const std::uint8_t* bytes, bool swap, std::int64_t count, double* out) {
  for (std::int64_t i = 0; i < count; ++i) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, bytes + i * sizeof(T), sizeof(T));
    if (swap) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    out[i] = double(value);
  }
}

}  // namespace

int size_of(VtkScalar type) {
  switch (type) {
    case VtkScalar::int8:
    case VtkScalar::uint8:
      return 1;
    case VtkScalar::int16:
    case VtkScalar::uint16:
      return 2;
    case VtkScalar::int32:
    case VtkScalar::uint32:
    case VtkScalar::float32:
      return 4;
    case VtkScalar::int64:
    case VtkScalar::uint64:
    case VtkScalar::float64:
      return 8;
  }
  return 8;
}

bool is_floating_point(VtkScalar type) {
  return type == VtkScalar::float32 || type == VtkScalar::float64;
}

bool host_is_big_endian() { return std::endian::native == std::endian::big; }

void decode_values(const std::uint8_t* bytes, VtkScalar type, bool big_endian, std::int64_t count,
                   double* out) {
  const bool swap = big_endian != host_is_big_endian();
  switch (type) {
    case VtkScalar::int8:
      return decode_as<std::int8_t>(bytes, swap, count, out);
    case VtkScalar::uint8:
      return decode_as<std::uint8_t>(bytes, swap, count, out);
    case VtkScalar::int16:
      return decode_as<std::int16_t>(bytes, swap, count, out);
    case VtkScalar::uint16:
      return decode_as<std::uint16_t>(bytes, swap, count, out);
    case VtkScalar::int32:
      return decode_as<std::int32_t>(bytes, swap, count, out);
    case VtkScalar::uint32:
      return decode_as<std::uint32_t>(bytes, swap, count, out);
    case VtkScalar::int64:
      return decode_as<std::int64_t>(bytes, swap, count, out);
    case VtkScalar::uint64:
      return decode_as<std::uint64_t>(bytes, swap, count, out);
    case VtkScalar::float32:
      return decode_as<float>(bytes, swap, count, out);
    case VtkScalar::float64:
      return decode_as<double>(bytes, swap, count, out);
  }
}

void check_point_counts(const std::array<std::int64_t, 3>& points, const std::string& source,
                        MemoryBudget& budget) {
  std::int64_t cells = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const std::int64_t minimum = axis == 2 ? 1 : 2;
    if (points[axis] < minimum || points[axis] - 1 > max_cells_per_axis)
      throw InputError(source + ": the grid has " + std::to_string(points[axis]) +
                       " points along " + axis_name(axis) + "; the rule is " +
                       std::to_string(minimum) + " to " + std::to_string(max_cells_per_axis + 1) +
                       " (one z point makes a 2D grid)");
    cells *= std::max<std::int64_t>(points[axis] - 1, 1);
  }
  if (cells > max_cells)
    throw InputError(source + ": the grid has " + std::to_string(cells) + " cells, more than " +
                     std::to_string(max_cells) + "; refusing to allocate it");
  budget.charge_cells(cells, reader_bytes_per_cell, source);
}

void check_array_shape(const std::string& array, std::int64_t components, std::int64_t tuples,
                       std::int64_t available, const std::string& source, MemoryBudget& budget) {
  if (components < 1 || components > max_materials)
    throw InputError(source + ": array '" + array + "' has " + std::to_string(components) +
                     " components; the rule is 1 to " + std::to_string(max_materials));
  if (tuples < 0 || tuples > max_dense_values / components)
    throw InputError(source + ": array '" + array + "' declares " + std::to_string(tuples) +
                     " tuples of " + std::to_string(components) + " components, more than the " +
                     std::to_string(max_dense_values) + " values supported");
  if (tuples * components > available)
    throw InputError(source + ": array '" + array + "' declares " +
                     std::to_string(tuples * components) +
                     " values but the rest of the file holds at most " + std::to_string(available) +
                     " (truncated?)");
  budget.charge(saturating_product(tuples * components, reader_bytes_per_value), source,
                "array '" + array + "' of " + std::to_string(tuples * components) + " values");
}

Grid grid_from_points(std::array<std::vector<double>, 3> points, const std::string& source) {
  const int dimension = points[2].size() == 1 ? 2 : 3;
  return make_grid(dimension, std::move(points), source);
}

std::array<std::int64_t, 3> point_counts(const Grid& grid) {
  return {std::int64_t(grid.nodes[0].size()), std::int64_t(grid.nodes[1].size()),
          grid.dimension == 2 ? 1 : std::int64_t(grid.nodes[2].size())};
}

Vec3 uniform_origin(const Grid& grid) {
  return {grid.nodes[0].front(), grid.nodes[1].front(),
          grid.dimension == 2 ? 0.0 : grid.nodes[2].front()};
}

Vec3 uniform_spacing(const Grid& grid) {
  Vec3 h{1, 1, 1};
  for (int axis = 0; axis < grid.dimension; ++axis) {
    const auto& x = grid.nodes[axis];
    h[axis] = (x.back() - x.front()) / double(x.size() - 1);
  }
  return h;
}

const std::vector<double>& written_nodes(const Grid& grid, int axis) {
  static const std::vector<double> flat_z{0.0};
  return grid.dimension == 2 && axis == 2 ? flat_z : grid.nodes[axis];
}

std::optional<double> to_double(std::string_view text) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size() || text.empty()) return std::nullopt;
  if (ec == std::errc()) return value;
  if (ec != std::errc::result_out_of_range) return std::nullopt;
  const std::string copy(text);
  return std::strtod(copy.c_str(), nullptr);
}

std::string format_double(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace vamir::io::detail
