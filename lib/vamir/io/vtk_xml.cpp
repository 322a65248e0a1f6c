#include "vamir/io/detail/vtk_xml.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

#include "vamir/io/detail/base64.h"
#include "vamir/error.h"
#include "vamir/io/detail/xml.h"

namespace vamir::inline io::detail {
namespace {

// zlib cannot expand data by more than about this factor, which bounds what compressed blocks
// of a given size can declare.
constexpr std::int64_t max_zlib_ratio = 1032;
// Values are decoded in slices of this many bytes, so no second copy of an array is made.
constexpr std::size_t slice_bytes = 1 << 16;

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

std::optional<VtkScalar> xml_type(std::string_view name) {
  static const std::pair<std::string_view, VtkScalar> types[] = {
      {"Int8", VtkScalar::int8},       {"UInt8", VtkScalar::uint8},
      {"Int16", VtkScalar::int16},     {"UInt16", VtkScalar::uint16},
      {"Int32", VtkScalar::int32},     {"UInt32", VtkScalar::uint32},
      {"Int64", VtkScalar::int64},     {"UInt64", VtkScalar::uint64},
      {"Float32", VtkScalar::float32}, {"Float64", VtkScalar::float64},
      {"Char", VtkScalar::int8},       {"UChar", VtkScalar::uint8},
  };
  for (const auto& [n, t] : types)
    if (n == name) return t;
  return std::nullopt;
}

// The bytes of one binary block: raw appended data, or base64 text (inline or appended).
class BinaryStream {
 public:
  static BinaryStream raw(std::string_view bytes) { return BinaryStream(bytes, false); }
  static BinaryStream base64(std::string_view text) { return BinaryStream(text, true); }

  bool read(std::uint8_t* out, std::size_t n) {
    if (decoder_) return !decoder_->read(out, n);
    if (n > bytes_.size() - position_) return false;
    std::memcpy(out, bytes_.data() + position_, n);
    position_ += n;
    return true;
  }
  std::size_t remaining_bound() const {
    return decoder_ ? decoder_->remaining_bound() : bytes_.size() - position_;
  }

 private:
  BinaryStream(std::string_view bytes, bool encoded) : bytes_(bytes) {
    if (encoded) decoder_.emplace(bytes);
  }
  std::string_view bytes_;
  std::size_t position_ = 0;
  std::optional<Base64Reader> decoder_;
};

struct FileSettings {
  bool big_endian = false;
  int header_bytes = 4;
  bool zlib = false;
  std::string_view appended;  // the appended data after its '_' marker
  bool appended_base64 = false;
};

class XmlReader {
 public:
  XmlReader(std::string_view in, const std::string& source) : in_(in), source_(source) {}

  VtkCellData read() {
    const XmlElement root = parse_xml(in_, source_);
    if (root.name != "VTKFile") fail("the root element is <" + root.name + ">, not <VTKFile>");
    const std::string type = attribute(root, "type");
    if (type != "ImageData" && type != "RectilinearGrid")
      fail("the file holds " + type + "; vamir reads ImageData (.vti) or RectilinearGrid (.vtr)");
    settings(root);
    const auto datasets = root.children_named(type);
    if (datasets.size() != 1) fail("expected one <" + type + "> element");
    const XmlElement& dataset = *datasets[0];
    const auto extent = extent_of(dataset, "WholeExtent");
    std::array<std::int64_t, 3> points;
    for (int a = 0; a < 3; ++a) points[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    check_point_counts(points, source_);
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
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ": " + what + " (VTK XML)");
  }

  std::string attribute(const XmlElement& e, std::string_view key) const {
    const std::string* v = e.attribute(key);
    if (!v) fail("<" + e.name + "> lacks the attribute " + std::string(key));
    return *v;
  }

  template <class T>
  std::vector<T> numbers(const XmlElement& e, std::string_view key, std::size_t count) const {
    const std::string text = attribute(e, key);
    std::vector<T> out;
    const char* p = text.data();
    const char* end = p + text.size();
    while (true) {
      while (p < end && is_space(*p)) ++p;
      if (p == end) break;
      T v{};
      const auto [next, ec] = std::from_chars(p, end, v);
      if (ec != std::errc() || (next < end && !is_space(*next)) || out.size() == count)
        fail("<" + e.name + "> " + std::string(key) + "=\"" + text.substr(0, 80) + "\" is not " +
             std::to_string(count) + " numbers");
      out.push_back(v);
      p = next;
    }
    if (out.size() != count)
      fail("<" + e.name + "> " + std::string(key) + "=\"" + text.substr(0, 80) + "\" is not " +
           std::to_string(count) + " numbers");
    return out;
  }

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

  void settings(const XmlElement& root) {
    if (const std::string* order = root.attribute("byte_order")) {
      if (*order == "BigEndian")
        settings_.big_endian = true;
      else if (*order != "LittleEndian")
        fail("byte_order \"" + *order + "\" is neither LittleEndian nor BigEndian");
    }
    if (const std::string* header = root.attribute("header_type")) {
      if (*header == "UInt64")
        settings_.header_bytes = 8;
      else if (*header != "UInt32")
        fail("header_type \"" + *header + "\" is neither UInt32 nor UInt64");
    }
    if (const std::string* compressor = root.attribute("compressor")) {
      if (*compressor == "vtkZLibDataCompressor")
        settings_.zlib = true;
      else if (!compressor->empty())
        fail("compressor \"" + *compressor +
             "\" is not supported (vamir reads uncompressed data "
             "and vtkZLibDataCompressor)");
    }
    const auto appended = root.children_named("AppendedData");
    if (appended.empty()) return;
    const XmlElement& a = *appended[0];
    const std::string encoding = attribute(a, "encoding");
    if (encoding != "raw" && encoding != "base64")
      fail("AppendedData encoding \"" + encoding + "\" is neither raw nor base64");
    settings_.appended_base64 = encoding == "base64";
    std::size_t p = a.content_offset;
    while (p < in_.size() && is_space(in_[p])) ++p;
    if (p >= in_.size() || in_[p] != '_') fail("AppendedData does not start with its '_' marker");
    settings_.appended = in_.substr(p + 1);
    if (settings_.appended_base64)
      settings_.appended = settings_.appended.substr(0, settings_.appended.find('<'));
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

  // A DataArray of `tuples` tuples; nullopt for string arrays, which vamir ignores.
  std::optional<VtkCellArray> data_array(const XmlElement& e, std::int64_t tuples) const {
    VtkCellArray a;
    const std::string* name = e.attribute("Name");
    a.name = name ? *name : "unnamed";
    const std::string type_name = attribute(e, "type");
    if (type_name == "String") return std::nullopt;
    const auto type = xml_type(type_name);
    if (!type) fail("array '" + a.name + "' has unknown type \"" + type_name + "\"");
    a.floating_point = is_floating_point(*type);
    std::int64_t components = 1;
    if (e.attribute("NumberOfComponents"))
      components = numbers<std::int64_t>(e, "NumberOfComponents", 1)[0];
    if (e.attribute("NumberOfTuples") && numbers<std::int64_t>(e, "NumberOfTuples", 1)[0] != tuples)
      fail("array '" + a.name + "' has NumberOfTuples " + attribute(e, "NumberOfTuples") +
           " where " + std::to_string(tuples) + " are needed");
    const std::string format = attribute(e, "format");
    std::int64_t available = 0;
    std::optional<BinaryStream> stream;
    std::string text;
    if (format == "ascii") {
      for (const auto piece : e.text) text.append(piece);
      available = std::int64_t(text.size() + 1) / 2;
    } else if (format == "binary") {
      for (const auto piece : e.text) text.append(piece);
      stream = BinaryStream::base64(text);
    } else if (format == "appended") {
      if (settings_.appended.data() == nullptr)
        fail("array '" + a.name + "' is appended but the file has no AppendedData");
      const auto offset = numbers<std::int64_t>(e, "offset", 1)[0];
      if (offset < 0 || std::size_t(offset) > settings_.appended.size())
        fail("array '" + a.name + "' has offset " + std::to_string(offset) +
             " beyond the appended data of " + std::to_string(settings_.appended.size()) +
             " bytes");
      const std::string_view block = settings_.appended.substr(std::size_t(offset));
      stream = settings_.appended_base64 ? BinaryStream::base64(block) : BinaryStream::raw(block);
    } else {
      fail("array '" + a.name + "' has format \"" + format + "\", not ascii, binary or appended");
    }
    if (stream) {
      const std::int64_t bytes =
          std::int64_t(stream->remaining_bound()) * (settings_.zlib ? max_zlib_ratio : 1);
      available = bytes / size_of(*type);
    }
    check_array_shape(a.name, components, tuples, available, source_);
    a.components = int(components);
    for (int k = 0; k < a.components; ++k)
      if (const std::string* c = e.attribute("ComponentName" + std::to_string(k))) {
        a.component_names.resize(std::size_t(a.components));
        a.component_names[std::size_t(k)] = *c;
      }
    a.values.resize(std::size_t(components * tuples));
    if (format == "ascii")
      ascii_values(text, a);
    else if (settings_.zlib)
      compressed_values(*stream, *type, a);
    else
      binary_values(*stream, *type, a);
    return a;
  }

  void ascii_values(std::string_view text, VtkCellArray& a) const {
    const char* p = text.data();
    const char* end = p + text.size();
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      while (p < end && is_space(*p)) ++p;
      if (p == end)
        fail("array '" + a.name + "' has " + std::to_string(i) + " values where " +
             std::to_string(a.values.size()) + " are needed");
      const char* stop = std::find_if(p, end, is_space);
      const std::optional<double> value = to_double(std::string_view(p, std::size_t(stop - p)));
      if (!value)
        fail("value " + std::to_string(i) + " of array '" + a.name + "' is '" +
             std::string(p, std::min<std::size_t>(std::size_t(stop - p), 40)) + "', not a number");
      a.values[i] = *value;
      p = stop;
    }
    while (p < end && is_space(*p)) ++p;
    if (p != end)
      fail("array '" + a.name + "' has more than the " + std::to_string(a.values.size()) +
           " values needed");
  }

  std::uint64_t header_word(BinaryStream& s, const std::string& array) const {
    std::uint8_t bytes[8];
    if (!s.read(bytes, std::size_t(settings_.header_bytes)))
      fail("the binary header of array '" + array + "' is truncated or not valid base64");
    std::uint64_t v = 0;
    for (int b = 0; b < settings_.header_bytes; ++b) {
      const int shift = settings_.big_endian ? 8 * (settings_.header_bytes - 1 - b) : 8 * b;
      v |= std::uint64_t(bytes[b]) << shift;
    }
    return v;
  }

  void decode_into(BinaryStream& s, VtkScalar type, std::size_t first, std::size_t count,
                   VtkCellArray& a) const {
    std::vector<std::uint8_t> slice;
    const std::size_t size = std::size_t(size_of(type));
    const std::size_t per_slice = std::max<std::size_t>(1, slice_bytes / size);
    for (std::size_t done = 0; done < count; done += per_slice) {
      const std::size_t n = std::min(per_slice, count - done);
      slice.resize(n * size);
      if (!s.read(slice.data(), slice.size()))
        fail("the data of array '" + a.name + "' is truncated or not valid base64");
      decode_values(slice.data(), type, settings_.big_endian, std::int64_t(n),
                    a.values.data() + first + done);
    }
  }

  void binary_values(BinaryStream& s, VtkScalar type, VtkCellArray& a) const {
    const std::uint64_t declared = header_word(s, a.name);
    const std::uint64_t needed = a.values.size() * std::uint64_t(size_of(type));
    if (declared != needed)
      fail("array '" + a.name + "' declares " + std::to_string(declared) + " bytes where " +
           std::to_string(needed) + " are needed");
    decode_into(s, type, 0, a.values.size(), a);
  }

  // True when `blocks` blocks of `block_size` bytes, the last of `last`, hold exactly `needed`
  // bytes of whole elements; written with divisions so that hostile sizes cannot overflow.
  static bool describes(std::uint64_t blocks, std::uint64_t block_size, std::uint64_t last,
                        std::size_t element, std::uint64_t needed) {
    if (blocks == 0) return needed == 0;
    if (block_size == 0 || block_size % element != 0 || last > block_size || last % element != 0)
      return false;
    if (blocks == 1) return last == needed;
    return block_size <= needed && blocks - 1 <= (needed - last) / block_size &&
           (blocks - 1) * block_size + last == needed;
  }

  // vtkZLibDataCompressor: a header [blocks, block size, last block size (0: full), compressed
  // size of each block], then the zlib streams of the blocks.
  void compressed_values(BinaryStream& s, VtkScalar type, VtkCellArray& a) const {
    const std::uint64_t blocks = header_word(s, a.name);
    const std::uint64_t block_size = header_word(s, a.name);
    const std::uint64_t last_size = header_word(s, a.name);
    const std::uint64_t needed = a.values.size() * std::uint64_t(size_of(type));
    const std::uint64_t last = last_size == 0 ? block_size : last_size;
    const std::size_t element = std::size_t(size_of(type));
    if (!describes(blocks, block_size, last, element, needed) || blocks > s.remaining_bound())
      fail("the compression header of array '" + a.name + "' does not describe its " +
           std::to_string(needed) + " bytes");
    std::vector<std::uint64_t> compressed(blocks);
    for (auto& c : compressed) c = header_word(s, a.name);
    std::vector<std::uint8_t> in, out(std::size_t(std::min(block_size, needed)));
    std::size_t first = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      if (compressed[b] > s.remaining_bound())
        fail("block " + std::to_string(b) + " of array '" + a.name + "' is longer than the file");
      in.resize(std::size_t(compressed[b]));
      if (!s.read(in.data(), in.size()))
        fail("the data of array '" + a.name + "' is truncated or not valid base64");
      const std::size_t expected = std::size_t(b + 1 == blocks ? last : block_size);
      uLongf produced = uLongf(expected);
      if (uncompress(out.data(), &produced, in.data(), uLong(in.size())) != Z_OK ||
          produced != expected)
        fail("block " + std::to_string(b) + " of array '" + a.name + "' is not valid zlib data");
      decode_values(out.data(), type, settings_.big_endian, std::int64_t(expected / element),
                    a.values.data() + first);
      first += expected / element;
    }
  }

  std::string_view in_;
  const std::string& source_;
  FileSettings settings_;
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

VtkCellData read_vtk_xml(std::string_view bytes, const std::string& source) {
  return XmlReader(bytes, source).read();
}

void write_vtk_xml(const VtkCellDataOut& data, XmlDataset dataset, XmlEncoding encoding,
                   std::ostream& out) {
  XmlWriter(out, dataset, encoding).write(data);
}

}  // namespace vamir::io::detail
