// The writer of io/detail/vtk_legacy.h: STRUCTURED_POINTS or RECTILINEAR_GRID and one CELL_DATA
// FIELD block, ASCII or BINARY (big-endian).
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include "vamir/io/detail/vtk_legacy.h"

namespace vamir::inline io::detail {
namespace {

std::string encode_name(std::string_view s) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= ' ' || u >= 0x7F || c == '%' || c == '"') {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

class LegacyWriter {
 public:
  LegacyWriter(std::ostream& out, LegacyEncoding encoding)
      : out_(out), binary_(encoding == LegacyEncoding::binary) {}

  void write(const VtkCellDataOut& data) {
    const Grid& grid = *data.grid;
    const auto points = point_counts(grid);
    out_ << legacy_magic << " 4.2\nvamir fractions\n" << (binary_ ? "BINARY" : "ASCII") << "\n";
    if (grid.is_uniform()) {
      const Vec3 o = uniform_origin(grid), h = uniform_spacing(grid);
      out_ << "DATASET STRUCTURED_POINTS\nDIMENSIONS " << points[0] << ' ' << points[1] << ' '
           << points[2] << "\nORIGIN " << format_double(o.x) << ' ' << format_double(o.y) << ' '
           << format_double(o.z) << "\nSPACING " << format_double(h.x) << ' ' << format_double(h.y)
           << ' ' << format_double(h.z) << "\n";
    } else {
      out_ << "DATASET RECTILINEAR_GRID\nDIMENSIONS " << points[0] << ' ' << points[1] << ' '
           << points[2] << "\n";
      const char* names[] = {"X_COORDINATES", "Y_COORDINATES", "Z_COORDINATES"};
      for (int axis = 0; axis < 3; ++axis) {
        const auto& x = written_nodes(grid, axis);
        out_ << names[axis] << ' ' << x.size() << " double\n";
        for (const double v : x) value(v);
        end_values();
      }
    }
    const std::int64_t cells = grid.cell_count();
    out_ << "CELL_DATA " << cells << "\nFIELD FieldData " << data.arrays.size() << "\n";
    std::vector<double> tuple;
    for (const auto& a : data.arrays) {
      out_ << encode_name(a.name) << ' ' << a.components << ' ' << cells << " double\n";
      tuple.resize(std::size_t(a.components));
      for (std::int64_t c = 0; c < cells; ++c) {
        a.tuple(c, tuple.data());
        for (const double v : tuple) value(v);
      }
      end_values();
      if (!a.component_names.empty()) {
        out_ << "METADATA\nCOMPONENT_NAMES\n";
        for (const auto& n : a.component_names) out_ << encode_name(n) << "\n";
        out_ << "\n";
      }
    }
  }

 private:
  void value(double v) {
    if (binary_) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, 8);
      char bytes[8];
      for (int b = 0; b < 8; ++b) bytes[b] = char(bits >> (56 - 8 * b));
      out_.write(bytes, 8);
      return;
    }
    if (on_line_ > 0) out_ << ' ';
    out_ << format_double(v);
    if (++on_line_ == 8) {
      out_ << '\n';
      on_line_ = 0;
    }
  }
  void end_values() {
    if (binary_ || on_line_ != 0) out_ << '\n';
    on_line_ = 0;
  }

  std::ostream& out_;
  bool binary_;
  int on_line_ = 0;
};

}  // namespace

void write_vtk_legacy(const VtkCellDataOut& data, LegacyEncoding encoding, std::ostream& out) {
  LegacyWriter(out, encoding).write(data);
}

}  // namespace vamir::inline io::detail
