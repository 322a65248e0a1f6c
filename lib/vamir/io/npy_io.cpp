#include "vamir/io/npy_io.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/io/detail/vtk_dataset.h"
#include "vamir/limits.h"
#include "vamir/regular_file.h"
#include "vamir/validate.h"

namespace vamir::inline io {
using namespace vamir::io::detail;  // the parsers of io/detail
namespace {

constexpr std::string_view npy_magic = "\x93NUMPY";
/// Magic, two version bytes and the header length (2 bytes in version 1, 4 in versions 2 and 3).
constexpr std::size_t preamble_v1 = 10;
constexpr std::size_t preamble_v2 = 12;
/// numpy pads the header so the data starts at a multiple of this.
constexpr std::size_t header_alignment = 64;

struct NpyHeader {
  VtkScalar type = VtkScalar::float64;
  bool big_endian = false;
  bool fortran_order = false;
  std::vector<std::int64_t> shape;
  std::size_t data_offset = 0;
};

std::string shape_text(const std::vector<std::int64_t>& shape) {
  std::string s = "(";
  for (std::size_t a = 0; a < shape.size(); ++a) s += (a ? ", " : "") + std::to_string(shape[a]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

/// The header is a Python dict literal: {'descr': '<f8', 'fortran_order': False, 'shape': (..), }.
/// This reads that subset of Python literals: strings, True/False and tuples of integers.
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  NpyHeader parse() {
    NpyHeader h;
    bool descr = false, order = false, shape = false;
    expect('{');
    while (!accept('}')) {
      const std::string key = string_literal();
      expect(':');
      if (key == "descr") {
        descr = true;
        set_type(string_literal(), h);
      } else if (key == "fortran_order") {
        order = true;
        h.fortran_order = boolean();
      } else if (key == "shape") {
        shape = true;
        h.shape = integer_tuple();
      } else {
        fail("an unknown key '" + key + "' (the keys are descr, fortran_order and shape)");
      }
      if (!accept(',')) {
        expect('}');
        break;
      }
    }
    skip_blanks();
    if (pos_ != text_.size()) fail("text after the closing brace");
    if (!descr || !order || !shape)
      fail("no key " + std::string(!descr ? "descr" : !order ? "fortran_order" : "shape"));
    return h;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ": malformed .npy header: " + what + " at character " +
                     std::to_string(pos_));
  }

  void skip_blanks() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n'))
      ++pos_;
  }
  bool accept(char c) {
    skip_blanks();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c)) fail(std::string("expected '") + c + "'");
  }

  std::string string_literal() {
    skip_blanks();
    if (pos_ >= text_.size() || (text_[pos_] != '\'' && text_[pos_] != '"'))
      fail("expected a quoted string");
    const char quote = text_[pos_++];
    const std::size_t end = text_.find(quote, pos_);
    if (end == std::string_view::npos) fail("an unterminated string");
    const std::string s(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return s;
  }

  bool boolean() {
    skip_blanks();
    for (const std::string_view word : {"True", "False"})
      if (text_.substr(pos_, word.size()) == word) {
        pos_ += word.size();
        return word == "True";
      }
    fail("expected True or False");
  }

  std::int64_t integer() {
    skip_blanks();
    const std::size_t start = pos_;
    std::int64_t v = 0;
    while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
      if (v > (std::int64_t(1) << 50)) fail("a dimension beyond any size vamir reads");
      v = v * 10 + (text_[pos_++] - '0');
    }
    if (pos_ == start) fail("expected a non-negative integer");
    if (pos_ < text_.size() && text_[pos_] == 'L') ++pos_;  // Python 2 long literals
    return v;
  }

  std::vector<std::int64_t> integer_tuple() {
    expect('(');
    std::vector<std::int64_t> values;
    while (!accept(')')) {
      values.push_back(integer());
      if (values.size() > 8) fail("a shape of more than 8 dimensions");
      if (!accept(',')) {
        expect(')');
        break;
      }
    }
    return values;
  }

  void set_type(const std::string& descr, NpyHeader& h) const {
    if (descr.size() == 3 && (descr[0] == '<' || descr[0] == '>') && descr[1] == 'f' &&
        (descr[2] == '4' || descr[2] == '8')) {
      h.big_endian = descr[0] == '>';
      h.type = descr[2] == '4' ? VtkScalar::float32 : VtkScalar::float64;
      return;
    }
    throw InputError(path_ + ": the array's value type is '" + descr +
                     "'; vamir reads float32 and float64 ('<f4', '>f4', '<f8', '>f8')");
  }

  std::string_view text_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

std::uint64_t little_endian(const unsigned char* bytes, int count) {
  std::uint64_t v = 0;
  for (int i = count - 1; i >= 0; --i) v = (v << 8) | bytes[i];
  return v;
}

/// Reads the magic, version and header; leaves `in` at the start of the data.
NpyHeader read_header(std::ifstream& in, std::uint64_t file_size, const std::string& path) {
  unsigned char pre[preamble_v2] = {};
  const std::size_t got = std::size_t(in.read(reinterpret_cast<char*>(pre), preamble_v1).gcount());
  if (got < npy_magic.size() || std::memcmp(pre, npy_magic.data(), npy_magic.size()) != 0)
    throw InputError(path + ": not a NumPy .npy file (it does not start with \\x93NUMPY)");
  if (got < preamble_v1) throw InputError(path + ": the .npy file is truncated in its preamble");
  const int major = pre[6], minor = pre[7];
  if (major < 1 || major > 3 || minor != 0)
    throw InputError(path + ": .npy format version " + std::to_string(major) + "." +
                     std::to_string(minor) + " is not supported (vamir reads 1.0, 2.0 and 3.0)");
  std::size_t preamble = preamble_v1;
  if (major > 1) {
    if (!in.read(reinterpret_cast<char*>(pre + preamble_v1), preamble_v2 - preamble_v1))
      throw InputError(path + ": the .npy file is truncated in its preamble");
    preamble = preamble_v2;
  }
  const std::uint64_t length = little_endian(pre + 8, major > 1 ? 4 : 2);
  if (preamble + length > file_size)
    throw InputError(path + ": the .npy file is truncated: its header needs " +
                     std::to_string(length) + " bytes, the file has " +
                     std::to_string(file_size - preamble) + " after the preamble");
  std::string text(std::size_t(length), '\0');
  if (!in.read(text.data(), std::streamsize(length)))
    throw InputError(path + ": reading the .npy header failed (" + std::strerror(errno) + ")");
  if (text.empty() || text.back() != '\n')
    throw InputError(path + ": malformed .npy header: it does not end with a newline");
  NpyHeader h = HeaderParser(text, path).parse();
  h.data_offset = preamble + std::size_t(length);
  return h;
}

/// The grid's cell counts (x, y, z) and the material count from the shape, checked against
/// limits.h before anything is allocated.
struct NpyShape {
  int dimension = 3;
  CellCoord cells{1, 1, 1};
  std::int64_t materials = 0;
};

NpyShape checked_shape(const NpyHeader& h, const std::string& path) {
  const std::vector<std::int64_t>& s = h.shape;
  if (s.size() != 3 && s.size() != 4)
    throw InputError(path + ": the array has shape " + shape_text(s) +
                     "; vamir reads (materials, nz, ny, nx) or (materials, ny, nx)");
  for (const std::int64_t d : s)
    if (d < 1)
      throw InputError(path + ": the array has shape " + shape_text(s) +
                       "; every dimension must be at least 1");
  NpyShape shape;
  shape.dimension = int(s.size()) - 1;
  shape.materials = s[0];
  if (shape.materials > max_materials)
    throw InputError(path + ": the array holds " + std::to_string(shape.materials) +
                     " materials; the limit is " + std::to_string(max_materials));
  std::int64_t cells = 1;
  for (int axis = 0; axis < shape.dimension; ++axis) {
    const std::int64_t n = s[s.size() - 1 - axis];
    if (n > max_cells_per_axis)
      throw InputError(path + ": the array has " + std::to_string(n) + " cells along " +
                       "xyz"[axis] + "; the limit is " + std::to_string(max_cells_per_axis));
    shape.cells[axis] = int(n);
    cells *= n;
  }
  if (cells > max_cells)
    throw InputError(path + ": the array has " + std::to_string(cells) + " cells; the limit is " +
                     std::to_string(max_cells));
  if (cells * shape.materials > max_dense_values)
    throw InputError(path + ": the array holds " + std::to_string(cells * shape.materials) +
                     " values; the limit is " + std::to_string(max_dense_values));
  return shape;
}

/// Element strides of the array in its memory order (C: last index fastest; Fortran: first).
std::vector<std::int64_t> strides(const std::vector<std::int64_t>& shape, bool fortran_order) {
  std::vector<std::int64_t> s(shape.size(), 1);
  if (fortran_order) {
    for (std::size_t a = 1; a < shape.size(); ++a) s[a] = s[a - 1] * shape[a - 1];
  } else {
    for (std::size_t a = shape.size() - 1; a-- > 0;) s[a] = s[a + 1] * shape[a + 1];
  }
  return s;
}

// The range of limits.h (min_spacing, max_coordinate) on the options themselves; the grid they
// make is checked again as a whole by make_uniform_grid.
void check_geometry(const NpyReadOptions& o) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(o.origin[axis]) || !(std::abs(o.origin[axis]) <= max_coordinate))
      throw UsageError(std::string("the origin along ") + "xyz"[axis] + " is " +
                       std::to_string(o.origin[axis]) + "; it must be finite and within +-1e150");
    if (!std::isfinite(o.spacing[axis]) || !(o.spacing[axis] >= min_spacing) ||
        !(o.spacing[axis] <= max_coordinate))
      throw UsageError(std::string("the spacing along ") + "xyz"[axis] + " must be finite, " +
                       "at least 1e-200 and at most 1e150");
  }
}

Grid npy_grid(const NpyShape& shape, const NpyReadOptions& o, const std::string& path) {
  Grid grid = make_uniform_grid(shape.dimension, shape.cells, o.origin, o.spacing, path);
  for (int axis = 0; axis < shape.dimension; ++axis)
    if (!std::isfinite(grid.nodes[axis].back()))
      throw UsageError(path + ": origin + cells x spacing along " + std::string(1, "xyz"[axis]) +
                       " is beyond the range of doubles");
  return grid;
}

std::string npy_header_text(const Problem& problem) {
  const CellCoord n = problem.grid.cells();
  std::ostringstream shape;
  shape << "(" << problem.material_count();
  if (problem.grid.dimension == 3) shape << ", " << n[2];
  shape << ", " << n[1] << ", " << n[0] << ")";
  std::string text = "{'descr': '<f8', 'fortran_order': False, 'shape': " + shape.str() + ", }";
  const std::size_t unpadded = preamble_v1 + text.size() + 1;
  text.append((header_alignment - unpadded % header_alignment) % header_alignment, ' ');
  return text + '\n';
}

}  // namespace

Problem read_npy_fractions(const std::string& path, const NpyReadOptions& options) {
  check_geometry(options);
  check_regular_file(path);
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read the file size (" + ec.message() + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (" + std::strerror(errno) + ")");

  const NpyHeader header = read_header(in, file_size, path);
  const NpyShape shape = checked_shape(header, path);
  const std::int64_t cells_declared =
      std::int64_t(shape.cells[0]) * shape.cells[1] * (shape.dimension == 3 ? shape.cells[2] : 1);
  MemoryBudget budget(options.memory);
  budget.charge_cells(cells_declared, 8, path);
  budget.charge(saturating_product(cells_declared * shape.materials, size_of(header.type) + 16),
                path,
                "the array of " + std::to_string(cells_declared * shape.materials) + " values");
  Problem p;
  p.grid = npy_grid(shape, options, path);
  const CellIndex cells = p.grid.cell_count();
  const std::uint64_t item = std::uint64_t(size_of(header.type));
  const std::uint64_t needed = std::uint64_t(cells) * std::uint64_t(shape.materials) * item;
  const std::uint64_t present = file_size - header.data_offset;
  if (present < needed)
    throw InputError(path + ": the .npy file is truncated: shape " + shape_text(header.shape) +
                     " needs " + std::to_string(needed) + " data bytes, the file has " +
                     std::to_string(present));
  if (present > needed)
    throw InputError(path + ": the .npy file has " + std::to_string(present - needed) +
                     " bytes after the data of shape " + shape_text(header.shape));
  std::vector<std::uint8_t> data(static_cast<std::size_t>(needed));
  if (!in.read(reinterpret_cast<char*>(data.data()), std::streamsize(needed)))
    throw InputError(path + ": reading the .npy data failed (" + std::strerror(errno) + ")");

  for (std::int64_t m = 0; m < shape.materials; ++m)
    p.materials.push_back("material_" + std::to_string(m));
  const std::vector<std::int64_t> stride = strides(header.shape, header.fortran_order);
  const std::int64_t z_stride = shape.dimension == 3 ? stride[1] : 0;
  const std::size_t last = stride.size() - 1;
  p.fractions = Fractions::from_dense(cells, int(shape.materials), [&](CellIndex c, int m) {
    const CellCoord ijk = p.grid.coord(c);
    const std::int64_t element =
        m * stride[0] + ijk[2] * z_stride + ijk[1] * stride[last - 1] + ijk[0] * stride[last];
    double v = 0;
    decode_values(data.data() + std::uint64_t(element) * item, header.type, header.big_endian, 1,
                  &v);
    return v;
  });
  validate(p, path);
  return p;
}

void write_npy_fractions(const Problem& problem, const std::string& path) {
  const Grid& grid = problem.grid;
  if (!grid.is_uniform())
    throw UsageError(path +
                     ": a .npy file holds no grid coordinates, so only uniform grids are "
                     "written (write .vtr for a rectilinear grid)");
  const CellIndex cells = grid.cell_count();
  const int materials = problem.material_count();
  if (problem.fractions.cell_count() != cells)
    throw InputError(path + ": " + std::to_string(problem.fractions.cell_count()) +
                     " cells of fractions for a grid of " + std::to_string(cells) + " cells");
  if (materials < 1) throw InputError(path + ": the problem has no materials");
  if (std::int64_t(materials) * cells > max_dense_values)
    throw UsageError(path + ": " + std::to_string(materials) + " materials x " +
                     std::to_string(cells) + " cells exceed the dense limit of " +
                     std::to_string(max_dense_values) + " values");
  const std::string header = npy_header_text(problem);
  write_atomically(path, [&](std::ostream& out) {
    out.write(npy_magic.data(), std::streamsize(npy_magic.size()));
    const unsigned char version_and_length[4] = {1, 0, (unsigned char)(header.size() & 0xff),
                                                 (unsigned char)(header.size() >> 8)};
    out.write(reinterpret_cast<const char*>(version_and_length), 4);
    out.write(header.data(), std::streamsize(header.size()));
    std::vector<double> column(static_cast<std::size_t>(cells));
    for (MaterialId m = 0; m < materials; ++m) {
      for (CellIndex c = 0; c < cells; ++c) column[std::size_t(c)] = problem.fractions.of(c, m);
      if (host_is_big_endian())
        for (double& v : column) {
          unsigned char b[sizeof v];
          std::memcpy(b, &v, sizeof v);
          std::reverse(b, b + sizeof v);
          std::memcpy(&v, b, sizeof v);
        }
      out.write(reinterpret_cast<const char*>(column.data()),
                std::streamsize(column.size() * sizeof(double)));
    }
  });
}

}  // namespace vamir::io
