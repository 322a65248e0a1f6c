#pragma once
// The common form every mesh file format is parsed into and written from (internal to the I/O
// library): points, VTK's four cell lists and named arrays, before any reconstruction or region
// rule is applied (reconstruction_io.cpp applies those). Readers check syntax and declared
// sizes and charge them to the memory budget before allocating; lengths and index ranges are
// checked once, in reconstruction_io.cpp.
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vamir/budget.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/vec.h"

namespace vamir::inline meshio::detail {

/// How an array is stored when written (values are held as doubles either way).
enum class ValueType { int32, float64 };

struct Array {
  std::string name;
  int components = 1;
  ValueType type = ValueType::float64;
  std::vector<double> values;  ///< tuple-major: values[tuple * components + component]
};

/// Cells in VTK's offsets + connectivity layout: cell i is connectivity[offsets[i], offsets[i+1]).
struct Cells {
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int64_t> connectivity;

  std::int64_t count() const { return std::int64_t(offsets.size()) - 1; }
  std::span<const std::int64_t> cell(std::int64_t i) const {
    return {connectivity.data() + offsets[i], std::size_t(offsets[i + 1] - offsets[i])};
  }
  void add(std::span<const std::int64_t> vertices) {
    connectivity.insert(connectivity.end(), vertices.begin(), vertices.end());
    offsets.push_back(std::int64_t(connectivity.size()));
  }
};

/// Bytes reading holds per item a file declares, charged to the budget before the item is
/// allocated (docs/ARCHITECTURE.md, "The budget"); transient copies are counted as if they were
/// all held at once, so the estimate stays above the peak (measured on 2M triangles: 1.6 to 2.4
/// times the peak, 2.8 times for a binary STL, whose three points per triangle are charged as if
/// none were shared). A point: its Vec3, its decoded coordinates, and the reconstruction's copy
/// or a region's welded copy and hash entry.
inline constexpr std::int64_t mesh_bytes_per_point = 120;
/// A cell: its offset and decoded offset, the reconstruction's face and a region's triangle.
inline constexpr std::int64_t mesh_bytes_per_cell = 64;
/// A vertex reference of a cell: its connectivity entry and its decoded value.
inline constexpr std::int64_t mesh_bytes_per_index = 16;
/// A value of a point, cell or field array (the materials become the faces' front and back).
inline constexpr std::int64_t mesh_bytes_per_value = 8;

struct PolyData {
  std::vector<Vec3> points;
  Cells verts, lines, polys, strips;
  std::vector<Array> point_arrays;
  std::vector<Array> cell_arrays;  ///< over verts, then lines, polys and strips (VTK's cell order)
  std::optional<std::vector<std::string>> material_names;
  std::optional<std::int64_t> dimension;

  std::int64_t cell_count() const {
    return verts.count() + lines.count() + polys.count() + strips.count();
  }
  const Array* cell_array(std::string_view name) const {
    for (const Array& a : cell_arrays)
      if (a.name == name) return &a;
    return nullptr;
  }
};

// Each reader charges `budget` with what it declares (the mesh_bytes_per_* above, and in .vtp the
// decoded size of every binary array, from its header or its zlib blocks' header) before it
// allocates, and throws InputError as MemoryBudget::charge when the estimate exceeds the limit.
PolyData read_vtk_legacy(std::string_view bytes, const std::string& source, MemoryBudget& budget);
/// Legacy file version 4.2 (readable by every VTK since 2000 and by VTK 9's 5.x readers).
void write_vtk_legacy(const PolyData& data, std::ostream& out, Encoding encoding);

PolyData read_vtp(std::string_view bytes, const std::string& source, MemoryBudget& budget);
/// Version 1.0, little-endian, UInt64 headers; binary is raw appended data.
void write_vtp(const PolyData& data, std::ostream& out, Encoding encoding, Compression compression);

PolyData read_ply(std::string_view bytes, const std::string& source, MemoryBudget& budget);
void write_ply(const PolyData& data, std::ostream& out, Encoding encoding);

/// OBJ groups named `front_<id>_back_<id>` become the cell arrays front_material and
/// back_material when every face and line lies in such a group.
PolyData read_obj(std::string_view bytes, const std::string& source, MemoryBudget& budget);
void write_obj(const PolyData& data, std::ostream& out);

PolyData read_off(std::string_view bytes, const std::string& source, MemoryBudget& budget);
PolyData read_stl(std::string_view bytes, const std::string& source, MemoryBudget& budget);

}  // namespace vamir::inline meshio::detail
