#pragma once
// The DataArray elements of VTK XML files (VTK File Formats, "XML File Formats"), shared by the
// ImageData, RectilinearGrid and UnstructuredGrid readers: the file-wide settings (byte order,
// header type, compressor, AppendedData) and each array's values in every encoding.
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vamir/io/detail/vtk_dataset.h"
#include "vamir/io/detail/xml.h"

namespace vamir::inline io::detail {

inline bool is_xml_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

class BinaryStream;

struct FileSettings {
  bool big_endian = false;
  int header_bytes = 4;
  bool zlib = false;
  std::string_view appended;  // the appended data after its '_' marker
  bool appended_base64 = false;
};

/// Reads the arrays of one parsed file; `in` and `source` must outlive it.
class XmlArrays {
 public:
  XmlArrays(std::string_view in, const std::string& source, MemoryBudget& budget)
      : in_(in), source_(source), budget_(budget) {}

  /// Reads byte_order, header_type, compressor and the AppendedData block of the root element.
  /// \throw InputError on values VTK does not define or vamir does not read.
  void read_settings(const XmlElement& root);

  /// \throw InputError: `source: what (VTK XML)`.
  [[noreturn]] void fail(const std::string& what) const;
  /// The file's name, for messages.
  const std::string& source() const { return source_; }
  /// The run's memory budget, charged as arrays are declared.
  MemoryBudget& budget() const { return budget_; }

  /// The attribute's value. \throw InputError when it is absent.
  std::string attribute(const XmlElement& e, std::string_view key) const;

  /// Exactly `count` numbers of the attribute. \throw InputError otherwise.
  template <class T>
  std::vector<T> numbers(const XmlElement& e, std::string_view key, std::size_t count) const {
    const std::string text = attribute(e, key);
    std::vector<T> out;
    const char* p = text.data();
    const char* end = p + text.size();
    while (true) {
      while (p < end && is_xml_space(*p)) ++p;
      if (p == end) break;
      T v{};
      const auto [next, ec] = std::from_chars(p, end, v);
      if (ec != std::errc() || (next < end && !is_xml_space(*next)) || out.size() == count)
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

  /// A DataArray of `tuples` tuples (components from NumberOfComponents); nullopt for String
  /// arrays, which vamir ignores. \throw InputError when it is malformed, has another
  /// NumberOfTuples, or is truncated; sizes are checked (check_array_shape) before allocating.
  std::optional<VtkCellArray> data_array(const XmlElement& e, std::int64_t tuples) const;

 protected:
  std::string_view in_;
  const std::string& source_;
  MemoryBudget& budget_;

 private:
  void ascii_values(std::string_view text, VtkCellArray& a) const;
  std::uint64_t header_word(BinaryStream& s, const std::string& array) const;
  void decode_into(BinaryStream& s, VtkScalar type, std::size_t first, std::size_t count,
                   VtkCellArray& a) const;
  void binary_values(BinaryStream& s, VtkScalar type, VtkCellArray& a) const;
  static bool describes(std::uint64_t blocks, std::uint64_t block_size, std::uint64_t last,
                        std::size_t element, std::uint64_t needed);
  void compressed_values(BinaryStream& s, VtkScalar type, VtkCellArray& a) const;

  FileSettings settings_;
};

}  // namespace vamir::inline io::detail
