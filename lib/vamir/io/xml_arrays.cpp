#include "vamir/io/detail/xml_arrays.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>

#include "vamir/error.h"
#include "vamir/io/detail/base64.h"

namespace vamir::inline io::detail {
namespace {

// zlib cannot expand data by more than about this factor, which bounds what compressed blocks
// of a given size can declare.
constexpr std::int64_t max_zlib_ratio = 1032;
// Values are decoded in slices of this many bytes, so no second copy of an array is made.
constexpr std::size_t slice_bytes = 1 << 16;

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

}  // namespace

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

void XmlArrays::fail(const std::string& what) const {
  throw InputError(source_ + ": " + what + " (VTK XML)");
}

std::string XmlArrays::attribute(const XmlElement& e, std::string_view key) const {
  const std::string* v = e.attribute(key);
  if (!v) fail("<" + e.name + "> lacks the attribute " + std::string(key));
  return *v;
}

void XmlArrays::read_settings(const XmlElement& root) {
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
  while (p < in_.size() && is_xml_space(in_[p])) ++p;
  if (p >= in_.size() || in_[p] != '_') fail("AppendedData does not start with its '_' marker");
  settings_.appended = in_.substr(p + 1);
  if (settings_.appended_base64)
    settings_.appended = settings_.appended.substr(0, settings_.appended.find('<'));
}

// A DataArray of `tuples` tuples; nullopt for string arrays, which vamir ignores.
std::optional<VtkCellArray> XmlArrays::data_array(const XmlElement& e, std::int64_t tuples) const {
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
    fail("array '" + a.name + "' has NumberOfTuples " + attribute(e, "NumberOfTuples") + " where " +
         std::to_string(tuples) + " are needed");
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
           " beyond the appended data of " + std::to_string(settings_.appended.size()) + " bytes");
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
  check_array_shape(a.name, components, tuples, available, source_, budget_);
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

void XmlArrays::ascii_values(std::string_view text, VtkCellArray& a) const {
  const char* p = text.data();
  const char* end = p + text.size();
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    while (p < end && is_xml_space(*p)) ++p;
    if (p == end)
      fail("array '" + a.name + "' has " + std::to_string(i) + " values where " +
           std::to_string(a.values.size()) + " are needed");
    const char* stop = std::find_if(p, end, is_xml_space);
    const std::optional<double> value = to_double(std::string_view(p, std::size_t(stop - p)));
    if (!value)
      fail("value " + std::to_string(i) + " of array '" + a.name + "' is '" +
           std::string(p, std::min<std::size_t>(std::size_t(stop - p), 40)) + "', not a number");
    a.values[i] = *value;
    p = stop;
  }
  while (p < end && is_xml_space(*p)) ++p;
  if (p != end)
    fail("array '" + a.name + "' has more than the " + std::to_string(a.values.size()) +
         " values needed");
}

std::uint64_t XmlArrays::header_word(BinaryStream& s, const std::string& array) const {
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

void XmlArrays::decode_into(BinaryStream& s, VtkScalar type, std::size_t first, std::size_t count,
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

void XmlArrays::binary_values(BinaryStream& s, VtkScalar type, VtkCellArray& a) const {
  const std::uint64_t declared = header_word(s, a.name);
  const std::uint64_t needed = a.values.size() * std::uint64_t(size_of(type));
  if (declared != needed)
    fail("array '" + a.name + "' declares " + std::to_string(declared) + " bytes where " +
         std::to_string(needed) + " are needed");
  decode_into(s, type, 0, a.values.size(), a);
}

// True when `blocks` blocks of `block_size` bytes, the last of `last`, hold exactly `needed`
// bytes of whole elements; written with divisions so that hostile sizes cannot overflow.
bool XmlArrays::describes(std::uint64_t blocks, std::uint64_t block_size, std::uint64_t last,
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
void XmlArrays::compressed_values(BinaryStream& s, VtkScalar type, VtkCellArray& a) const {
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

}  // namespace vamir::inline io::detail
