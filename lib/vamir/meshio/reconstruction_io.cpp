#include "vamir/meshio/reconstruction_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <tuple>
#include <unordered_map>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/limits.h"
#include "vamir/meshio/detail/mesh_scanner.h"
#include "vamir/meshio/detail/polydata.h"
#include "vamir/regular_file.h"
#include "vamir/utf8.h"

namespace vamir::inline meshio {
namespace {

using detail::PolyData;

constexpr std::string_view front_name = "front_material";
constexpr std::string_view back_name = "back_material";

// The file's polydata, its size and every size it declares charged to one budget; only the
// limit applies (no cost per grid cell is charged for a mesh).
PolyData parse(MeshFormat format, const std::string& path, const MemoryLimit& memory) {
  MemoryBudget budget({.bytes = memory.bytes});
  const std::string bytes = read_regular_file(path, budget);
  switch (format) {
    case MeshFormat::vtk:
      return detail::read_vtk_legacy(bytes, path, budget);
    case MeshFormat::vtp:
      return detail::read_vtp(bytes, path, budget);
    case MeshFormat::ply:
      return detail::read_ply(bytes, path, budget);
    case MeshFormat::obj:
      return detail::read_obj(bytes, path, budget);
    case MeshFormat::off:
      return detail::read_off(bytes, path, budget);
    case MeshFormat::stl:
      return detail::read_stl(bytes, path, budget);
  }
  return {};
}

// Writing.

void check_for_writing(const Reconstruction& r, const std::string& path) {
  if (r.dimension != 2 && r.dimension != 3)
    throw UsageError(path + ": a reconstruction's dimension must be 2 or 3, not " +
                     std::to_string(r.dimension));
  if (std::int64_t(r.points.size()) > max_mesh_points ||
      std::int64_t(r.faces.size()) > max_mesh_faces)
    throw UsageError(path + ": the reconstruction exceeds the mesh size limits (limits.h)");
  const std::size_t names = r.materials.size();
  for (std::size_t f = 0; f < r.faces.size(); ++f) {
    const Face& face = r.faces[f];
    for (const std::uint32_t v : face.vertex)
      if (v >= r.points.size())
        throw UsageError(path + ": face " + std::to_string(f) + " refers to point " +
                         std::to_string(v) + " of " + std::to_string(r.points.size()));
    if (r.dimension == 2 && face.vertex[2] != face.vertex[1])
      throw UsageError(path + ": 2D face " + std::to_string(f) + " has vertex[2] != vertex[1]");
    for (const MaterialId m : {face.front, face.back})
      if (m < outside_material || m >= max_materials || (names > 0 && m >= MaterialId(names)))
        throw UsageError(path + ": face " + std::to_string(f) + " has material " +
                         std::to_string(m) +
                         (names > 0 ? " but " + std::to_string(names) + " names are given" : ""));
  }
}

void check_arrays(const std::string& path, const std::vector<DataArray>& arrays, std::size_t count,
                  std::string_view kind, const std::vector<std::string_view>& reserved) {
  for (std::size_t i = 0; i < arrays.size(); ++i) {
    const DataArray& a = arrays[i];
    const bool printable = !a.name.empty() && std::all_of(a.name.begin(), a.name.end(), [](char c) {
      return c > ' ' && c <= '~';
    });
    if (!printable)
      throw UsageError(path + ": " + std::string(kind) + " array name '" + a.name +
                       "' must be printable ASCII without blanks");
    if (std::find(reserved.begin(), reserved.end(), a.name) != reserved.end())
      throw UsageError(path + ": " + std::string(kind) + " array name '" + a.name +
                       "' is reserved in this format");
    for (std::size_t j = 0; j < i; ++j)
      if (arrays[j].name == a.name)
        throw UsageError(path + ": two " + std::string(kind) + " arrays named '" + a.name + "'");
    if (a.values.size() != count)
      throw UsageError(path + ": " + std::string(kind) + " array '" + a.name + "' has " +
                       std::to_string(a.values.size()) + " values for " + std::to_string(count) +
                       " " + std::string(kind) + "s");
  }
}

PolyData to_polydata(const Reconstruction& r, const MeshWriteOptions& options) {
  PolyData data;
  data.points = r.points;
  data.dimension = r.dimension;
  if (!r.materials.empty()) data.material_names = r.materials;
  detail::Cells& cells = r.dimension == 2 ? data.lines : data.polys;
  const std::size_t corners = r.dimension == 2 ? 2 : 3;
  cells.offsets.reserve(r.faces.size() + 1);
  cells.connectivity.reserve(corners * r.faces.size());
  std::vector<double> front, back;
  front.reserve(r.faces.size());
  back.reserve(r.faces.size());
  for (const Face& f : r.faces) {
    cells.connectivity.insert(cells.connectivity.end(), f.vertex.begin(),
                              f.vertex.begin() + std::ptrdiff_t(corners));
    cells.offsets.push_back(std::int64_t(cells.connectivity.size()));
    front.push_back(f.front);
    back.push_back(f.back);
  }
  for (const DataArray& a : options.point_arrays)
    data.point_arrays.push_back({a.name, 1, detail::ValueType::float64, a.values});
  for (const DataArray& a : options.face_arrays)
    data.cell_arrays.push_back({a.name, 1, detail::ValueType::float64, a.values});
  // The materials last: legacy and PLY files then end with them, so a cut file misses them.
  data.cell_arrays.push_back(
      {std::string(front_name), 1, detail::ValueType::int32, std::move(front)});
  data.cell_arrays.push_back(
      {std::string(back_name), 1, detail::ValueType::int32, std::move(back)});
  return data;
}

// Reading a reconstruction.

class ReconstructionBuilder {
 public:
  ReconstructionBuilder(PolyData& data, const std::string& source) : data_(data), source_(source) {}

  ReconstructionFile build() {
    ReconstructionFile file;
    Reconstruction& r = file.reconstruction;
    r.dimension = dimension();
    check_points(r.dimension);
    check_array_lengths();
    const detail::Cells& cells = r.dimension == 2 ? data_.lines : data_.polys;
    const std::vector<double>& front = materials(front_name);
    const std::vector<double>& back = materials(back_name);
    r.faces.resize(std::size_t(cells.count()));
    const std::size_t corners = r.dimension == 2 ? 2 : 3;
    for (std::int64_t c = 0; c < cells.count(); ++c) {
      const auto cell = cells.cell(c);
      if (cell.size() != corners)
        fail((r.dimension == 2 ? "line " : "polygon ") + std::to_string(c) + " has " +
             std::to_string(cell.size()) + " points; a " + std::to_string(r.dimension) +
             "D reconstruction holds only " + (r.dimension == 2 ? "segments" : "triangles"));
      Face& face = r.faces[std::size_t(c)];
      for (std::size_t k = 0; k < 3; ++k) {
        const std::int64_t v = cell[std::min(k, corners - 1)];
        if (v >= std::int64_t(data_.points.size()))
          fail("face " + std::to_string(c) + " refers to point " + std::to_string(v) +
               ", but there are " + std::to_string(data_.points.size()) + " points");
        face.vertex[k] = std::uint32_t(v);
      }
      face.front = MaterialId(front[std::size_t(c)]);
      face.back = MaterialId(back[std::size_t(c)]);
    }
    r.points = std::move(data_.points);
    if (data_.material_names) r.materials = std::move(*data_.material_names);
    for (std::size_t m = 0; m < r.materials.size(); ++m)
      check_material_name(r.materials[m], source_, "material name " + std::to_string(m));
    for (detail::Array& a : data_.point_arrays)
      if (a.components == 1) file.point_arrays.push_back({std::move(a.name), std::move(a.values)});
    for (detail::Array& a : data_.cell_arrays)
      if (a.components == 1 && a.name != front_name && a.name != back_name)
        file.face_arrays.push_back({std::move(a.name), std::move(a.values)});
    return file;
  }

 private:
  int dimension() {
    if (data_.verts.count() > 0 || data_.strips.count() > 0)
      fail(
          "holds vertex cells or triangle strips; a reconstruction holds only triangles or "
          "segments");
    const bool lines = data_.lines.count() > 0;
    const bool polys = data_.polys.count() > 0;
    if (lines && polys)
      fail("mixes polygons and lines; a reconstruction holds triangles (3D) or segments (2D)");
    if (data_.dimension) {
      const std::int64_t d = *data_.dimension;
      if (d != 2 && d != 3) fail("its dimension field is " + std::to_string(d) + ", not 2 or 3");
      if ((d == 3 && lines) || (d == 2 && polys))
        fail("its dimension field is " + std::to_string(d) + " but it holds " +
             (lines ? "lines" : "polygons"));
      return int(d);
    }
    if (!lines && !polys) fail("has no faces and no dimension field");
    return lines ? 2 : 3;
  }

  void check_points(int dimension) {
    for (std::size_t i = 0; i < data_.points.size(); ++i) {
      const Vec3& p = data_.points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fail("point " + std::to_string(i) + " has a coordinate that is not finite");
      if (dimension == 2 && p.z != 0)
        fail("point " + std::to_string(i) + " has z = " + std::to_string(p.z) +
             ", but a 2D reconstruction lies in z = 0");
    }
  }

  void check_array_lengths() {
    for (const auto& [arrays, count, kind] :
         {std::tuple{&data_.point_arrays, std::int64_t(data_.points.size()), "point"},
          std::tuple{&data_.cell_arrays, data_.cell_count(), "cell"}})
      for (const detail::Array& a : *arrays)
        if (std::int64_t(a.values.size()) != count * a.components)
          fail(std::string(kind) + " array '" + a.name + "' has " +
               std::to_string(a.values.size()) + " values, but there are " + std::to_string(count) +
               " " + kind + "s");
  }

  const std::vector<double>& materials(std::string_view name) {
    const detail::Array* a = data_.cell_array(name);
    if (!a) fail("has no " + std::string(name) + " cell array");
    if (a->components != 1) fail(std::string(name) + " must have one component");
    const std::size_t names = data_.material_names ? data_.material_names->size() : 0;
    for (std::size_t c = 0; c < a->values.size(); ++c) {
      const double m = a->values[c];
      if (!(m >= outside_material && m < max_materials && m == std::floor(m)))
        fail("face " + std::to_string(c) + " has " + std::string(name) + " " +
             detail::format_real(m) + ", not an integer in [-1, " + std::to_string(max_materials) +
             ")");
      if (data_.material_names && m >= double(names))
        fail("face " + std::to_string(c) + " has " + std::string(name) + " " +
             std::to_string(int(m)) + ", but the file names only " + std::to_string(names) +
             " materials");
    }
    return a->values;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_ + ": " + message);
  }

  PolyData& data_;
  const std::string& source_;
};

// Reading a region.

// Merges vertices at bitwise equal positions (after -0 -> +0), numbering them in first-use order.
class Welder {
 public:
  std::uint32_t index(const Vec3& p) {
    const Key key{bits(p.x), bits(p.y), bits(p.z)};
    const auto [it, inserted] = index_.try_emplace(key, std::uint32_t(points_.size()));
    if (inserted) points_.push_back(p);
    return it->second;
  }
  std::vector<Vec3> take_points() { return std::move(points_); }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (const std::uint64_t v : k) h = (h ^ v) * 0x100000001B3ull + (h >> 29);
      return std::size_t(h);
    }
  };
  static std::uint64_t bits(double v) {
    const double normalized = v + 0.0;
    std::uint64_t b;
    std::memcpy(&b, &normalized, sizeof b);
    return b;
  }

  std::unordered_map<Key, std::uint32_t, KeyHash> index_;
  std::vector<Vec3> points_;
};

class RegionBuilder {
 public:
  RegionBuilder(const PolyData& data, MaterialId material, int dimension, const std::string& source)
      : data_(data), material_(material), dimension_(dimension), source_(source) {}

  Reconstruction build() {
    if (dimension_ == 3) {
      for (std::int64_t c = 0; c < data_.polys.count(); ++c) add_fan(data_.polys.cell(c), c);
      for (std::int64_t c = 0; c < data_.strips.count(); ++c) add_strip(data_.strips.cell(c));
    } else {
      for (std::int64_t c = 0; c < data_.lines.count(); ++c) add_polyline(data_.lines.cell(c));
    }
    if (region_.faces.empty())
      fail(dimension_ == 3 ? "has no polygons, so it bounds no 3D region"
                           : "has no line segments, so it bounds no 2D region");
    region_.dimension = dimension_;
    region_.points = welder_.take_points();
    return std::move(region_);
  }

 private:
  std::uint32_t vertex(std::int64_t v) {
    if (v >= std::int64_t(data_.points.size()))
      fail("a face refers to point " + std::to_string(v) + ", but there are " +
           std::to_string(data_.points.size()) + " points");
    Vec3 p = data_.points[std::size_t(v)];
    if (dimension_ == 2) p.z = 0;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail("point " + std::to_string(v) + " has a coordinate that is not finite");
    return welder_.index(p);
  }

  void add(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a == b || b == c || a == c) return;
    if (std::int64_t(region_.faces.size()) >= max_mesh_faces) fail("too many faces");
    region_.faces.push_back({{a, b, c}, outside_material, material_});
  }

  void add_fan(std::span<const std::int64_t> polygon, std::int64_t index) {
    if (polygon.size() < 3)
      fail("polygon " + std::to_string(index) + " has " + std::to_string(polygon.size()) +
           " points");
    const std::uint32_t first = vertex(polygon[0]);
    std::uint32_t previous = vertex(polygon[1]);
    for (std::size_t k = 2; k < polygon.size(); ++k) {
      const std::uint32_t next = vertex(polygon[k]);
      add(first, previous, next);
      previous = next;
    }
  }

  // Strip triangle k is (k, k+1, k+2), with every odd one flipped to keep the orientation.
  void add_strip(std::span<const std::int64_t> strip) {
    for (std::size_t k = 0; k + 2 < strip.size(); ++k) {
      const std::uint32_t a = vertex(strip[k]), b = vertex(strip[k + 1]), c = vertex(strip[k + 2]);
      if (k % 2 == 0) {
        add(a, b, c);
      } else {
        add(b, a, c);
      }
    }
  }

  void add_polyline(std::span<const std::int64_t> line) {
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const std::uint32_t p = vertex(line[k]), q = vertex(line[k + 1]);
      if (p == q) continue;
      if (std::int64_t(region_.faces.size()) >= max_mesh_faces) fail("too many faces");
      region_.faces.push_back({{p, q, q}, outside_material, material_});
    }
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_ + ": " + message);
  }

  const PolyData& data_;
  MaterialId material_;
  int dimension_;
  const std::string& source_;
  Welder welder_;
  Reconstruction region_;
};

std::string format_list() { return ".vtk, .vtp, .ply, .obj, .off, .stl"; }

}  // namespace

bool is_reconstruction_file(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != "vtk") return ext == "vtp" || ext == "ply" || ext == "obj";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;  // the reader will say why
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 6 && std::getline(in, line); ++i)
    if (line.rfind("DATASET", 0) == 0) return line.find("POLYDATA") != std::string::npos;
  return false;
}

MeshFormat mesh_format_from_path(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  std::string extension = dot == std::string::npos || (slash != std::string::npos && dot < slash)
                              ? ""
                              : path.substr(dot + 1);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  static constexpr std::array<std::pair<std::string_view, MeshFormat>, 6> known = {{
      {"vtk", MeshFormat::vtk},
      {"vtp", MeshFormat::vtp},
      {"ply", MeshFormat::ply},
      {"obj", MeshFormat::obj},
      {"off", MeshFormat::off},
      {"stl", MeshFormat::stl},
  }};
  for (const auto& [name, format] : known)
    if (extension == name) return format;
  throw UsageError(path + ": unknown mesh file extension (known: " + format_list() + ")");
}

void write_reconstruction(const Reconstruction& reconstruction, const std::string& path,
                          const MeshWriteOptions& options) {
  const MeshFormat format = mesh_format_from_path(path);
  if (format == MeshFormat::off || format == MeshFormat::stl)
    throw UsageError(
        path +
        ": OFF and STL files cannot hold front/back materials; write .vtk, .vtp, .ply or .obj");
  check_for_writing(reconstruction, path);
  const bool ply = format == MeshFormat::ply;
  check_arrays(path, options.face_arrays, reconstruction.faces.size(), "face",
               ply ? std::vector<std::string_view>{front_name, back_name, "vertex_indices",
                                                   "vertex_index", "vertex1", "vertex2"}
                   : std::vector<std::string_view>{front_name, back_name});
  check_arrays(
      path, options.point_arrays, reconstruction.points.size(), "point",
      ply ? std::vector<std::string_view>{"x", "y", "z"} : std::vector<std::string_view>{});
  if (format == MeshFormat::obj && (!options.face_arrays.empty() || !options.point_arrays.empty()))
    throw UsageError(path + ": OBJ files hold no data arrays; write .vtk, .vtp or .ply");
  if (options.compression == Compression::zlib &&
      !(format == MeshFormat::vtp && options.encoding == Encoding::binary))
    throw UsageError(path + ": zlib compression applies only to binary .vtp files");
  const PolyData data = to_polydata(reconstruction, options);
  write_atomically(path, [&](std::ostream& out) {
    switch (format) {
      case MeshFormat::vtk:
        detail::write_vtk_legacy(data, out, options.encoding);
        break;
      case MeshFormat::vtp:
        detail::write_vtp(data, out, options.encoding, options.compression);
        break;
      case MeshFormat::ply:
        detail::write_ply(data, out, options.encoding);
        break;
      default:
        detail::write_obj(data, out);
        break;
    }
  });
}

void write_surface(const TriangleSurface& surface, const std::string& path, Encoding encoding) {
  const MeshFormat format = mesh_format_from_path(path);
  if (format != MeshFormat::ply && format != MeshFormat::obj)
    throw UsageError(path + ": plain surfaces are written as .ply or .obj");
  PolyData data;
  data.points = surface.points;
  for (const auto& t : surface.triangles) {
    for (const std::int64_t v : t)
      if (v < 0 || v >= std::int64_t(surface.points.size()))
        throw UsageError(path + ": a triangle names point " + std::to_string(v) + " of " +
                         std::to_string(surface.points.size()));
    data.polys.add(t);
  }
  write_atomically(path, [&](std::ostream& out) {
    if (format == MeshFormat::ply)
      detail::write_ply(data, out, encoding);
    else
      detail::write_obj(data, out);
  });
}

ReconstructionFile read_reconstruction_file(const std::string& path, const MemoryLimit& memory) {
  const MeshFormat format = mesh_format_from_path(path);
  if (format == MeshFormat::off || format == MeshFormat::stl)
    throw UsageError(
        path + ": OFF and STL files hold no materials; read them as regions (score --region)");
  PolyData data = parse(format, path, memory);
  return ReconstructionBuilder(data, path).build();
}

Reconstruction read_reconstruction(const std::string& path, const MemoryLimit& memory) {
  return read_reconstruction_file(path, memory).reconstruction;
}

Reconstruction read_region(const std::string& path, MaterialId material, int dimension,
                           const MemoryLimit& memory) {
  const MeshFormat format = mesh_format_from_path(path);
  if (dimension != 2 && dimension != 3)
    throw UsageError("a region's dimension must be 2 or 3, not " + std::to_string(dimension));
  if (material < 0 || material >= max_materials)
    throw UsageError("a region's material must be in [0, " + std::to_string(max_materials) +
                     "), not " + std::to_string(material));
  const PolyData data = parse(format, path, memory);
  return RegionBuilder(data, material, dimension, path).build();
}

Reconstruction merge(std::vector<Reconstruction> parts) {
  Reconstruction merged;
  if (parts.empty()) return merged;
  merged.dimension = parts.front().dimension;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Reconstruction& part = parts[i];
    if (part.dimension != merged.dimension)
      throw UsageError("cannot merge a " + std::to_string(part.dimension) + "D part into a " +
                       std::to_string(merged.dimension) + "D reconstruction");
    if (merged.points.size() + part.points.size() > std::size_t(max_mesh_points))
      throw UsageError("the merged reconstruction exceeds the mesh size limits (limits.h)");
    for (std::size_t m = 0; m < part.materials.size(); ++m) {
      if (m >= merged.materials.size()) merged.materials.resize(m + 1);
      std::string& name = merged.materials[m];
      if (!part.materials[m].empty() && !name.empty() && name != part.materials[m])
        throw UsageError("material " + std::to_string(m) + " is named both '" + name + "' and '" +
                         part.materials[m] + "'");
      if (name.empty()) name = std::move(part.materials[m]);
    }
    const auto shift = std::uint32_t(merged.points.size());
    merged.points.insert(merged.points.end(), part.points.begin(), part.points.end());
    for (Face f : part.faces) {
      for (std::uint32_t& v : f.vertex) v += shift;
      merged.faces.push_back(f);
    }
  }
  return merged;
}

}  // namespace vamir::inline meshio
