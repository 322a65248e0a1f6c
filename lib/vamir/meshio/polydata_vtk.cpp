// Legacy VTK polydata (`# vtk DataFile Version x.y`, DATASET POLYDATA), ASCII and BINARY
// (big-endian). Read: versions up to 4.2 (cells as counts + indices) and 5.x (OFFSETS and
// CONNECTIVITY); FIELD, SCALARS and the other attribute kinds; METADATA blocks are skipped.
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "vamir/limits.h"
#include "vamir/meshio/detail/mesh_scanner.h"
#include "vamir/meshio/detail/polydata.h"

namespace vamir::inline meshio::detail {
namespace {

enum class Kind { signed_integer, unsigned_integer, real, bit, text };

struct ValueKind {
  Kind kind = Kind::real;
  int size = 8;  ///< bytes per value in BINARY files (0 for bits and strings)
};

std::optional<ValueKind> legacy_type(std::string_view name) {
  struct Entry {
    std::string_view name;
    ValueKind type;
  };
  // long and unsigned_long are 8 bytes, as VTK writes them on LP64 systems; vtkIdType arrays
  // are written as 4-byte ints.
  static constexpr std::array<Entry, 22> table = {{
      {"bit", {Kind::bit, 0}},
      {"unsigned_char", {Kind::unsigned_integer, 1}},
      {"char", {Kind::signed_integer, 1}},
      {"signed_char", {Kind::signed_integer, 1}},
      {"unsigned_short", {Kind::unsigned_integer, 2}},
      {"short", {Kind::signed_integer, 2}},
      {"unsigned_int", {Kind::unsigned_integer, 4}},
      {"int", {Kind::signed_integer, 4}},
      {"unsigned_long", {Kind::unsigned_integer, 8}},
      {"long", {Kind::signed_integer, 8}},
      {"vtkidtype", {Kind::signed_integer, 4}},
      {"vtktypeint8", {Kind::signed_integer, 1}},
      {"vtktypeuint8", {Kind::unsigned_integer, 1}},
      {"vtktypeint16", {Kind::signed_integer, 2}},
      {"vtktypeuint16", {Kind::unsigned_integer, 2}},
      {"vtktypeint32", {Kind::signed_integer, 4}},
      {"vtktypeuint32", {Kind::unsigned_integer, 4}},
      {"vtktypeint64", {Kind::signed_integer, 8}},
      {"vtktypeuint64", {Kind::unsigned_integer, 8}},
      {"float", {Kind::real, 4}},
      {"double", {Kind::real, 8}},
      {"string", {Kind::text, 0}},
  }};
  for (const Entry& e : table)
    if (same_keyword(e.name, name)) return e.type;
  if (same_keyword(name, "utf8_string")) return ValueKind{Kind::text, 0};
  return std::nullopt;
}

class LegacyReader {
 public:
  LegacyReader(std::string_view bytes, const std::string& source, MemoryBudget& budget)
      : s_(bytes, source, &budget) {}

  PolyData read() {
    read_header();
    while (true) {
      s_.skip_whitespace();
      if (s_.at_end()) break;
      const auto tokens = header_line();
      const std::string_view keyword = tokens[0];
      if (same_keyword(keyword, "FIELD") && attributes_ == nullptr) {
        read_dataset_field(tokens);
      } else if (same_keyword(keyword, "POINTS")) {
        read_points(tokens);
      } else if (same_keyword(keyword, "VERTICES")) {
        read_cells(tokens, data_.verts);
      } else if (same_keyword(keyword, "LINES")) {
        read_cells(tokens, data_.lines);
      } else if (same_keyword(keyword, "POLYGONS")) {
        read_cells(tokens, data_.polys);
      } else if (same_keyword(keyword, "TRIANGLE_STRIPS")) {
        read_cells(tokens, data_.strips);
      } else if (same_keyword(keyword, "CELL_DATA") || same_keyword(keyword, "POINT_DATA")) {
        start_attributes(tokens);
      } else if (same_keyword(keyword, "METADATA")) {
        skip_metadata();
      } else if (attributes_ != nullptr) {
        read_attribute(tokens);
      } else {
        s_.fail("unexpected keyword " + quoted(keyword));
      }
    }
    check_attribute_counts();
    return std::move(data_);
  }

 private:
  void read_header() {
    const std::string_view magic = "# vtk DataFile Version";
    const std::string_view first = s_.line();
    if (first.substr(0, magic.size()) != magic)
      s_.fail("not a legacy VTK file (it does not start with '# vtk DataFile Version')");
    const auto version = split_words(first.substr(magic.size()));
    if (version.empty()) s_.fail("the header line has no file version");
    const auto major = parse_integer(version[0].substr(0, version[0].find('.')));
    if (!major || *major < 1) s_.fail("unreadable file version " + quoted(version[0]));
    offsets_layout_ = *major >= 5;
    if (s_.at_end()) s_.fail("the file ends after the header line");
    s_.line();  // the title
    const std::string_view encoding = s_.content_line();
    if (same_keyword(encoding, "BINARY")) {
      binary_ = true;
    } else if (!same_keyword(encoding, "ASCII")) {
      s_.fail("expected ASCII or BINARY, found " + quoted(encoding));
    }
    const auto dataset = split_words(s_.content_line());
    if (dataset.size() != 2 || !same_keyword(dataset[0], "DATASET"))
      s_.fail("expected 'DATASET POLYDATA'");
    if (!same_keyword(dataset[1], "POLYDATA"))
      s_.fail("the dataset is " + quoted(dataset[1]) + ", not POLYDATA");
  }

  std::vector<std::string_view> header_line() {
    const auto tokens = split_words(s_.content_line());
    if (tokens.empty()) s_.fail("expected a keyword");
    return tokens;
  }

  std::int64_t count_token(const std::vector<std::string_view>& tokens, std::size_t i,
                           std::string_view what) {
    if (i >= tokens.size())
      s_.fail(std::string(tokens[0]) + " line lacks the " + std::string(what));
    const auto value = parse_integer(tokens[i]);
    if (!value || *value < 0)
      s_.fail("expected a count for the " + std::string(what) + ", found " + quoted(tokens[i]));
    return *value;
  }

  ValueKind type_token(const std::vector<std::string_view>& tokens, std::size_t i) {
    if (i >= tokens.size()) s_.fail(std::string(tokens[0]) + " line lacks the data type");
    const auto type = legacy_type(tokens[i]);
    if (!type) s_.fail("unknown data type " + quoted(tokens[i]));
    return *type;
  }

  // Numeric values, as text tokens or big-endian binary; `count` is checked against the file
  // size before anything is allocated.
  std::vector<double> read_values(ValueKind type, std::int64_t count, std::int64_t limit,
                                  std::string_view what) {
    if (type.kind == Kind::text) s_.fail(std::string(what) + " cannot be strings");
    std::vector<double> values;
    if (!binary_) {
      s_.require_fits(count, 1, limit, what);
      values.reserve(std::size_t(count));
      for (std::int64_t i = 0; i < count; ++i) values.push_back(s_.real(what));
      return values;
    }
    if (type.kind == Kind::bit) {
      s_.require_fits((count + 7) / 8, 1, limit, what);
      const std::string_view raw = s_.take(std::size_t((count + 7) / 8), what);
      values.reserve(std::size_t(count));
      for (std::int64_t i = 0; i < count; ++i)
        values.push_back((static_cast<unsigned char>(raw[std::size_t(i / 8)]) >> (7 - i % 8)) & 1);
      return values;
    }
    s_.locate_by(Scanner::Locate::byte);
    s_.require_fits(count, type.size, limit, what);
    values.reserve(std::size_t(count));
    for (std::int64_t i = 0; i < count; ++i) values.push_back(binary_value(type, what));
    s_.locate_by(Scanner::Locate::line);
    return values;
  }

  double binary_value(ValueKind type, std::string_view what) {
    constexpr auto big = std::endian::big;
    switch (type.kind) {
      case Kind::real:
        return type.size == 4 ? double(s_.binary<float>(big, what)) : s_.binary<double>(big, what);
      case Kind::signed_integer:
        switch (type.size) {
          case 1:
            return s_.binary<std::int8_t>(big, what);
          case 2:
            return s_.binary<std::int16_t>(big, what);
          case 4:
            return s_.binary<std::int32_t>(big, what);
          default:
            return double(s_.binary<std::int64_t>(big, what));
        }
      default:
        switch (type.size) {
          case 1:
            return s_.binary<std::uint8_t>(big, what);
          case 2:
            return s_.binary<std::uint16_t>(big, what);
          case 4:
            return s_.binary<std::uint32_t>(big, what);
          default:
            return double(s_.binary<std::uint64_t>(big, what));
        }
    }
  }

  std::vector<std::int64_t> read_indices(ValueKind type, std::int64_t count,
                                         std::string_view what) {
    if (type.kind != Kind::signed_integer && type.kind != Kind::unsigned_integer)
      s_.fail(std::string(what) + " must have an integer type");
    std::vector<std::int64_t> values;
    s_.require_fits(count, binary_ ? type.size : 1, max_mesh_indices, what);
    values.reserve(std::size_t(count));
    if (binary_) s_.locate_by(Scanner::Locate::byte);
    for (std::int64_t i = 0; i < count; ++i) {
      const double v = binary_ ? binary_value(type, what) : double(s_.integer(what));
      if (!(v >= 0 && v <= double(max_mesh_indices))) s_.fail(std::string(what) + " out of range");
      values.push_back(std::int64_t(v));
    }
    s_.locate_by(Scanner::Locate::line);
    return values;
  }

  std::vector<std::string> read_strings(std::int64_t count, std::string_view what) {
    s_.require_fits(count, 1, max_mesh_points, what);
    s_.charge(count, sizeof(std::string), what);
    std::vector<std::string> strings;
    strings.reserve(std::size_t(count));
    for (std::int64_t i = 0; i < count; ++i) {
      if (!binary_) {
        if (s_.at_end()) s_.fail("the file ends inside " + std::string(what));
        strings.push_back(decode_name(s_.line()));
        continue;
      }
      // Each string is preceded by its length in a 1, 2, 4 or 8 byte big-endian header whose
      // two top bits give the header's size (11, 10, 01, 00).
      s_.locate_by(Scanner::Locate::byte);
      const auto first = std::uint8_t(s_.take(1, what)[0]);
      std::uint64_t length = first & 0x3F;
      const int extra = first >> 6 == 3 ? 0 : first >> 6 == 2 ? 1 : first >> 6 == 1 ? 3 : 7;
      for (int b = 0; b < extra; ++b) length = length << 8 | std::uint8_t(s_.take(1, what)[0]);
      if (length > s_.remaining()) s_.fail("the file ends inside " + std::string(what));
      strings.emplace_back(s_.take(std::size_t(length), what));
      s_.locate_by(Scanner::Locate::line);
    }
    return strings;
  }

  void read_dataset_field(const std::vector<std::string_view>& tokens) {
    const std::int64_t arrays = count_token(tokens, 2, "number of arrays");
    for (std::int64_t a = 0; a < arrays; ++a) {
      FieldArray field = read_field_array();
      if (field.name == "material_names" && field.strings) {
        if (std::int64_t(field.strings->size()) > max_materials)
          s_.fail("more than " + std::to_string(max_materials) + " material names");
        data_.material_names = std::move(*field.strings);
      } else if (field.name == "dimension" && field.numeric) {
        if (field.values.size() != 1 || !(std::abs(field.values[0]) < 1e9))
          s_.fail("the dimension field must hold one small integer");
        data_.dimension = std::int64_t(field.values[0]);
      }
    }
  }

  struct FieldArray {
    std::string name;
    int components = 1;
    std::vector<double> values;
    std::optional<std::vector<std::string>> strings;
    bool numeric = false;  ///< false for string arrays and VTK's NULL_ARRAY placeholders
  };

  FieldArray read_field_array() {
    const auto tokens = header_line();
    FieldArray field;
    field.name = decode_name(tokens[0]);
    if (tokens[0] == "NULL_ARRAY") return field;
    if (tokens.size() != 4) s_.fail("expected 'name components tuples type' for a field array");
    const std::int64_t components = count_token(tokens, 1, "number of components");
    const std::int64_t tuples = count_token(tokens, 2, "number of tuples");
    const ValueKind type = type_token(tokens, 3);
    if (components < 1 || components > 1024) s_.fail("unreasonable component count");
    field.components = int(components);
    s_.require_fits(tuples, components, max_mesh_indices, "field values");
    s_.charge(tuples * components, mesh_bytes_per_value, "field values");
    const std::string what = "field array " + quoted(field.name);
    if (type.kind == Kind::text) {
      field.strings = read_strings(tuples * components, what);
    } else {
      field.values = read_values(type, tuples * components, max_mesh_indices, what);
      field.numeric = true;
    }
    skip_optional_metadata();
    return field;
  }

  void read_points(const std::vector<std::string_view>& tokens) {
    const std::int64_t n = count_token(tokens, 1, "number of points");
    const ValueKind type = type_token(tokens, 2);
    s_.require_fits(n, binary_ ? 3 * std::max(type.size, 1) : 3, max_mesh_points, "points");
    s_.charge(n, mesh_bytes_per_point, "points");
    const std::vector<double> xyz =
        read_values(type, 3 * n, 3 * max_mesh_points, "point coordinates");
    data_.points.resize(std::size_t(n));
    for (std::size_t i = 0; i < data_.points.size(); ++i)
      data_.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    skip_optional_metadata();
  }

  void read_cells(const std::vector<std::string_view>& tokens, Cells& cells) {
    const std::string what = std::string(tokens[0]);
    if (cells.count() > 0) s_.fail(what + " given twice");
    const std::int64_t first = count_token(tokens, 1, "number of cells");
    const std::int64_t second = count_token(tokens, 2, "size");
    if (offsets_layout_) {
      read_offsets_layout(first, second, cells, what);
    } else {
      read_counts_layout(first, second, cells, what);
    }
  }

  // Versions 5.x: `KEY offsets connectivity`, then OFFSETS <type> and CONNECTIVITY <type>.
  void read_offsets_layout(std::int64_t offset_count, std::int64_t size, Cells& cells,
                           const std::string& what) {
    s_.require_fits(offset_count, 1, max_mesh_faces + 1, what + " offsets");
    s_.charge(offset_count, mesh_bytes_per_cell, what + " offsets");
    s_.charge(size, mesh_bytes_per_index, what + " connectivity entries");
    auto offset_line = header_line();
    if (!same_keyword(offset_line[0], "OFFSETS")) s_.fail("expected OFFSETS after " + what);
    std::vector<std::int64_t> offsets =
        read_indices(type_token(offset_line, 1), offset_count, what + " offsets");
    auto connectivity_line = header_line();
    if (!same_keyword(connectivity_line[0], "CONNECTIVITY"))
      s_.fail("expected CONNECTIVITY after the " + what + " offsets");
    std::vector<std::int64_t> connectivity =
        read_indices(type_token(connectivity_line, 1), size, what + " connectivity");
    if (offsets.empty()) offsets.push_back(0);
    if (offsets.front() != 0 || offsets.back() != size)
      s_.fail(what + " offsets must run from 0 to the connectivity size " + std::to_string(size));
    for (std::size_t i = 1; i < offsets.size(); ++i)
      if (offsets[i] < offsets[i - 1])
        s_.fail(what + " offsets decrease at cell " + std::to_string(i));
    cells.offsets = std::move(offsets);
    cells.connectivity = std::move(connectivity);
  }

  // Versions up to 4.2: `KEY cells size`, then for each cell its point count and its indices.
  void read_counts_layout(std::int64_t n, std::int64_t size, Cells& cells,
                          const std::string& what) {
    s_.require_fits(n, binary_ ? 4 : 1, max_mesh_faces, what);
    s_.charge(n, mesh_bytes_per_cell, what);
    s_.charge(size, mesh_bytes_per_index, what + " size entries");
    const std::vector<std::int64_t> values = read_indices({Kind::signed_integer, 4}, size, what);
    cells.offsets.reserve(std::size_t(n + 1));
    cells.connectivity.reserve(values.size() - std::min(values.size(), std::size_t(n)));
    std::size_t at = 0;
    for (std::int64_t c = 0; c < n; ++c) {
      if (at >= values.size() || values[at] > std::int64_t(values.size() - at - 1))
        s_.fail(what + ": cell " + std::to_string(c) + " runs past the declared size " +
                std::to_string(size));
      const std::size_t points = std::size_t(values[at]);
      cells.add({values.data() + at + 1, points});
      at += points + 1;
    }
    if (at != values.size())
      s_.fail(what + " declares size " + std::to_string(size) + " but its cells use " +
              std::to_string(at));
  }

  void start_attributes(const std::vector<std::string_view>& tokens) {
    const bool cell = same_keyword(tokens[0], "CELL_DATA");
    const std::int64_t n = count_token(tokens, 1, "number of values");
    (cell ? cell_data_count_ : point_data_count_) = n;
    attributes_ = cell ? &data_.cell_arrays : &data_.point_arrays;
    attribute_count_ = n;
  }

  void read_attribute(const std::vector<std::string_view>& tokens) {
    const std::string_view keyword = tokens[0];
    const std::int64_t n = attribute_count_;
    const auto name_token = [&]() {
      if (tokens.size() < 2) s_.fail(std::string(keyword) + " line lacks the name");
      return decode_name(tokens[1]);
    };
    if (same_keyword(keyword, "FIELD")) {
      const std::int64_t arrays = count_token(tokens, 2, "number of arrays");
      for (std::int64_t a = 0; a < arrays; ++a) {
        FieldArray field = read_field_array();
        if (field.numeric)
          attributes_->push_back(
              {field.name, field.components, ValueType::float64, std::move(field.values)});
      }
    } else if (same_keyword(keyword, "SCALARS")) {
      const std::string name = name_token();
      const ValueKind type = type_token(tokens, 2);
      const std::int64_t components = tokens.size() > 3 ? count_token(tokens, 3, "components") : 1;
      if (components < 1 || components > 4) s_.fail("SCALARS must have 1 to 4 components");
      if (s_.next_line_starts_with("LOOKUP_TABLE")) s_.content_line();
      add_attribute(name, int(components), type, n);
    } else if (same_keyword(keyword, "VECTORS") || same_keyword(keyword, "NORMALS")) {
      add_attribute(name_token(), 3, type_token(tokens, 2), n);
    } else if (same_keyword(keyword, "TENSORS")) {
      add_attribute(name_token(), 9, type_token(tokens, 2), n);
    } else if (same_keyword(keyword, "TENSORS6")) {
      add_attribute(name_token(), 6, type_token(tokens, 2), n);
    } else if (same_keyword(keyword, "TEXTURE_COORDINATES")) {
      const std::int64_t dimension = count_token(tokens, 2, "dimension");
      if (dimension < 1 || dimension > 3)
        s_.fail("TEXTURE_COORDINATES must have 1 to 3 dimensions");
      add_attribute(name_token(), int(dimension), type_token(tokens, 3), n);
    } else if (same_keyword(keyword, "GLOBAL_IDS") || same_keyword(keyword, "PEDIGREE_IDS")) {
      const ValueKind type = type_token(tokens, 2);
      if (type.kind == Kind::text) {
        read_strings(n, std::string(keyword));
        skip_optional_metadata();
      } else {
        add_attribute(name_token(), 1, type, n);
      }
    } else if (same_keyword(keyword, "COLOR_SCALARS")) {
      const std::int64_t components = count_token(tokens, 2, "number of values");
      if (components < 1 || components > 4) s_.fail("COLOR_SCALARS must have 1 to 4 values");
      add_attribute(name_token(), int(components), {Kind::unsigned_integer, 1}, n);
    } else if (same_keyword(keyword, "LOOKUP_TABLE")) {
      const std::int64_t size = count_token(tokens, 2, "table size");
      read_values({binary_ ? Kind::unsigned_integer : Kind::real, 1}, 4 * size, 4 * max_materials,
                  "lookup table");
    } else {
      s_.fail("unexpected keyword " + quoted(keyword));
    }
  }

  void add_attribute(std::string name, int components, ValueKind type, std::int64_t n) {
    const std::string what = "array " + quoted(name);
    s_.require_fits(n, binary_ ? components * std::max(type.size, 1) : components,
                    max_mesh_indices / components, what);
    s_.charge(n * components, mesh_bytes_per_value, what + " values");
    attributes_->push_back({std::move(name), components, ValueType::float64,
                            read_values(type, n * components, max_mesh_indices, what)});
    skip_optional_metadata();
  }

  void skip_optional_metadata() {
    if (s_.next_line_starts_with("METADATA")) {
      s_.content_line();
      skip_metadata();
    }
  }

  // A METADATA block (component names, information keys) ends at the first empty line.
  void skip_metadata() {
    while (!s_.at_end()) {
      const std::string_view text = s_.line();
      if (split_words(text).empty()) break;
    }
  }

  void check_attribute_counts() {
    if (cell_data_count_ && *cell_data_count_ != data_.cell_count())
      s_.fail("CELL_DATA " + std::to_string(*cell_data_count_) + " differs from the " +
              std::to_string(data_.cell_count()) + " cells");
    if (point_data_count_ && *point_data_count_ != std::int64_t(data_.points.size()))
      s_.fail("POINT_DATA " + std::to_string(*point_data_count_) + " differs from the " +
              std::to_string(data_.points.size()) + " points");
  }

  Scanner s_;
  PolyData data_;
  bool binary_ = false;
  bool offsets_layout_ = false;
  std::vector<Array>* attributes_ = nullptr;
  std::int64_t attribute_count_ = 0;
  std::optional<std::int64_t> cell_data_count_, point_data_count_;
};

// Writing.

class LegacyWriter {
 public:
  LegacyWriter(std::ostream& out, Encoding encoding)
      : out_(out), binary_(encoding == Encoding::binary) {}

  void write(const PolyData& data) {
    out_ << "# vtk DataFile Version 4.2\nvamir reconstruction\n"
         << (binary_ ? "BINARY" : "ASCII") << "\nDATASET POLYDATA\n";
    write_dataset_field(data);
    out_ << "POINTS " << data.points.size() << " double\n";
    std::vector<double> xyz;
    xyz.reserve(3 * data.points.size());
    for (const Vec3& p : data.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    write_values(xyz, ValueType::float64, 3);
    write_cells("VERTICES", data.verts);
    write_cells("LINES", data.lines);
    write_cells("POLYGONS", data.polys);
    write_cells("TRIANGLE_STRIPS", data.strips);
    // Cell arrays last: the materials then end the file, so a cut file lacks them and fails.
    write_arrays("POINT_DATA", std::int64_t(data.points.size()), data.point_arrays);
    write_arrays("CELL_DATA", data.cell_count(), data.cell_arrays);
  }

 private:
  void write_dataset_field(const PolyData& data) {
    const int arrays = int(data.material_names.has_value()) + int(data.dimension.has_value());
    if (arrays == 0) return;
    out_ << "FIELD FieldData " << arrays << "\n";
    if (data.material_names) {
      out_ << "material_names 1 " << data.material_names->size() << " string\n";
      for (const std::string& name : *data.material_names) write_string(name);
      if (binary_) out_ << "\n";
    }
    if (data.dimension) {
      out_ << "dimension 1 1 int\n";
      write_values({double(*data.dimension)}, ValueType::int32, 1);
    }
  }

  void write_string(const std::string& text) {
    if (!binary_) {
      out_ << encode_name(text) << "\n";
      return;
    }
    const std::uint64_t n = text.size();
    if (n < (1u << 6)) {
      put_big(std::uint8_t(0xC0 | n));
    } else if (n < (1u << 14)) {
      put_big(std::uint16_t(0x8000 | n));
    } else if (n < (1u << 30)) {
      put_big(std::uint32_t(0x40000000u | n));
    } else {
      put_big(n);
    }
    out_.write(text.data(), std::streamsize(text.size()));
  }

  template <class T>
  void put_big(T value) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (std::endian::native != std::endian::big)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    out_.write(reinterpret_cast<const char*>(b), sizeof(T));
  }

  void put_text(double value, ValueType type, bool last_in_row) {
    char buffer[32];
    const auto end = type == ValueType::int32
                         ? std::to_chars(buffer, buffer + sizeof buffer, std::int32_t(value)).ptr
                         : std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    *end = last_in_row ? '\n' : ' ';
    out_.write(buffer, end + 1 - buffer);
  }

  void write_values(const std::vector<double>& values, ValueType type, int per_row) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!binary_) {
        put_text(values[i], type, (i + 1) % std::size_t(per_row) == 0 || i + 1 == values.size());
      } else if (type == ValueType::int32) {
        put_big(std::int32_t(values[i]));
      } else {
        put_big(values[i]);
      }
    }
    if (binary_ || values.empty()) out_ << "\n";
  }

  void write_cells(std::string_view keyword, const Cells& cells) {
    if (cells.count() == 0) return;
    out_ << keyword << " " << cells.count() << " "
         << cells.count() + std::int64_t(cells.connectivity.size()) << "\n";
    for (std::int64_t c = 0; c < cells.count(); ++c) {
      const auto cell = cells.cell(c);
      if (binary_) {
        put_big(std::int32_t(cell.size()));
        for (const std::int64_t v : cell) put_big(std::int32_t(v));
      } else {
        out_ << cell.size();
        for (const std::int64_t v : cell) out_ << ' ' << v;
        out_ << '\n';
      }
    }
    if (binary_) out_ << "\n";
  }

  void write_arrays(std::string_view keyword, std::int64_t count,
                    const std::vector<Array>& arrays) {
    if (arrays.empty()) return;
    out_ << keyword << " " << count << "\nFIELD FieldData " << arrays.size() << "\n";
    for (const Array& a : arrays) {
      out_ << encode_name(a.name) << " " << a.components << " " << count << " "
           << (a.type == ValueType::int32 ? "int" : "double") << "\n";
      write_values(a.values, a.type, 9);
    }
  }

  std::ostream& out_;
  bool binary_;
};

}  // namespace

PolyData read_vtk_legacy(std::string_view bytes, const std::string& source, MemoryBudget& budget) {
  return LegacyReader(bytes, source, budget).read();
}

void write_vtk_legacy(const PolyData& data, std::ostream& out, Encoding encoding) {
  LegacyWriter(out, encoding).write(data);
}

}  // namespace vamir::inline meshio::detail
