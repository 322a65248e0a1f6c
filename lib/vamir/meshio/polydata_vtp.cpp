// VTK XML PolyData (.vtp). Read: one Piece; DataArray formats ascii, binary (inline base64) and
// appended (raw or base64); header_type UInt32 or UInt64; either byte order; no compression or
// vtkZLibDataCompressor. Written: version 1.0, little-endian, UInt64 headers, ascii values or raw
// appended data, optionally zlib-compressed in VTK's block layout.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "vamir/io/detail/base64.h"
#include "vamir/io/detail/vtk_dataset.h"
#include "vamir/io/detail/xml.h"
#include "vamir/limits.h"
#include "vamir/meshio/detail/mesh_scanner.h"
#include "vamir/meshio/detail/polydata.h"

namespace vamir::inline meshio::detail {
using namespace vamir::io::detail;  // the parsers of io/detail
namespace {

using Element = XmlElement;

const Element* first_child(const Element& e, std::string_view name) {
  for (const Element& c : e.children)
    if (c.name == name) return &c;
  return nullptr;
}

// Data arrays.

// A DataArray type; `scalar` is empty for String arrays.
struct XmlTypeName {
  std::string_view name;
  std::optional<VtkScalar> scalar;
};

constexpr std::array<XmlTypeName, 13> xml_types = {{
    {"Int8", VtkScalar::int8},
    {"UInt8", VtkScalar::uint8},
    {"Int16", VtkScalar::int16},
    {"UInt16", VtkScalar::uint16},
    {"Int32", VtkScalar::int32},
    {"UInt32", VtkScalar::uint32},
    {"Int64", VtkScalar::int64},
    {"UInt64", VtkScalar::uint64},
    {"Float32", VtkScalar::float32},
    {"Float64", VtkScalar::float64},
    {"Char", VtkScalar::int8},
    {"UnsignedChar", VtkScalar::uint8},
    {"String", std::nullopt},
}};

// zlib cannot expand data by more than about 1032 times; a larger declared ratio is a lie.
constexpr std::int64_t max_inflation = 1032;

class VtpReader {
 public:
  VtpReader(std::string_view bytes, const std::string& source, MemoryBudget& budget)
      : s_(bytes, source, &budget), budget_(budget) {}

  PolyData read() {
    root_ = parse_xml(s_.bytes(), s_.source());
    const Element& root = root_;
    if (root.name != "VTKFile") fail(root, "the root element is not <VTKFile>");
    const std::string* type = root.attribute("type");
    if (!type || *type != "PolyData")
      fail(root,
           "the file holds " + (type ? quoted(*type) : std::string("no type")) + ", not PolyData");
    read_file_attributes(root);
    find_appended_data(root);
    const Element* poly = first_child(root, "PolyData");
    if (!poly) fail(root, "no <PolyData> element");
    if (const Element* field = first_child(*poly, "FieldData")) read_field_data(*field);
    const Element* piece = nullptr;
    for (const Element& c : poly->children) {
      if (c.name != "Piece") continue;
      if (piece) fail(c, "more than one <Piece>; only single-piece files are read");
      piece = &c;
    }
    if (!piece) fail(*poly, "no <Piece> element");
    read_piece(*piece);
    return std::move(data_);
  }

 private:
  // Appended data start after the '_' that follows <AppendedData>; its raw bytes are not XML.
  void find_appended_data(const Element& root) {
    const Element* appended = first_child(root, "AppendedData");
    if (!appended) return;
    const std::string* encoding = appended->attribute("encoding");
    appended_encoding_ = encoding ? *encoding : "base64";
    const std::string_view bytes = s_.bytes();
    std::size_t p = appended->content_offset;
    while (p < bytes.size() &&
           (bytes[p] == ' ' || bytes[p] == '\t' || bytes[p] == '\r' || bytes[p] == '\n'))
      ++p;
    if (p >= bytes.size() || bytes[p] != '_') fail(*appended, "<AppendedData> must begin with '_'");
    appended_ = bytes.substr(p + 1);
  }

  void read_file_attributes(const Element& root) {
    if (const std::string* order = root.attribute("byte_order")) {
      if (*order == "BigEndian") {
        order_ = std::endian::big;
      } else if (*order != "LittleEndian") {
        fail(root, "unknown byte_order " + quoted(*order));
      }
    }
    if (const std::string* header = root.attribute("header_type")) {
      if (*header == "UInt64") {
        header_size_ = 8;
      } else if (*header != "UInt32") {
        fail(root, "unknown header_type " + quoted(*header));
      }
    }
    if (const std::string* compressor = root.attribute("compressor")) {
      if (*compressor == "vtkZLibDataCompressor") {
        compressed_ = true;
      } else if (!compressor->empty()) {
        fail(root,
             "unsupported compressor " + quoted(*compressor) + " (only vtkZLibDataCompressor)");
      }
    }
  }

  void read_field_data(const Element& field) {
    for (const Element& a : field.children) {
      if (a.name != "DataArray" && a.name != "Array") continue;
      const std::string* name = a.attribute("Name");
      if (!name) continue;
      const std::optional<std::int64_t> tuples = optional_count(a, "NumberOfTuples", max_materials);
      if (*name == "material_names") {
        if (!tuples) fail(a, "material_names lacks NumberOfTuples");
        data_.material_names = strings(a, *tuples);
      } else if (*name == "dimension") {
        const std::vector<double> v = numbers(a, tuples.value_or(1), "dimension");
        if (v.size() != 1 || !(std::abs(v[0]) < 1e9))
          fail(a, "the dimension field must hold one small integer");
        data_.dimension = std::int64_t(v[0]);
      }
    }
  }

  void read_piece(const Element& piece) {
    const std::int64_t points = count(piece, "NumberOfPoints", max_mesh_points);
    const std::int64_t verts = count(piece, "NumberOfVerts", max_mesh_faces);
    const std::int64_t lines = count(piece, "NumberOfLines", max_mesh_faces);
    const std::int64_t strips = count(piece, "NumberOfStrips", max_mesh_faces);
    const std::int64_t polys = count(piece, "NumberOfPolys", max_mesh_faces);
    s_.charge(points, mesh_bytes_per_point, "points");
    s_.charge(verts + lines + strips + polys, mesh_bytes_per_cell, "cells");
    if (points > 0) {
      const Element* p = first_child(piece, "Points");
      const Element* array = p ? first_child(*p, "DataArray") : nullptr;
      if (!array) fail(piece, "no <Points> data array");
      if (components(*array) != 3) fail(*array, "points must have 3 components");
      const std::vector<double> xyz = numbers(*array, 3 * points, "points");
      data_.points.resize(std::size_t(points));
      for (std::size_t i = 0; i < data_.points.size(); ++i)
        data_.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    }
    read_cells(piece, "Verts", verts, data_.verts);
    read_cells(piece, "Lines", lines, data_.lines);
    read_cells(piece, "Polys", polys, data_.polys);
    read_cells(piece, "Strips", strips, data_.strips);
    if (const Element* pd = first_child(piece, "PointData"))
      read_arrays(*pd, points, data_.point_arrays);
    if (const Element* cd = first_child(piece, "CellData"))
      read_arrays(*cd, data_.cell_count(), data_.cell_arrays);
  }

  void read_cells(const Element& piece, std::string_view kind, std::int64_t n, Cells& cells) {
    if (n == 0) return;
    const Element* e = first_child(piece, kind);
    if (!e)
      fail(piece, "the piece declares " + std::to_string(n) + " " + std::string(kind) +
                      " but has no <" + std::string(kind) + ">");
    const Element* offsets_element = named_child(*e, "offsets");
    const Element* connectivity_element = named_child(*e, "connectivity");
    std::vector<double> ends = numbers(*offsets_element, n, std::string(kind) + " offsets");
    cells.offsets.reserve(std::size_t(n + 1));
    for (std::size_t i = 0; i < ends.size(); ++i) {
      const double end = ends[i];
      if (!(end >= double(cells.offsets.back()) && end <= double(max_mesh_indices)))
        fail(*offsets_element,
             std::string(kind) + " offsets must increase from 0 (cell " + std::to_string(i) + ")");
      cells.offsets.push_back(std::int64_t(end));
    }
    ends = {};
    s_.charge(cells.offsets.back(), mesh_bytes_per_index, std::string(kind) + " vertex references");
    const std::vector<double> ids =
        numbers(*connectivity_element, cells.offsets.back(), std::string(kind) + " connectivity");
    cells.connectivity.reserve(ids.size());
    for (const double id : ids) {
      if (!(id >= 0 && id <= double(max_mesh_indices)))
        fail(*connectivity_element, std::string(kind) + " connectivity holds " + format_real(id));
      cells.connectivity.push_back(std::int64_t(id));
    }
  }

  const Element* named_child(const Element& e, std::string_view name) {
    for (const Element& c : e.children)
      if (c.name == "DataArray" && c.attribute("Name") && *c.attribute("Name") == name) return &c;
    fail(e, "<" + std::string(e.name) + "> has no '" + std::string(name) + "' array");
  }

  void read_arrays(const Element& section, std::int64_t tuples, std::vector<Array>& out) {
    for (const Element& a : section.children) {
      if (a.name != "DataArray") continue;
      const std::string* name = a.attribute("Name");
      if (!name) fail(a, "a data array without a Name");
      if (!value_type(a).scalar) continue;
      const int n = components(a);
      s_.charge(tuples * n, mesh_bytes_per_value, "values of array " + quoted(*name));
      out.push_back(
          {*name, n, ValueType::float64, numbers(a, tuples * n, "array " + quoted(*name))});
    }
  }

  std::int64_t count(const Element& e, std::string_view key, std::int64_t limit) {
    return optional_count(e, key, limit).value_or(0);
  }

  std::optional<std::int64_t> optional_count(const Element& e, std::string_view key,
                                             std::int64_t limit) {
    const std::string* text = e.attribute(key);
    if (!text) return std::nullopt;
    const auto value = parse_integer(*text);
    if (!value || *value < 0 || *value > limit)
      fail(e, std::string(key) + "=" + quoted(*text) + " is not a count in [0, " +
                  std::to_string(limit) + "]");
    return *value;
  }

  int components(const Element& a) {
    const std::int64_t n = optional_count(a, "NumberOfComponents", 1024).value_or(1);
    if (n < 1) fail(a, "NumberOfComponents must be at least 1");
    return int(n);
  }

  XmlTypeName value_type(const Element& a) {
    const std::string* type = a.attribute("type");
    if (!type) fail(a, "a data array without a type");
    for (const XmlTypeName& t : xml_types)
      if (t.name == *type) return t;
    fail(a, "unsupported data type " + quoted(*type));
  }

  // `expected` values of the array, as doubles.
  std::vector<double> numbers(const Element& a, std::int64_t expected, const std::string& what) {
    const std::optional<VtkScalar> type = value_type(a).scalar;
    if (!type) fail(a, what + " cannot be strings");
    std::vector<double> values;
    if (format(a) == "ascii") {
      const std::string joined = text_of(a);
      Scanner text(joined, s_.source());
      if (expected > std::int64_t(joined.size() / 2 + 1))
        fail(a,
             what + ": " + std::to_string(expected) + " values cannot fit in the element's text");
      values.reserve(std::size_t(expected));
      while (!(text.skip_whitespace(), text.at_end())) {
        if (std::int64_t(values.size()) == expected)
          fail(a, what + " has more than " + std::to_string(expected) + " values");
        const std::string_view token = text.token();
        const auto v = parse_real(token);
        if (!v) fail(a, what + ": " + quoted(token) + " is not a number");
        values.push_back(*v);
      }
    } else {
      const std::string bytes =
          binary(a, std::size_t(expected) * std::size_t(size_of(*type)), what);
      values.resize(std::size_t(expected));
      decode_values(reinterpret_cast<const std::uint8_t*>(bytes.data()), *type,
                    order_ == std::endian::big, expected, values.data());
    }
    if (std::int64_t(values.size()) != expected)
      fail(a, what + " has " + std::to_string(values.size()) + " values, expected " +
                  std::to_string(expected));
    return values;
  }

  std::vector<std::string> strings(const Element& a, std::int64_t expected) {
    if (value_type(a).scalar) fail(a, "material_names must be a String array");
    std::string bytes;
    if (format(a) == "ascii") {
      const std::string joined = text_of(a);
      Scanner text(joined, s_.source());
      while (!(text.skip_whitespace(), text.at_end())) {
        const auto code = parse_integer(text.token());
        if (!code || *code < 0 || *code > 255)
          fail(a, "material_names holds a value that is not a character code");
        bytes += char(*code);
      }
    } else {
      bytes = binary(a, std::nullopt, "material_names");
    }
    std::vector<std::string> out;
    std::size_t begin = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      if (bytes[i] != '\0') continue;
      out.push_back(bytes.substr(begin, i - begin));
      begin = i + 1;
    }
    if (begin != bytes.size() || std::int64_t(out.size()) != expected)
      fail(a, "material_names holds " + std::to_string(out.size()) +
                  " terminated strings, expected " + std::to_string(expected));
    return out;
  }

  std::string format(const Element& a) {
    const std::string* f = a.attribute("format");
    if (!f) fail(a, "a data array without a format");
    if (*f != "ascii" && *f != "binary" && *f != "appended")
      fail(a, "unknown format " + quoted(*f));
    return *f;
  }

  // Binary bytes from inline base64 or appended data: a header (byte count, or for compressed
  // data the block count, block size, last block size and each block's compressed size), then
  // the data. `expected` is the byte count the array must have when it is known.
  std::string binary(const Element& a, std::optional<std::size_t> expected,
                     const std::string& what) {
    ByteSource source = byte_source(a, what);
    const auto word = [&]() {
      std::uint8_t b[8];
      source.read(b, std::size_t(header_size_), what + " header");
      std::uint64_t value = 0;
      for (int i = 0; i < header_size_; ++i)
        value = value << 8 | b[order_ == std::endian::little ? header_size_ - 1 - i : i];
      return value;
    };
    std::string out;
    if (!compressed_) {
      const std::uint64_t size = word();
      check_declared_size(a, size, expected, source.remaining_bound(), what);
      charge_bytes(size, "decoding", what);
      out.resize(std::size_t(size));
      source.read(reinterpret_cast<std::uint8_t*>(out.data()), out.size(), what);
      return out;
    }
    const std::uint64_t blocks = word();
    const std::uint64_t block_size = word();
    const std::uint64_t last_size = word();
    if (blocks > source.remaining_bound() / std::uint64_t(header_size_))
      fail(a, what + ": " + std::to_string(blocks) + " compressed blocks cannot fit in the file");
    if (blocks > 0 &&
        (block_size == 0 || block_size > (std::uint64_t(1) << 32) || last_size > block_size))
      fail(a, what + ": unreasonable compression block sizes");
    std::vector<std::uint64_t> compressed(static_cast<std::size_t>(blocks));
    std::uint64_t compressed_total = 0;
    for (auto& c : compressed) {
      c = word();
      compressed_total += std::min(c, source.remaining_bound() + 1);
      if (compressed_total > source.remaining_bound())
        fail(a, what + ": compressed blocks run past the end of the file");
    }
    const std::uint64_t size =
        blocks == 0 ? 0 : (blocks - 1) * block_size + (last_size ? last_size : block_size);
    if (size > std::uint64_t(max_inflation) * compressed_total + 64)
      fail(a, what + ": declared size " + std::to_string(size) + " is not what zlib can produce");
    check_declared_size(a, size, expected, std::uint64_t(-1), what);
    charge_bytes(size, "decompressing", what);
    out.resize(std::size_t(size));
    std::string block;
    std::size_t at = 0;
    for (std::size_t b = 0; b < compressed.size(); ++b) {
      block.resize(std::size_t(compressed[b]));
      source.read(reinterpret_cast<std::uint8_t*>(block.data()), block.size(), what);
      const std::size_t want = b + 1 == compressed.size() && last_size ? std::size_t(last_size)
                                                                       : std::size_t(block_size);
      uLongf produced = uLongf(want);
      const int status =
          uncompress(reinterpret_cast<Bytef*>(out.data() + at), &produced,
                     reinterpret_cast<const Bytef*>(block.data()), uLong(block.size()));
      if (status != Z_OK || produced != want)
        fail(a, what + ": compressed block " + std::to_string(b) + " is corrupt");
      at += want;
    }
    return out;
  }

  // The bytes of a binary array, as its header or its zlib blocks' header declares them.
  void charge_bytes(std::uint64_t size, std::string_view verb, const std::string& what) {
    budget_.charge(std::int64_t(std::min<std::uint64_t>(size, std::uint64_t(1) << 62)), s_.source(),
                   std::string(verb) + " " + std::to_string(size) + " bytes of " + what);
  }

  // The element's own text (its pieces between child elements joined by a blank): a copy, of
  // ascii values or of base64 data, charged as such.
  std::string text_of(const Element& e) {
    std::size_t size = 0;
    for (const std::string_view piece : e.text) size += piece.size() + 1;
    budget_.charge(std::int64_t(size), s_.source(),
                   "the " + std::to_string(size) + " characters of <" + std::string(e.name) + ">");
    std::string text;
    text.reserve(size);
    for (const std::string_view piece : e.text) {
      text += piece;
      text += ' ';
    }
    return text;
  }

  void check_declared_size(const Element& a, std::uint64_t size,
                           std::optional<std::size_t> expected, std::uint64_t bound,
                           const std::string& what) {
    if (expected && size != *expected)
      fail(a, what + " holds " + std::to_string(size) + " bytes, expected " +
                  std::to_string(*expected));
    if (size > bound)
      fail(a, what + ": " + std::to_string(size) + " bytes declared, but the file ends first");
  }

  // Bytes of one array, from raw appended data or decoded from base64 text.
  class ByteSource {
   public:
    ByteSource(VtpReader& reader, const Element& a, std::string_view bytes, bool base64)
        : reader_(reader), element_(a), raw_(bytes), base64_(bytes), is_base64_(base64) {}
    void read(std::uint8_t* out, std::size_t n, const std::string& what) {
      if (is_base64_) {
        if (base64_.read(out, n))
          reader_.fail(element_, what + ": the base64 data end early or hold a bad character");
        return;
      }
      if (n > raw_.size()) reader_.fail(element_, what + ": the appended data end early");
      std::memcpy(out, raw_.data(), n);
      raw_.remove_prefix(n);
    }
    std::uint64_t remaining_bound() const {
      return is_base64_ ? base64_.remaining_bound() : raw_.size();
    }

   private:
    VtpReader& reader_;
    const Element& element_;
    std::string_view raw_;
    Base64Reader base64_;
    bool is_base64_;
  };

  ByteSource byte_source(const Element& a, const std::string& what) {
    if (format(a) == "binary") {
      inline_text_ = text_of(a);
      return ByteSource(*this, a, inline_text_, true);
    }
    if (!appended_encoding_) fail(a, what + " is appended, but the file has no <AppendedData>");
    const auto offset = optional_count(a, "offset", std::numeric_limits<std::int64_t>::max());
    if (!offset) fail(a, what + " is appended but has no offset");
    if (std::uint64_t(*offset) > appended_.size())
      fail(a, what + ": offset beyond the end of the file");
    const bool base64 = *appended_encoding_ == "base64";
    if (!base64 && *appended_encoding_ != "raw")
      fail(a, "unknown AppendedData encoding " + quoted(*appended_encoding_));
    return ByteSource(*this, a, appended_.substr(std::size_t(*offset)), base64);
  }

  [[noreturn]] void fail(const Element& e, const std::string& message) {
    s_.seek(e.content_offset);
    s_.fail(message);
  }

  Scanner s_;
  MemoryBudget& budget_;
  Element root_;
  std::optional<std::string> appended_encoding_;
  std::string_view appended_;
  std::string inline_text_;  ///< the base64 text of the inline array being decoded
  PolyData data_;
  std::endian order_ = std::endian::little;
  int header_size_ = 4;
  bool compressed_ = false;
};

// Writing.

constexpr std::size_t block_size = 32768;  // VTK's default compression block size

void put_little(std::string& out, const void* value, std::size_t size) {
  const auto* b = static_cast<const char*>(value);
  if (std::endian::native == std::endian::little) {
    out.append(b, size);
  } else {
    for (std::size_t i = size; i-- > 0;) out += b[i];
  }
}

std::string escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 32) {
          out += "&#" + std::to_string(int(c)) + ";";
        } else {
          out += c;
        }
    }
  }
  return out;
}

class VtpWriter {
 public:
  VtpWriter(std::ostream& out, Encoding encoding, Compression compression)
      : out_(out),
        binary_(encoding == Encoding::binary),
        compressed_(compression == Compression::zlib) {}

  void write(const PolyData& data) {
    out_ << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
            "byte_order=\"LittleEndian\" header_type=\"UInt64\""
         << (compressed_ ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n  <PolyData>\n";
    if (data.material_names || data.dimension) {
      out_ << "    <FieldData>\n";
      if (data.material_names) write_names(*data.material_names);
      if (data.dimension)
        write_array("      ", "Int32", "dimension", 1, " NumberOfTuples=\"1\"",
                    {double(*data.dimension)});
      out_ << "    </FieldData>\n";
    }
    out_ << "    <Piece NumberOfPoints=\"" << data.points.size() << "\" NumberOfVerts=\""
         << data.verts.count() << "\" NumberOfLines=\"" << data.lines.count()
         << "\" NumberOfStrips=\"" << data.strips.count() << "\" NumberOfPolys=\""
         << data.polys.count() << "\">\n";
    write_section("PointData", data.point_arrays);
    write_section("CellData", data.cell_arrays);
    std::vector<double> xyz;
    xyz.reserve(3 * data.points.size());
    for (const Vec3& p : data.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    out_ << "      <Points>\n";
    write_array("        ", "Float64", "Points", 3, "", xyz);
    out_ << "      </Points>\n";
    write_cells("Verts", data.verts);
    write_cells("Lines", data.lines);
    write_cells("Strips", data.strips);
    write_cells("Polys", data.polys);
    out_ << "    </Piece>\n  </PolyData>\n";
    if (binary_) {
      out_ << "  <AppendedData encoding=\"raw\">\n   _";
      out_.write(appended_.data(), std::streamsize(appended_.size()));
      out_ << "\n  </AppendedData>\n";
    }
    out_ << "</VTKFile>\n";
  }

 private:
  void write_names(const std::vector<std::string>& names) {
    std::string bytes;
    for (const std::string& n : names) bytes += n + '\0';
    out_ << "      <Array type=\"String\" Name=\"material_names\" NumberOfTuples=\"" << names.size()
         << "\"";
    if (binary_) {
      out_ << " format=\"appended\" offset=\"" << append(bytes) << "\"/>\n";
      return;
    }
    out_ << " format=\"ascii\">\n       ";
    for (const char c : bytes) out_ << ' ' << int(static_cast<unsigned char>(c));
    out_ << "\n      </Array>\n";
  }

  void write_section(std::string_view tag, const std::vector<Array>& arrays) {
    out_ << "      <" << tag << ">\n";
    for (const Array& a : arrays)
      write_array("        ", a.type == ValueType::int32 ? "Int32" : "Float64", a.name,
                  a.components, "", a.values);
    out_ << "      </" << tag << ">\n";
  }

  void write_cells(std::string_view tag, const Cells& cells) {
    if (cells.count() == 0) return;
    out_ << "      <" << tag << ">\n";
    write_indices("connectivity", cells.connectivity);
    write_indices("offsets", {cells.offsets.begin() + 1, cells.offsets.end()});
    out_ << "      </" << tag << ">\n";
  }

  void write_indices(std::string_view name, const std::vector<std::int64_t>& values) {
    out_ << "        <DataArray type=\"Int64\" Name=\"" << name << "\"";
    if (binary_) {
      std::string bytes;
      bytes.reserve(8 * values.size());
      for (const std::int64_t v : values) put_little(bytes, &v, 8);
      out_ << " format=\"appended\" offset=\"" << append(bytes) << "\"/>\n";
      return;
    }
    out_ << " format=\"ascii\">\n";
    char buffer[32];
    for (std::size_t i = 0; i < values.size(); ++i) {
      char* end = std::to_chars(buffer, buffer + sizeof buffer, values[i]).ptr;
      *end++ = (i + 1) % 12 == 0 || i + 1 == values.size() ? '\n' : ' ';
      out_.write(buffer, end - buffer);
    }
    out_ << "        </DataArray>\n";
  }

  void write_array(std::string_view indent, std::string_view type, std::string_view name,
                   int components, std::string_view extra, const std::vector<double>& values) {
    out_ << indent << "<DataArray type=\"" << type << "\" Name=\"" << escaped(name) << "\"";
    if (components != 1) out_ << " NumberOfComponents=\"" << components << "\"";
    out_ << extra;
    const bool int32 = type == "Int32";
    if (binary_) {
      std::string bytes;
      bytes.reserve(values.size() * (int32 ? 4 : 8));
      for (const double v : values) {
        if (int32) {
          const auto i = std::int32_t(v);
          put_little(bytes, &i, 4);
        } else {
          put_little(bytes, &v, 8);
        }
      }
      out_ << " format=\"appended\" offset=\"" << append(bytes) << "\"/>\n";
      return;
    }
    out_ << " format=\"ascii\">\n";
    char buffer[32];
    const std::size_t per_row = components == 3 ? 3 : 9;
    for (std::size_t i = 0; i < values.size(); ++i) {
      char* end = int32 ? std::to_chars(buffer, buffer + sizeof buffer, std::int32_t(values[i])).ptr
                        : std::to_chars(buffer, buffer + sizeof buffer, values[i]).ptr;
      *end++ = (i + 1) % per_row == 0 || i + 1 == values.size() ? '\n' : ' ';
      out_.write(buffer, end - buffer);
    }
    out_ << indent << "</DataArray>\n";
  }

  // Appends one array's header and data to the appended block; returns its offset.
  std::size_t append(const std::string& bytes) {
    const std::size_t offset = appended_.size();
    if (!compressed_) {
      const std::uint64_t size = bytes.size();
      put_little(appended_, &size, 8);
      appended_ += bytes;
      return offset;
    }
    const std::uint64_t blocks = (bytes.size() + block_size - 1) / block_size;
    const std::uint64_t words[3] = {blocks, block_size, bytes.size() % block_size};
    for (const std::uint64_t w : words) put_little(appended_, &w, 8);
    const std::size_t sizes_at = appended_.size();
    appended_.append(std::size_t(8 * blocks), '\0');
    std::string block;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::size_t begin = std::size_t(b) * block_size;
      const std::size_t n = std::min(block_size, bytes.size() - begin);
      uLongf produced = compressBound(uLong(n));
      block.resize(produced);
      if (compress(reinterpret_cast<Bytef*>(block.data()), &produced,
                   reinterpret_cast<const Bytef*>(bytes.data() + begin), uLong(n)) != Z_OK)
        throw std::runtime_error("zlib compression failed");
      const std::uint64_t size = produced;
      std::string word;
      put_little(word, &size, 8);
      appended_.replace(sizes_at + 8 * std::size_t(b), 8, word);
      appended_.append(block.data(), produced);
    }
    return offset;
  }

  std::ostream& out_;
  bool binary_;
  bool compressed_;
  std::string appended_;
};

}  // namespace

PolyData read_vtp(std::string_view bytes, const std::string& source, MemoryBudget& budget) {
  return VtpReader(bytes, source, budget).read();
}

void write_vtp(const PolyData& data, std::ostream& out, Encoding encoding,
               Compression compression) {
  VtpWriter(out, encoding, compression).write(data);
}

}  // namespace vamir::inline meshio::detail
