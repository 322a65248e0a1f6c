#include "vamir/io/detail/base64.h"

#include <array>

namespace vamir::inline io::detail {
namespace {

constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<std::int8_t, 256> decoding_table() {
  std::array<std::int8_t, 256> table{};
  for (auto& v : table) v = -1;
  for (int i = 0; i < 64; ++i) table[std::uint8_t(alphabet[i])] = std::int8_t(i);
  return table;
}
constexpr std::array<std::int8_t, 256> sextet = decoding_table();

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

}  // namespace

void Base64Writer::write(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  char group[4];
  for (std::size_t i = 0; i < size; ++i) {
    pending_[pending_count_++] = bytes[i];
    if (pending_count_ < 3) continue;
    group[0] = alphabet[pending_[0] >> 2];
    group[1] = alphabet[((pending_[0] & 3) << 4) | (pending_[1] >> 4)];
    group[2] = alphabet[((pending_[1] & 15) << 2) | (pending_[2] >> 6)];
    group[3] = alphabet[pending_[2] & 63];
    out_.write(group, 4);
    pending_count_ = 0;
  }
}

void Base64Writer::finish() {
  if (pending_count_ == 0) return;
  if (pending_count_ == 1) pending_[1] = 0;
  const char group[4] = {alphabet[pending_[0] >> 2],
                         alphabet[((pending_[0] & 3) << 4) | (pending_[1] >> 4)],
                         pending_count_ == 2 ? alphabet[(pending_[1] & 15) << 2] : '=', '='};
  out_.write(group, 4);
  pending_count_ = 0;
}

std::optional<std::size_t> Base64Reader::decode_group() {
  int values[4];
  int count = 0;
  int padding = 0;
  while (count < 4) {
    while (position_ < text_.size() && is_space(text_[position_])) ++position_;
    if (position_ >= text_.size()) return text_.size();
    const char c = text_[position_];
    if (c == '=') {
      // Padding is allowed only in the last two places of a group, and completes it.
      if (count < 2) return position_;
      ++padding;
      values[count++] = 0;
    } else {
      if (padding > 0 || sextet[std::uint8_t(c)] < 0) return position_;
      values[count++] = sextet[std::uint8_t(c)];
    }
    ++position_;
  }
  const std::uint32_t bits = (std::uint32_t(values[0]) << 18) | (std::uint32_t(values[1]) << 12) |
                             (std::uint32_t(values[2]) << 6) | std::uint32_t(values[3]);
  decoded_[0] = std::uint8_t(bits >> 16);
  decoded_[1] = std::uint8_t(bits >> 8);
  decoded_[2] = std::uint8_t(bits);
  decoded_count_ = 3 - padding;
  decoded_next_ = 0;
  return std::nullopt;
}

std::optional<std::size_t> Base64Reader::read(std::uint8_t* out, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    while (decoded_next_ == decoded_count_)
      if (auto error = decode_group()) return error;
    out[i] = decoded_[decoded_next_++];
  }
  return std::nullopt;
}

}  // namespace vamir::io::detail
