#pragma once
// A small XML reader for VTK XML files: elements, attributes and text, no DTDs or namespaces.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vamir::inline io::detail {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< entities decoded
  std::vector<std::string_view> text;  ///< the element's own text pieces, raw, views into the input
  std::vector<XmlElement> children;
  std::size_t content_offset = 0;  ///< byte offset in the input just past the start tag

  /// The value of attribute `key`, or nullptr when absent.
  const std::string* attribute(std::string_view key) const;
  /// The children named `child_name`.
  std::vector<const XmlElement*> children_named(std::string_view child_name) const;
};

/// Parses `input` into its root element. Parsing stops at the start tag of an element named
/// `stop_at` (VTK's AppendedData, whose raw bytes are not XML): that element is kept with its
/// content_offset and no content, and its unclosed ancestors are accepted as they are.
/// \throw InputError naming `source` and the byte offset of malformed markup.
XmlElement parse_xml(std::string_view input, const std::string& source,
                     std::string_view stop_at = "AppendedData");

}  // namespace vamir::io::detail
