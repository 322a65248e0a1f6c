#include "vamir/io/detail/vtk_xml.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

#include "vamir/error.h"
#include "vamir/io/detail/base64.h"
#include "vamir/io/detail/vtk_parallel.h"
#include "vamir/io/detail/vtk_unstructured.h"
#include "vamir/io/detail/xml.h"
#include "vamir/io/detail/xml_arrays.h"

namespace vamir::inline io::detail {
namespace {

bool is_space(char c) { return is_xml_space(c); }

class XmlReader : public XmlArrays {
 public:
  using XmlArrays::XmlArrays;

  /// `required`: empty, or the only type accepted (a piece of a parallel index).
  VtkCellData read(std::string_view required = {}) {
    const XmlElement root = parse_xml(in_, source_);
    if (root.name != "VTKFile") fail("the root element is <" + root.name + ">, not <VTKFile>");
    const std::string type = attribute(root, "type");
    if (!required.empty() && type != required)
      fail("the file holds " + type + " where its index names a piece of " +
           std::string(required));
    if (is_parallel_type(type)) return read_vtk_parallel(root, source_, budget_);
    if (type == "Collection")
      fail("the file is a ParaView collection of time steps (.pvd); vamir reconstruct reads it "
           "as a series (-o OUT_{time}.vtp)");
    if (type != "ImageData" && type != "RectilinearGrid" && type != "UnstructuredGrid")
      fail("the file holds " + type +
           "; vamir reads ImageData (.vti), RectilinearGrid (.vtr) or UnstructuredGrid (.vtu), "
           "and their parallel indexes (.pvti, .pvtr, .pvtu)");
    read_settings(root);
    if (type == "UnstructuredGrid") return read_unstructured_xml(root, *this);
    const auto datasets = root.children_named(type);
    if (datasets.size() != 1) fail("expected one <" + type + "> element");
    const XmlElement& dataset = *datasets[0];
    const auto extent = extent_of(dataset, "WholeExtent");
    std::array<std::int64_t, 3> points;
    for (int a = 0; a < 3; ++a) points[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    check_point_counts(points, source_, budget_);
    const auto pieces = dataset.children_named("Piece");
    if (pieces.size() != 1)
      fail("the " + type + " has " + std::to_string(pieces.size()) +
           " pieces; vamir reads files of a single piece");
    const XmlElement& piece = *pieces[0];
    if (piece.attribute("Extent") && extent_of(piece, "Extent") != extent)
      fail("the piece's Extent differs from the WholeExtent");
    VtkCellData data;
    data.grid =
        type == "ImageData" ? image_grid(dataset, extent, points) : rectilinear_grid(piece, points);
    const std::int64_t cells = data.grid.cell_count();
    for (const XmlElement* cell_data : piece.children_named("CellData"))
      for (const XmlElement* array : cell_data->children_named("DataArray"))
        if (auto a = data_array(*array, cells)) data.arrays.push_back(std::move(*a));
    return data;
  }

 private:
  std::vector<std::int64_t> extent_of(const XmlElement& e, std::string_view key) const {
    // Bounds far beyond any grid size keep the point counts below free of overflow.
    constexpr std::int64_t bound = std::int64_t(1) << 40;
    auto extent = numbers<std::int64_t>(e, key, 6);
    const auto absurd = [&](std::int64_t v) { return v < -bound || v > bound; };
    for (int a = 0; a < 3; ++a)
      if (extent[2 * a + 1] < extent[2 * a] || absurd(extent[2 * a]) || absurd(extent[2 * a + 1]))
        fail("<" + e.name + "> " + std::string(key) + " has an empty or absurd range along " +
             "xyz"[a]);
    return extent;
  }

  Grid image_grid(const XmlElement& dataset, const std::vector<std::int64_t>& extent,
                  const std::array<std::int64_t, 3>& points) const {
    const auto origin = dataset.attribute("Origin") ? numbers<double>(dataset, "Origin", 3)
                                                    : std::vector<double>{0, 0, 0};
    const auto spacing = dataset.attribute("Spacing") ? numbers<double>(dataset, "Spacing", 3)
                                                      : std::vector<double>{1, 1, 1};
    if (dataset.attribute("Direction")) {
      const auto direction = numbers<double>(dataset, "Direction", 9);
      for (int i = 0; i < 9; ++i)
        if (direction[i] != (i % 4 == 0 ? 1.0 : 0.0))
          fail("the ImageData Direction is not the identity; vamir reads axis-aligned grids only");
    }
    std::array<std::vector<double>, 3> nodes;
    for (int a = 0; a < 3; ++a) {
      if ((a < 2 || points[2] > 1) && !(spacing[a] > 0 && std::isfinite(spacing[a])))
        fail("the Spacing " + format_double(spacing[a]) + " along " + "xyz"[a] +
             " is not positive");
      nodes[a].resize(std::size_t(points[a]));
      for (std::size_t i = 0; i < nodes[a].size(); ++i)
        nodes[a][i] = origin[a] + double(extent[2 * a] + std::int64_t(i)) * spacing[a];
    }
    return grid_from_points(std::move(nodes), source_);
  }

  Grid rectilinear_grid(const XmlElement& piece, const std::array<std::int64_t, 3>& points) const {
    const auto coordinates = piece.children_named("Coordinates");
    if (coordinates.size() != 1) fail("the RectilinearGrid piece has no <Coordinates>");
    const auto arrays = coordinates[0]->children_named("DataArray");
    if (arrays.size() != 3)
      fail("<Coordinates> has " + std::to_string(arrays.size()) + " arrays instead of 3");
    std::array<std::vector<double>, 3> nodes;
    for (int a = 0; a < 3; ++a) {
      auto array = data_array(*arrays[a], points[a]);
      if (!array || array->components != 1)
        fail(std::string("the ") + "xyz"[a] +
             " coordinates are not a numeric array of one component");
      nodes[a] = std::move(array->values);
    }
    return grid_from_points(std::move(nodes), source_);
  }
};

std::string escape_attribute(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += "&#" + std::to_string(int(c)) + ";";
        else
          out += c;
    }
  }
  return out;
}

// Little-endian bytes of a value, whatever the host's order.
template <class T>
void little_endian(T value, char* out) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(T));
  for (std::size_t b = 0; b < sizeof(T); ++b) out[b] = char(bits >> (8 * b));
}

class XmlWriter {
 public:
  XmlWriter(std::ostream& out, XmlDataset dataset, XmlEncoding encoding)
      : out_(out), dataset_(dataset), encoding_(encoding) {}

  void write(const VtkCellDataOut& data) {
    const Grid& grid = *data.grid;
    const auto points = point_counts(grid);
    std::string extent;
    for (int a = 0; a < 3; ++a)
      extent += std::string(a ? " " : "") + "0 " + std::to_string(points[a] - 1);
    const char* type = dataset_ == XmlDataset::image_data ? "ImageData" : "RectilinearGrid";
    out_ << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
         << "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" << type
         << " WholeExtent=\"" << extent << "\"";
    if (dataset_ == XmlDataset::image_data) {
      const Vec3 o = uniform_origin(grid), h = uniform_spacing(grid);
      out_ << " Origin=\"" << format_double(o.x) << ' ' << format_double(o.y) << ' '
           << format_double(o.z) << "\" Spacing=\"" << format_double(h.x) << ' '
           << format_double(h.y) << ' ' << format_double(h.z)
           << "\" Direction=\"1 0 0 0 1 0 0 0 1\"";
    }
    out_ << ">\n    <Piece Extent=\"" << extent << "\">\n      <CellData>\n";
    const std::int64_t cells = grid.cell_count();
    for (const auto& a : data.arrays) {
      array_start(a.name, a.components, a.component_names, cells);
      values(cells, a.components, a.tuple);
      array_end();
    }
    out_ << "      </CellData>\n";
    if (dataset_ == XmlDataset::rectilinear_grid) {
      out_ << "      <Coordinates>\n";
      for (int axis = 0; axis < 3; ++axis) {
        const auto& x = written_nodes(grid, axis);
        const std::string name = std::string(1, "xyz"[axis]) + "_coordinates";
        array_start(name, 1, {}, std::int64_t(x.size()));
        values(std::int64_t(x.size()), 1,
               [&](std::int64_t i, double* out) { *out = x[std::size_t(i)]; });
        array_end();
      }
      out_ << "      </Coordinates>\n";
    }
    out_ << "    </Piece>\n  </" << type << ">\n";
    if (encoding_ == XmlEncoding::raw_appended) {
      out_ << "  <AppendedData encoding=\"raw\">\n   _";
      for (const auto& a : data.arrays) raw_block(cells, a.components, a.tuple);
      if (dataset_ == XmlDataset::rectilinear_grid)
        for (int axis = 0; axis < 3; ++axis) {
          const auto& x = written_nodes(grid, axis);
          raw_block(std::int64_t(x.size()), 1,
                    [&](std::int64_t i, double* out) { *out = x[std::size_t(i)]; });
        }
      out_ << "\n  </AppendedData>\n";
    }
    out_ << "</VTKFile>\n";
  }

 private:
  using Tuple = std::function<void(std::int64_t, double*)>;

  void array_start(const std::string& name, int components, const std::vector<std::string>& names,
                   std::int64_t tuples) {
    out_ << "        <DataArray type=\"Float64\" Name=\"" << escape_attribute(name)
         << "\" NumberOfComponents=\"" << components << "\"";
    for (std::size_t k = 0; k < names.size(); ++k)
      out_ << " ComponentName" << k << "=\"" << escape_attribute(names[k]) << "\"";
    switch (encoding_) {
      case XmlEncoding::ascii:
        out_ << " format=\"ascii\">\n";
        break;
      case XmlEncoding::base64:
        out_ << " format=\"binary\">\n";
        break;
      case XmlEncoding::raw_appended:
        out_ << " format=\"appended\" offset=\"" << appended_offset_ << "\"/>\n";
        appended_offset_ += 8 + 8 * std::uint64_t(tuples) * std::uint64_t(components);
        break;
    }
  }
  void array_end() {
    if (encoding_ != XmlEncoding::raw_appended) out_ << "\n        </DataArray>\n";
  }

  void values(std::int64_t tuples, int components, const Tuple& tuple) {
    std::vector<double> t(static_cast<std::size_t>(components));
    if (encoding_ == XmlEncoding::ascii) {
      int on_line = 0;
      for (std::int64_t i = 0; i < tuples; ++i) {
        tuple(i, t.data());
        for (const double v : t) {
          out_ << (on_line == 0 ? "          " : " ") << format_double(v);
          if (++on_line == 8) out_ << '\n', on_line = 0;
        }
      }
      return;
    }
    if (encoding_ != XmlEncoding::base64) return;
    out_ << "          ";
    Base64Writer encoder(out_);
    char word[8];
    little_endian(std::uint64_t(tuples) * std::uint64_t(components) * 8, word);
    encoder.write(word, 8);
    for (std::int64_t i = 0; i < tuples; ++i) {
      tuple(i, t.data());
      for (const double v : t) {
        little_endian(v, word);
        encoder.write(word, 8);
      }
    }
    encoder.finish();
  }

  void raw_block(std::int64_t tuples, int components, const Tuple& tuple) {
    std::vector<double> t(static_cast<std::size_t>(components));
    char word[8];
    little_endian(std::uint64_t(tuples) * std::uint64_t(components) * 8, word);
    out_.write(word, 8);
    for (std::int64_t i = 0; i < tuples; ++i) {
      tuple(i, t.data());
      for (const double v : t) {
        little_endian(v, word);
        out_.write(word, 8);
      }
    }
  }

  std::ostream& out_;
  XmlDataset dataset_;
  XmlEncoding encoding_;
  std::uint64_t appended_offset_ = 0;
};

}  // namespace

bool is_vtk_xml(std::string_view bytes) {
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);
  while (!bytes.empty() && is_space(bytes.front())) bytes.remove_prefix(1);
  return bytes.substr(0, 5) == "<?xml" || bytes.substr(0, 8) == "<VTKFile";
}

VtkCellData read_vtk_xml(std::string_view bytes, const std::string& source, MemoryBudget& budget) {
  return XmlReader(bytes, source, budget).read();
}

VtkCellData read_vtk_xml_of_type(std::string_view bytes, const std::string& source,
                                 std::string_view type, MemoryBudget& budget) {
  return XmlReader(bytes, source, budget).read(type);
}

void write_vtk_xml(const VtkCellDataOut& data, XmlDataset dataset, XmlEncoding encoding,
                   std::ostream& out) {
  XmlWriter(out, dataset, encoding).write(data);
}

}  // namespace vamir::io::detail
