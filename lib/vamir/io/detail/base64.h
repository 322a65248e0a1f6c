#pragma once
// Base64 (RFC 4648) as VTK XML files use it for binary data.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string_view>

namespace vamir::inline io::detail {

/// Encodes bytes as base64 onto a stream as they are written; finish() writes the last, padded
/// group. Bytes written after finish() start a new padded stream.
class Base64Writer {
 public:
  explicit Base64Writer(std::ostream& out) : out_(out) {}
  void write(const void* data, std::size_t size);
  void finish();

 private:
  std::ostream& out_;
  std::uint8_t pending_[3] = {};
  int pending_count_ = 0;
};

/// Decodes base64 text on demand, ignoring whitespace. Padding ('=') may end a group anywhere and
/// decoding resumes after it, since VTK encodes a compressed array's header and its blocks as
/// separate padded streams.
class Base64Reader {
 public:
  explicit Base64Reader(std::string_view text) : text_(text) {}
  /// Decodes the next `size` bytes into `out`. Returns the offset in the text of the first
  /// offending character (or the text size when it ends early) on failure.
  std::optional<std::size_t> read(std::uint8_t* out, std::size_t size);
  /// An upper bound of the bytes left to decode (for checking declared sizes before allocating).
  std::size_t remaining_bound() const { return (text_.size() - position_) / 4 * 3 + 3; }

 private:
  std::optional<std::size_t> decode_group();

  std::string_view text_;
  std::size_t position_ = 0;
  std::uint8_t decoded_[3] = {};
  int decoded_count_ = 0;
  int decoded_next_ = 0;
};

}  // namespace vamir::io::detail
