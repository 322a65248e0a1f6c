#include "vamir/io/detail/vtk_legacy.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

#include "vamir/error.h"
#include "vamir/io/detail/vtk_unstructured.h"

namespace vamir::inline io::detail {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v';
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// VTK writes names with blanks and special characters as %XX (vtkDataWriter::EncodeString).
std::string decode_name(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    unsigned value = 0;
    if (s[i] == '%' && i + 2 < s.size() &&
        std::from_chars(s.data() + i + 1, s.data() + i + 3, value, 16).ptr == s.data() + i + 3) {
      out += char(value);
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// A legacy data type: a numeric VtkScalar, or a string array (read past).
struct LegacyType {
  VtkScalar scalar = VtkScalar::float64;
  bool string = false;
};

std::optional<LegacyType> legacy_type(std::string_view name) {
  static const std::pair<std::string_view, VtkScalar> numeric[] = {
      {"unsigned_char", VtkScalar::uint8},   {"char", VtkScalar::int8},
      {"signed_char", VtkScalar::int8},      {"short", VtkScalar::int16},
      {"unsigned_short", VtkScalar::uint16}, {"int", VtkScalar::int32},
      {"unsigned_int", VtkScalar::uint32},   {"long", VtkScalar::int64},
      {"unsigned_long", VtkScalar::uint64},  {"vtkidtype", VtkScalar::int32},
      {"vtktypeint64", VtkScalar::int64},    {"vtktypeuint64", VtkScalar::uint64},
      {"float", VtkScalar::float32},         {"double", VtkScalar::float64},
  };
  for (const auto& [n, scalar] : numeric)
    if (n == name) return LegacyType{scalar, false};
  if (name == "string" || name == "utf8_string") return LegacyType{VtkScalar::uint8, true};
  return std::nullopt;
}

class LegacyReader {
 public:
  LegacyReader(std::string_view in, const std::string& source, MemoryBudget& budget)
      : in_(in), source_(source), budget_(budget) {}

  VtkCellData read() {
    header();
    const Grid grid = dataset();
    VtkCellData data{grid, {}};
    while (!at_end()) {
      const std::string section = keyword("CELL_DATA or POINT_DATA");
      if (section == "cell_data") {
        const std::int64_t n = integer("the CELL_DATA count");
        if (n != grid.cell_count())
          fail("CELL_DATA declares " + std::to_string(n) + " cells for a grid of " +
               std::to_string(grid.cell_count()));
        attributes(n, &data.arrays);
      } else if (section == "point_data") {
        const std::int64_t n = integer("the POINT_DATA count");
        if (n != max_points_)
          fail("POINT_DATA declares " + std::to_string(n) + " points for a grid of " +
               std::to_string(max_points_));
        attributes(n, nullptr);
      } else {
        fail("unexpected '" + section + "' where CELL_DATA or POINT_DATA was expected");
      }
    }
    if (!order_.empty()) to_grid_order(data.arrays, order_);
    return data;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ": " + what + " (legacy VTK, byte " + std::to_string(pos_) + ")");
  }

  void skip_space() {
    while (pos_ < in_.size() && is_space(in_[pos_])) ++pos_;
  }
  bool at_end() {
    skip_space();
    return pos_ >= in_.size();
  }
  std::string_view token(std::string_view what) {
    skip_space();
    if (pos_ >= in_.size()) fail("the file ends where " + std::string(what) + " was expected");
    const std::size_t begin = pos_;
    while (pos_ < in_.size() && !is_space(in_[pos_])) ++pos_;
    // VTK ends every line with a newline: a word running into the end of the file was cut.
    if (pos_ >= in_.size())
      fail("the file ends inside '" + std::string(in_.substr(begin, 40)) + "' (truncated?)");
    return in_.substr(begin, pos_ - begin);
  }
  std::string keyword(std::string_view what) { return lower(token(what)); }
  void expect(std::string_view word) {
    const std::string got = keyword(word);
    if (got != lower(word)) fail("expected " + std::string(word) + ", found '" + got + "'");
  }
  std::int64_t integer(std::string_view what) {
    const std::string_view t = token(what);
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size())
      fail("'" + std::string(t) + "' is not an integer (" + std::string(what) + ")");
    return value;
  }
  double real(std::string_view what) {
    const std::string_view t = token(what);
    double value = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size())
      fail("'" + std::string(t) + "' is not a number (" + std::string(what) + ")");
    return value;
  }
  // The rest of the current line without its end of line; moves past the '\n'.
  std::string_view line() {
    const std::size_t begin = pos_;
    const std::size_t end = in_.find('\n', pos_);
    if (end == std::string_view::npos) fail("the file ends inside a line (truncated?)");
    pos_ = end + 1;
    std::string_view l = in_.substr(begin, end - begin);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
  }
  // Binary values start on the line after their header line.
  void start_data() {
    if (!binary_) return;
    const std::size_t end = in_.find('\n', pos_);
    if (end == std::string_view::npos) fail("the file ends before the binary data");
    pos_ = end + 1;
  }
  std::int64_t remaining() const { return std::int64_t(in_.size() - pos_); }
  // An upper bound of the values the rest of the file can hold.
  std::int64_t available(const LegacyType& type) const {
    if (type.string) return remaining();
    return binary_ ? remaining() / size_of(type.scalar) : (remaining() + 1) / 2;
  }

  void header() {
    if (!is_vtk_legacy(in_)) fail("does not start with '# vtk DataFile Version'");
    line();
    if (pos_ >= in_.size()) fail("the file ends after its first line");
    line();  // the title
    const std::string encoding = keyword("ASCII or BINARY");
    if (encoding == "binary")
      binary_ = true;
    else if (encoding != "ascii")
      fail("the third line is '" + encoding + "', not ASCII or BINARY");
  }

  LegacyType type(std::string_view array) {
    const std::string name = keyword("a data type");
    if (name == "bit")
      fail("array '" + std::string(array) + "' has type bit, which vamir does not read");
    const auto t = legacy_type(name);
    if (!t) fail("array '" + std::string(array) + "' has unknown data type '" + name + "'");
    return *t;
  }

  // Reads `count` values (into out, or past them when out is null) after their header line.
  void values(const LegacyType& t, std::int64_t count, double* out, const std::string& array) {
    if (t.string) return strings(count, array);
    if (binary_) {
      const std::size_t bytes = std::size_t(count) * size_of(t.scalar);
      if (bytes > in_.size() - pos_)
        fail("array '" + array + "' needs " + std::to_string(bytes) + " bytes but the file has " +
             std::to_string(in_.size() - pos_) + " left");
      if (out)
        decode_values(reinterpret_cast<const std::uint8_t*>(in_.data() + pos_), t.scalar, true,
                      count, out);
      pos_ += bytes;
      return;
    }
    for (std::int64_t i = 0; i < count; ++i) {
      skip_space();
      if (pos_ >= in_.size())
        fail("the file ends after " + std::to_string(i) + " of the " + std::to_string(count) +
             " values of array '" + array + "'");
      const std::string_view word = token("a value");
      const std::optional<double> value = to_double(word);
      if (!value)
        fail("value " + std::to_string(i) + " of the " + std::to_string(count) + " of array '" +
             array + "' is '" + std::string(word.substr(0, 40)) + "', not a number");
      if (out) out[i] = *value;
    }
  }

  // String arrays: one encoded string a line in ASCII; in BINARY each string is preceded by its
  // length in 1, 2, 4 or 8 big-endian bytes, the top two bits of the first byte telling which.
  void strings(std::int64_t count, const std::string& array) {
    if (!binary_) {
      line();
      for (std::int64_t i = 0; i < count; ++i) {
        if (pos_ >= in_.size()) fail("the file ends inside string array '" + array + "'");
        line();
      }
      return;
    }
    for (std::int64_t i = 0; i < count; ++i) {
      if (pos_ >= in_.size()) fail("the file ends inside string array '" + array + "'");
      const auto first = static_cast<unsigned char>(in_[pos_]);
      const int prefix = std::array<int, 4>{8, 4, 2, 1}[first >> 6];
      if (std::size_t(prefix) > in_.size() - pos_)
        fail("the file ends inside string array '" + array + "'");
      std::uint64_t length = first & 0x3F;
      for (int b = 1; b < prefix; ++b)
        length = (length << 8) | static_cast<unsigned char>(in_[pos_ + b]);
      pos_ += prefix;
      if (length > in_.size() - pos_) fail("the file ends inside string array '" + array + "'");
      pos_ += length;
    }
  }

  // One array: checks its shape, then reads it into `arrays` (or past it when arrays is null).
  void array(std::string name, const LegacyType& t, std::int64_t components, std::int64_t tuples,
             std::vector<VtkCellArray>* arrays, bool floating = true, double scale = 1) {
    if (!t.string || binary_) start_data();
    check_array_shape(name, components, tuples, available(t), source_, budget_);
    if (!arrays || t.string) {
      values(t, components * tuples, nullptr, name);
      metadata(nullptr);
      return;
    }
    VtkCellArray a;
    a.name = std::move(name);
    a.components = int(components);
    a.floating_point = floating && is_floating_point(t.scalar);
    a.values.resize(std::size_t(components * tuples));
    values(t, components * tuples, a.values.data(), a.name);
    if (scale != 1)
      for (double& v : a.values) v *= scale;
    metadata(&a);
    arrays->push_back(std::move(a));
  }

  // An optional METADATA block after an array: lines up to an empty one; COMPONENT_NAMES lists
  // one encoded name a line, INFORMATION keys are read past.
  void metadata(VtkCellArray* a) {
    skip_space();
    if (lower(in_.substr(pos_, 8)) != "metadata" ||
        (pos_ + 8 < in_.size() && !is_space(in_[pos_ + 8])))
      return;
    pos_ += 8;
    line();
    for (;;) {
      if (pos_ >= in_.size()) fail("the METADATA block ends without its empty line (truncated?)");
      const std::string l = lower(line());
      if (l.find_first_not_of(" \t") == std::string::npos) return;
      if (l.rfind("component_names", 0) != 0) continue;
      const int n = a ? a->components : 0;
      std::vector<std::string> names;
      for (int k = 0; k < n; ++k) {
        if (pos_ >= in_.size())
          fail("COMPONENT_NAMES of array '" + a->name + "' lists fewer names than its " +
               std::to_string(n) + " components");
        names.push_back(decode_name(line()));
      }
      if (a) a->component_names = std::move(names);
    }
  }

  void field(std::int64_t tuples_expected, std::vector<VtkCellArray>* arrays) {
    token("the FIELD name");
    const std::int64_t n = integer("the FIELD array count");
    if (n < 0 || n > remaining()) fail("FIELD declares " + std::to_string(n) + " arrays");
    for (std::int64_t i = 0; i < n; ++i) {
      std::string name = decode_name(token("a FIELD array name"));
      if (name == "NULL_ARRAY") continue;
      const std::int64_t components = integer("the component count of FIELD array '" + name + "'");
      const std::int64_t tuples = integer("the tuple count of FIELD array '" + name + "'");
      const LegacyType t = type(name);
      if (tuples_expected >= 0 && tuples != tuples_expected)
        fail("FIELD array '" + name + "' has " + std::to_string(tuples) + " tuples for " +
             std::to_string(tuples_expected) + " cells or points");
      if (tuples_expected < 0) {
        start_data();
        if (components < 0 || tuples < 0 || (components > 0 && tuples > available(t) / components))
          fail("FIELD array '" + name + "' declares more values than the file holds");
        values(t, components * tuples, nullptr, name);
        metadata(nullptr);
        continue;
      }
      array(std::move(name), t, components, tuples, arrays);
    }
  }

  // The arrays of a CELL_DATA (arrays non-null) or POINT_DATA section of `n` tuples.
  void attributes(std::int64_t n, std::vector<VtkCellArray>* arrays) {
    while (!at_end()) {
      const std::size_t start = pos_;
      const std::string kind = keyword("an attribute");
      if (kind == "cell_data" || kind == "point_data") {
        pos_ = start;
        return;
      }
      if (kind == "field") {
        field(n, arrays);
        continue;
      }
      if (kind == "lookup_table") {
        const std::string name = decode_name(token("a LOOKUP_TABLE name"));
        const std::int64_t size = integer("the LOOKUP_TABLE size");
        array(name, binary_ ? LegacyType{VtkScalar::uint8} : LegacyType{VtkScalar::float32}, 4,
              size, nullptr);
        continue;
      }
      std::string name = decode_name(token("an array name"));
      if (kind == "scalars") {
        const LegacyType t = type(name);
        std::string_view next = token("LOOKUP_TABLE");
        std::int64_t components = 1;
        if (lower(next) != "lookup_table") {
          const auto [end, ec] =
              std::from_chars(next.data(), next.data() + next.size(), components);
          if (ec != std::errc() || end != next.data() + next.size())
            fail("SCALARS '" + name + "' has '" + std::string(next) +
                 "' where its component count or LOOKUP_TABLE was expected");
          next = token("LOOKUP_TABLE");
        }
        if (lower(next) != "lookup_table")
          fail("SCALARS '" + name + "' lacks its LOOKUP_TABLE line");
        token("a LOOKUP_TABLE name");
        array(std::move(name), t, components, n, arrays);
      } else if (kind == "color_scalars") {
        const std::int64_t components = integer("the COLOR_SCALARS component count");
        // Stored by VTK as unsigned char: BINARY files hold bytes, ASCII files values in [0, 1].
        if (binary_)
          array(std::move(name), LegacyType{VtkScalar::uint8}, components, n, arrays, false);
        else
          array(std::move(name), LegacyType{VtkScalar::float32}, components, n, arrays, false, 255);
      } else if (kind == "vectors" || kind == "normals") {
        const LegacyType t = type(name);
        array(std::move(name), t, 3, n, arrays);
      } else if (kind == "tensors" || kind == "tensors6") {
        const LegacyType t = type(name);
        array(std::move(name), t, kind == "tensors" ? 9 : 6, n, arrays);
      } else if (kind == "texture_coordinates") {
        const std::int64_t components = integer("the TEXTURE_COORDINATES dimension");
        const LegacyType t = type(name);
        array(std::move(name), t, components, n, arrays);
      } else if (kind == "global_ids" || kind == "pedigree_ids") {
        const LegacyType t = type(name);
        array(std::move(name), t, 1, n, arrays, false);
      } else {
        fail("unknown attribute keyword '" + kind + "'");
      }
    }
  }

  std::vector<double> coordinates(int axis, const std::array<std::int64_t, 3>& points) {
    const char* names[] = {"X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"};
    const std::int64_t n = integer(std::string("the ") + names[axis] + " count");
    if (n != points[axis])
      fail(std::string(names[axis]) + " lists " + std::to_string(n) + " values for DIMENSIONS " +
           std::to_string(points[axis]));
    const LegacyType t = type(names[axis]);
    if (t.string) fail(std::string(names[axis]) + " has type string");
    start_data();
    if (n > available(t))
      fail(std::string(names[axis]) + " declares more values than the file holds");
    std::vector<double> x(static_cast<std::size_t>(n));
    values(t, n, x.data(), names[axis]);
    return x;
  }

  Grid dataset() {
    expect("DATASET");
    const std::string_view written = token("the dataset type");
    const std::string kind = lower(written);
    const bool rectilinear = kind == "rectilinear_grid";
    if (kind == "unstructured_grid") return unstructured();
    if (!rectilinear && kind != "structured_points")
      fail("the dataset is " + std::string(written) +
           "; vamir reads STRUCTURED_POINTS, RECTILINEAR_GRID or UNSTRUCTURED_GRID");
    std::optional<std::array<std::int64_t, 3>> points;
    Vec3 origin{0, 0, 0}, spacing{1, 1, 1};
    std::array<std::vector<double>, 3> coords;
    while (!at_end()) {
      const std::size_t start = pos_;
      const std::string key = keyword("a dataset keyword");
      if (key == "cell_data" || key == "point_data") {
        pos_ = start;
        break;
      }
      if (key == "dimensions") {
        std::array<std::int64_t, 3> p;
        for (auto& v : p) v = integer("DIMENSIONS");
        check_point_counts(p, source_, budget_);
        points = p;
        max_points_ = p[0] * p[1] * p[2];
      } else if (key == "field") {
        field(-1, nullptr);
      } else if (!rectilinear && key == "origin") {
        for (int a = 0; a < 3; ++a) origin[a] = real("ORIGIN");
      } else if (!rectilinear && (key == "spacing" || key == "aspect_ratio")) {
        for (int a = 0; a < 3; ++a) spacing[a] = real("SPACING");
      } else if (rectilinear && key.size() == 13 && key.substr(1) == "_coordinates" &&
                 (key[0] == 'x' || key[0] == 'y' || key[0] == 'z')) {
        if (!points) fail(key + " comes before DIMENSIONS");
        const int axis = key[0] - 'x';
        coords[axis] = coordinates(axis, *points);
      } else {
        fail("unexpected '" + key + "' in the " + kind + " section");
      }
    }
    if (!points) fail("the file has no DIMENSIONS");
    if (rectilinear) {
      const char* names[] = {"X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"};
      for (int a = 0; a < 3; ++a)
        if (coords[a].empty()) fail(std::string("the file has no ") + names[a]);
    } else {
      for (int a = 0; a < 3; ++a) {
        if ((a < 2 || (*points)[2] > 1) && !(spacing[a] > 0 && std::isfinite(spacing[a])))
          fail("SPACING " + format_double(spacing[a]) + " along " + "xyz"[a] + " is not positive");
        coords[a].resize(std::size_t((*points)[a]));
        for (std::size_t i = 0; i < coords[a].size(); ++i)
          coords[a][i] = origin[a] + double(i) * spacing[a];
      }
    }
    return grid_from_points(std::move(coords), source_);
  }

  // `count` integer values of type `t` (point ids, offsets, cell types) after their header line.
  std::vector<std::int64_t> labels(const LegacyType& t, std::int64_t count, const char* what) {
    if (t.string) fail(std::string(what) + " has type string");
    start_data();
    if (count < 0 || count > available(t))
      fail(std::string(what) + " declares more values than the file holds");
    std::vector<double> read(static_cast<std::size_t>(count));
    values(t, count, read.data(), what);
    std::vector<std::int64_t> out(read.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
      if (!(std::abs(read[i]) < 9e15) || read[i] != std::floor(read[i]))
        fail(std::string(what) + " value " + std::to_string(i) + " is not an integer");
      out[i] = std::int64_t(read[i]);
    }
    return out;
  }

  // CELLS in the classic form (each cell's point count, then its ids) or the form of file
  // version 5.1 (an OFFSETS array of cells + 1 entries, then a CONNECTIVITY array).
  void cells(VtkCells& cells) {
    const std::int64_t first = integer("the CELLS count"), second = integer("the CELLS size");
    // Peek only: the classic form's binary data starts on the next line and may begin with bytes
    // that look like blanks.
    const std::size_t header_end = pos_;
    skip_space();
    const bool offsets_form = lower(in_.substr(pos_, 7)) == "offsets";
    pos_ = header_end;
    if (offsets_form) {
      token("OFFSETS");
      cells.offsets = labels(type("OFFSETS"), first, "OFFSETS");
      expect("CONNECTIVITY");
      cells.connectivity = labels(type("CONNECTIVITY"), second, "CONNECTIVITY");
      if (cells.offsets.empty()) fail("OFFSETS is empty");
      return;
    }
    const std::vector<std::int64_t> packed = labels({VtkScalar::int32}, second, "CELLS");
    cells.offsets = {0};
    for (std::size_t i = 0; std::int64_t(cells.offsets.size()) <= first; ++i) {
      if (i >= packed.size() || packed[i] < 0 || packed[i] > std::int64_t(packed.size() - i - 1))
        fail("CELLS lists fewer than its " + std::to_string(first) + " cells");
      cells.connectivity.insert(cells.connectivity.end(), packed.begin() + std::ptrdiff_t(i + 1),
                                packed.begin() + std::ptrdiff_t(i + 1 + std::size_t(packed[i])));
      i += std::size_t(packed[i]);
      cells.offsets.push_back(std::int64_t(cells.connectivity.size()));
    }
  }

  // DATASET UNSTRUCTURED_GRID (VTK File Formats, "Unstructured Grid"): POINTS, CELLS and
  // CELL_TYPES, mapped onto a lattice (vtk_unstructured.h); the cell arrays follow in file order.
  Grid unstructured() {
    VtkCells read;
    bool have_points = false, have_cells = false;
    while (!at_end()) {
      const std::size_t start = pos_;
      const std::string key = keyword("a dataset keyword");
      if (key == "cell_data" || key == "point_data") {
        pos_ = start;
        break;
      }
      if (key == "points") {
        const std::int64_t n = integer("the POINTS count");
        const LegacyType t = type("POINTS");
        start_data();
        if (t.string || n < 0 || n > available(t) / 3)
          fail("POINTS declares more values than the file holds");
        std::vector<double> xyz(static_cast<std::size_t>(3 * n));
        values(t, 3 * n, xyz.data(), "POINTS");
        for (std::size_t p = 0; p < std::size_t(n); ++p)
          read.points.push_back({xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]});
        max_points_ = n;
        have_points = true;
      } else if (key == "cells") {
        cells(read);
        have_cells = true;
      } else if (key == "cell_types") {
        const std::int64_t n = integer("the CELL_TYPES count");
        for (const std::int64_t t : labels({VtkScalar::int32}, n, "CELL_TYPES"))
          read.types.push_back(int(t));
      } else if (key == "field") {
        field(-1, nullptr);
      } else {
        fail("unexpected '" + key + "' in the UNSTRUCTURED_GRID section");
      }
    }
    if (!have_points || !have_cells || read.types.empty())
      fail("the UNSTRUCTURED_GRID lacks POINTS, CELLS or CELL_TYPES");
    check_cells(read, source_);
    LatticeCells lattice = lattice_cells({read}, source_);
    order_ = std::move(lattice.order);
    return std::move(lattice.grid);
  }

  std::string_view in_;
  const std::string& source_;
  MemoryBudget& budget_;
  std::size_t pos_ = 0;
  bool binary_ = false;
  std::int64_t max_points_ = 0;
  std::vector<CellIndex> order_;  ///< unstructured grids: the grid cell of each file cell
};

}  // namespace

bool is_vtk_legacy(std::string_view bytes) {
  return bytes.substr(0, legacy_magic.size()) == legacy_magic;
}

VtkCellData read_vtk_legacy(std::string_view bytes, const std::string& source,
                            MemoryBudget& budget) {
  return LegacyReader(bytes, source, budget).read();
}

}  // namespace vamir::io::detail
