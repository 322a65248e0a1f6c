// PLY (ascii, binary_little_endian, binary_big_endian). Read: `vertex` (x, y, z and other scalar
// properties as point arrays), `face` (a vertex_indices or vertex_index list; scalar properties
// as cell arrays), `edge` (vertex1, vertex2; scalar properties as cell arrays); other elements
// are read past. Comments `vamir dimension <d>` and `vamir material <id> <name>` carry the
// dimension and the material names.
#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <map>

#include "vamir/limits.h"
#include "vamir/meshio/detail/mesh_scanner.h"
#include "vamir/meshio/detail/polydata.h"

namespace vamir::inline meshio::detail {
namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyTypeName {
  std::string_view name;
  PlyType type;
  int size;
};

constexpr std::array<PlyTypeName, 16> ply_types = {{
    {"char", PlyType::int8, 1},
    {"int8", PlyType::int8, 1},
    {"uchar", PlyType::uint8, 1},
    {"uint8", PlyType::uint8, 1},
    {"short", PlyType::int16, 2},
    {"int16", PlyType::int16, 2},
    {"ushort", PlyType::uint16, 2},
    {"uint16", PlyType::uint16, 2},
    {"int", PlyType::int32, 4},
    {"int32", PlyType::int32, 4},
    {"uint", PlyType::uint32, 4},
    {"uint32", PlyType::uint32, 4},
    {"float", PlyType::float32, 4},
    {"float32", PlyType::float32, 4},
    {"double", PlyType::float64, 8},
    {"float64", PlyType::float64, 8},
}};

struct Property {
  std::string name;
  PlyTypeName type;
  std::optional<PlyTypeName> list_count;  ///< set for list properties
};

struct ElementDeclaration {
  std::string name;
  std::int64_t count = 0;
  std::vector<Property> properties;
};

enum class PlyFormat { ascii, little, big };

class PlyReader {
 public:
  PlyReader(std::string_view bytes, const std::string& source, MemoryBudget& budget)
      : s_(bytes, source, &budget) {}

  PolyData read() {
    read_header();
    if (format_ != PlyFormat::ascii) s_.locate_by(Scanner::Locate::byte);
    for (const ElementDeclaration& e : elements_) read_element(e);
    assemble_cell_arrays();
    return std::move(data_);
  }

 private:
  void read_header() {
    if (s_.line() != "ply") s_.fail("not a PLY file (it does not start with 'ply')");
    std::map<std::int64_t, std::string> names;
    while (true) {
      if (s_.at_end()) s_.fail("the file ends before end_header");
      const std::string_view text = s_.line();
      const auto tokens = split_words(text);
      if (tokens.empty()) continue;
      const std::string_view key = tokens[0];
      if (key == "end_header") break;
      if (key == "format") {
        if (tokens.size() != 3) s_.fail("malformed format line");
        if (tokens[1] == "ascii") {
          format_ = PlyFormat::ascii;
        } else if (tokens[1] == "binary_little_endian") {
          format_ = PlyFormat::little;
        } else if (tokens[1] == "binary_big_endian") {
          format_ = PlyFormat::big;
        } else {
          s_.fail("unknown PLY format " + quoted(tokens[1]));
        }
        have_format_ = true;
      } else if (key == "comment") {
        read_comment(tokens, names);
      } else if (key == "obj_info") {
        continue;
      } else if (key == "element") {
        if (tokens.size() != 3) s_.fail("malformed element line");
        const auto count = parse_integer(tokens[2]);
        if (!count || *count < 0 || *count > max_mesh_indices)
          s_.fail("element " + quoted(tokens[1]) + " has an unreasonable count " +
                  quoted(tokens[2]));
        elements_.push_back({std::string(tokens[1]), *count, {}});
      } else if (key == "property") {
        read_property(tokens);
      } else {
        s_.fail("unknown header line " + quoted(text));
      }
    }
    if (!have_format_) s_.fail("the header has no format line");
    if (!names.empty()) {
      std::vector<std::string> list;
      for (const auto& [id, name] : names) {
        if (id != std::int64_t(list.size()))
          s_.fail("material names must be numbered 0, 1, 2, ...");
        list.push_back(name);
      }
      data_.material_names = std::move(list);
    }
  }

  void read_comment(const std::vector<std::string_view>& tokens,
                    std::map<std::int64_t, std::string>& names) {
    if (tokens.size() < 2 || tokens[1] != "vamir") return;
    if (tokens.size() == 4 && tokens[2] == "dimension") {
      const auto d = parse_integer(tokens[3]);
      if (!d) s_.fail("malformed dimension comment");
      data_.dimension = *d;
    } else if (tokens.size() == 5 && tokens[2] == "material") {
      const auto id = parse_integer(tokens[3]);
      if (!id || *id < 0 || *id >= max_materials || names.count(*id))
        s_.fail("malformed or repeated material comment");
      names[*id] = decode_name(tokens[4]);
    }
  }

  PlyTypeName type_named(std::string_view name) {
    for (const PlyTypeName& t : ply_types)
      if (t.name == name) return t;
    s_.fail("unknown property type " + quoted(name));
  }

  void read_property(const std::vector<std::string_view>& tokens) {
    if (elements_.empty()) s_.fail("a property before any element");
    Property p;
    if (tokens.size() == 5 && tokens[1] == "list") {
      p.list_count = type_named(tokens[2]);
      if (p.list_count->type == PlyType::float32 || p.list_count->type == PlyType::float64)
        s_.fail("a list count must have an integer type");
      p.type = type_named(tokens[3]);
      p.name = tokens[4];
    } else if (tokens.size() == 3) {
      p.type = type_named(tokens[1]);
      p.name = tokens[2];
    } else {
      s_.fail("malformed property line");
    }
    elements_.back().properties.push_back(std::move(p));
  }

  double value(const PlyTypeName& type, std::string_view what) {
    if (format_ == PlyFormat::ascii) return s_.real(what);
    const std::endian order = format_ == PlyFormat::little ? std::endian::little : std::endian::big;
    switch (type.type) {
      case PlyType::int8:
        return s_.binary<std::int8_t>(order, what);
      case PlyType::uint8:
        return s_.binary<std::uint8_t>(order, what);
      case PlyType::int16:
        return s_.binary<std::int16_t>(order, what);
      case PlyType::uint16:
        return s_.binary<std::uint16_t>(order, what);
      case PlyType::int32:
        return s_.binary<std::int32_t>(order, what);
      case PlyType::uint32:
        return s_.binary<std::uint32_t>(order, what);
      case PlyType::float32:
        return s_.binary<float>(order, what);
      case PlyType::float64:
        return s_.binary<double>(order, what);
    }
    return 0;
  }

  void read_element(const ElementDeclaration& e) {
    std::int64_t least_bytes = 0;
    for (const Property& p : e.properties)
      least_bytes +=
          format_ == PlyFormat::ascii ? 1 : (p.list_count ? p.list_count->size : p.type.size);
    s_.require_fits(e.count, std::max<std::int64_t>(least_bytes, 1), max_mesh_indices,
                    "'" + e.name + "' elements");
    const bool vertex = e.name == "vertex";
    const bool face = e.name == "face";
    const bool edge = e.name == "edge";
    std::array<int, 3> xyz = {-1, -1, -1};
    int indices = -1;
    std::array<int, 2> ends = {-1, -1};
    for (int i = 0; i < int(e.properties.size()); ++i) {
      const Property& p = e.properties[std::size_t(i)];
      if (vertex && !p.list_count && (p.name == "x" || p.name == "y" || p.name == "z")) {
        xyz[std::size_t(p.name[0] - 'x')] = i;
      } else if (face && p.list_count && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        indices = i;
      } else if (edge && !p.list_count && (p.name == "vertex1" || p.name == "vertex2")) {
        ends[std::size_t(p.name.back() - '1')] = i;
      }
    }
    if (vertex && std::count(xyz.begin(), xyz.end(), -1) > 0)
      s_.fail("the vertex element lacks x, y or z");
    if (face && indices < 0) s_.fail("the face element has no vertex_indices list");
    if (edge && std::count(ends.begin(), ends.end(), -1) > 0)
      s_.fail("the edge element lacks vertex1 or vertex2");
    const bool kept = vertex || face || edge;
    charge(e, kept);
    if (vertex) data_.points.reserve(std::size_t(e.count));
    std::map<std::string, std::vector<double>>& arrays = vertex ? point_arrays_
                                                         : face ? face_arrays_
                                                                : edge_arrays_;
    std::vector<std::vector<double>*> columns(e.properties.size(), nullptr);
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const int index = int(i);
      const bool geometry =
          std::count(xyz.begin(), xyz.end(), index) + std::count(ends.begin(), ends.end(), index) >
          0;
      if (kept && !e.properties[i].list_count && !geometry) {
        columns[i] = &arrays[e.properties[i].name];
        columns[i]->reserve(std::size_t(e.count));
      }
    }
    std::vector<std::int64_t> list;
    const std::string what = "'" + e.name + "' data";
    for (std::int64_t n = 0; n < e.count; ++n) {
      Vec3 point;
      std::array<std::int64_t, 2> segment{};
      for (int i = 0; i < int(e.properties.size()); ++i) {
        const Property& p = e.properties[std::size_t(i)];
        if (p.list_count) {
          const double length = value(*p.list_count, what);
          if (!(length >= 0) || length > double(s_.remaining()))
            s_.fail(what + ": a list of unreasonable length");
          list.clear();
          for (std::int64_t k = 0; k < std::int64_t(length); ++k) {
            const double v = value(p.type, what);
            if (i == indices && !(v >= 0 && v <= double(max_mesh_indices)))
              s_.fail(what + ": a vertex index out of range");
            list.push_back(std::int64_t(v));
            // charge() counts three references per face; longer polygons are charged as read.
            if (i == indices && k >= 3)
              s_.charge_growth(++extra_references_, mesh_bytes_per_index,
                               "polygon vertex references beyond three");
          }
          if (i == indices) data_.polys.add(list);
          continue;
        }
        const double v = value(p.type, what);
        if (columns[std::size_t(i)]) columns[std::size_t(i)]->push_back(v);
        if (vertex && i == xyz[0]) point.x = v;
        if (vertex && i == xyz[1]) point.y = v;
        if (vertex && i == xyz[2]) point.z = v;
        for (std::size_t k = 0; k < 2; ++k)
          if (edge && i == ends[k]) {
            if (!(v >= 0 && v <= double(max_mesh_indices)))
              s_.fail(what + ": a vertex index out of range");
            segment[k] = std::int64_t(v);
          }
      }
      if (vertex) data_.points.push_back(point);
      if (edge) data_.lines.add(segment);
    }
    if (vertex) {
      for (auto& [name, values] : point_arrays_)
        data_.point_arrays.push_back({name, 1, ValueType::float64, std::move(values)});
      point_arrays_.clear();
    }
  }

  // What reading keeps of each of the element's items: a point, a triangle or a segment, and a
  // value per other scalar property.
  void charge(const ElementDeclaration& e, bool kept) {
    if (!kept) return;
    const std::int64_t scalars = std::count_if(e.properties.begin(), e.properties.end(),
                                               [](const Property& p) { return !p.list_count; });
    const std::int64_t held =
        e.name == "vertex" ? mesh_bytes_per_point + (scalars - 3) * mesh_bytes_per_value
        : e.name == "face"
            ? mesh_bytes_per_cell + 3 * mesh_bytes_per_index + scalars * mesh_bytes_per_value
            : mesh_bytes_per_cell + 2 * mesh_bytes_per_index + (scalars - 2) * mesh_bytes_per_value;
    s_.charge(e.count, held, "'" + e.name + "' elements");
  }

  // Cell arrays run over the lines (edges) and then the polygons (faces); a property is kept
  // when every kind of cell present has it.
  void assemble_cell_arrays() {
    const bool lines = data_.lines.count() > 0;
    const bool polys = data_.polys.count() > 0;
    for (auto& [name, values] : lines ? edge_arrays_ : face_arrays_) {
      std::vector<double> all = std::move(values);
      if (lines && polys) {
        const auto other = face_arrays_.find(name);
        if (other == face_arrays_.end()) continue;
        all.insert(all.end(), other->second.begin(), other->second.end());
      }
      data_.cell_arrays.push_back({name, 1, ValueType::float64, std::move(all)});
    }
  }

  Scanner s_;
  PolyData data_;
  PlyFormat format_ = PlyFormat::ascii;
  bool have_format_ = false;
  std::vector<ElementDeclaration> elements_;
  std::map<std::string, std::vector<double>> point_arrays_, face_arrays_, edge_arrays_;
  std::size_t extra_references_ = 0;
};

// Writing.

class PlyWriter {
 public:
  PlyWriter(std::ostream& out, Encoding encoding)
      : out_(out), binary_(encoding == Encoding::binary) {}

  void write(const PolyData& data) {
    const std::int64_t lines = data.lines.count();
    out_ << "ply\nformat " << (binary_ ? "binary_little_endian" : "ascii") << " 1.0\n"
         << "comment vamir reconstruction\n";
    if (data.dimension) out_ << "comment vamir dimension " << *data.dimension << "\n";
    if (data.material_names)
      for (std::size_t i = 0; i < data.material_names->size(); ++i)
        out_ << "comment vamir material " << i << " " << encode_name((*data.material_names)[i])
             << "\n";
    out_ << "element vertex " << data.points.size()
         << "\nproperty double x\nproperty double y\nproperty double z\n";
    for (const Array& a : data.point_arrays) out_ << "property double " << a.name << "\n";
    if (lines > 0) {
      out_ << "element edge " << lines << "\nproperty int vertex1\nproperty int vertex2\n";
      declare(data.cell_arrays);
    }
    if (data.polys.count() > 0 || lines == 0) {
      out_ << "element face " << data.polys.count() << "\nproperty list uchar int vertex_indices\n";
      declare(data.cell_arrays);
    }
    out_ << "end_header\n";
    for (std::size_t i = 0; i < data.points.size(); ++i) {
      const Vec3& p = data.points[i];
      for (const double c : {p.x, p.y, p.z}) put(c, ValueType::float64);
      for (const Array& a : data.point_arrays) put(a.values[i], ValueType::float64);
      end_row();
    }
    for (std::int64_t c = 0; c < lines; ++c) {
      for (const std::int64_t v : data.lines.cell(c)) put(double(v), ValueType::int32);
      put_cell_values(data.cell_arrays, c);
    }
    for (std::int64_t c = 0; c < data.polys.count(); ++c) {
      const auto cell = data.polys.cell(c);
      if (binary_) {
        out_.put(char(std::uint8_t(cell.size())));
      } else {
        out_ << cell.size() << ' ';
      }
      for (const std::int64_t v : cell) put(double(v), ValueType::int32);
      put_cell_values(data.cell_arrays, lines + c);
    }
  }

 private:
  void declare(const std::vector<Array>& arrays) {
    for (const Array& a : arrays)
      out_ << "property " << (a.type == ValueType::int32 ? "int " : "double ") << a.name << "\n";
  }

  void put_cell_values(const std::vector<Array>& arrays, std::int64_t cell) {
    for (const Array& a : arrays) put(a.values[std::size_t(cell)], a.type);
    end_row();
  }

  void put(double value, ValueType type) {
    if (binary_) {
      char b[8];
      if (type == ValueType::int32) {
        const auto i = std::int32_t(value);
        std::memcpy(b, &i, 4);
      } else {
        std::memcpy(b, &value, 8);
      }
      const int size = type == ValueType::int32 ? 4 : 8;
      if (std::endian::native != std::endian::little) std::reverse(b, b + size);
      out_.write(b, size);
      return;
    }
    char buffer[32];
    char* end = type == ValueType::int32
                    ? std::to_chars(buffer, buffer + sizeof buffer, std::int32_t(value)).ptr
                    : std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    *end++ = ' ';
    out_.write(buffer, end - buffer);
  }

  void end_row() {
    if (!binary_) out_ << '\n';
  }

  std::ostream& out_;
  bool binary_;
};

}  // namespace

PolyData read_ply(std::string_view bytes, const std::string& source, MemoryBudget& budget) {
  return PlyReader(bytes, source, budget).read();
}

void write_ply(const PolyData& data, std::ostream& out, Encoding encoding) {
  PlyWriter(out, encoding).write(data);
}

}  // namespace vamir::inline meshio::detail
