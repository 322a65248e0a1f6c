#include "vamir/meshio/detail/mesh_scanner.h"

#include <algorithm>
#include <charconv>

#include "vamir/error.h"

namespace vamir::inline meshio::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

void Scanner::skip_whitespace() {
  while (position_ < bytes_.size() && is_space(bytes_[position_])) ++position_;
}

std::string_view Scanner::token() {
  skip_whitespace();
  const std::size_t begin = position_;
  while (position_ < bytes_.size() && !is_space(bytes_[position_])) ++position_;
  return bytes_.substr(begin, position_ - begin);
}

std::string_view Scanner::line() {
  const std::size_t begin = position_;
  const std::size_t end = std::min(bytes_.find('\n', begin), bytes_.size());
  position_ = end < bytes_.size() ? end + 1 : end;
  std::string_view text = bytes_.substr(begin, end - begin);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return text;
}

std::string_view Scanner::content_line() {
  while (!at_end()) {
    const std::string_view text = trimmed(line());
    if (!text.empty()) return text;
  }
  return {};
}

bool Scanner::next_line_starts_with(std::string_view keyword) const {
  std::size_t p = position_;
  while (p < bytes_.size() && is_space(bytes_[p])) ++p;
  return same_keyword(bytes_.substr(p, keyword.size()), keyword) &&
         (p + keyword.size() == bytes_.size() || is_space(bytes_[p + keyword.size()]));
}

std::int64_t Scanner::integer(std::string_view what) {
  const std::string_view text = token();
  if (text.empty()) fail("the file ends where " + std::string(what) + " should be");
  const auto value = parse_integer(text);
  if (!value) fail("expected an integer for " + std::string(what) + ", found " + quoted(text));
  if (at_end()) fail_truncated();
  return *value;
}

double Scanner::real(std::string_view what) {
  const std::string_view text = token();
  if (text.empty()) fail("the file ends where " + std::string(what) + " should be");
  const auto value = parse_real(text);
  if (!value) fail("expected a number for " + std::string(what) + ", found " + quoted(text));
  if (at_end()) fail_truncated();
  return *value;
}

std::string_view Scanner::take(std::size_t size, std::string_view what) {
  if (size > remaining())
    fail("the file ends inside " + std::string(what) + " (" + std::to_string(size) +
         " bytes needed, " + std::to_string(remaining()) + " left)");
  const std::string_view raw = bytes_.substr(position_, size);
  position_ += size;
  return raw;
}

void Scanner::require_fits(std::int64_t count, std::int64_t bytes_each, std::int64_t limit,
                           std::string_view what) const {
  if (count < 0) fail("negative count " + std::to_string(count) + " of " + std::string(what));
  if (count > limit)
    fail(std::to_string(count) + " " + std::string(what) + " exceed the limit of " +
         std::to_string(limit));
  if (bytes_each > 0 && count > std::int64_t(remaining()) / bytes_each)
    fail(std::to_string(count) + " " + std::string(what) + " cannot fit in the " +
         std::to_string(remaining()) + " bytes left in the file");
}

void Scanner::charge(std::int64_t count, std::int64_t bytes_each, std::string_view what) const {
  if (budget_)
    budget_->charge(saturating_product(count, bytes_each), source_,
                    "declaring " + std::to_string(count) + " " + std::string(what));
}

void Scanner::charge_growth(std::size_t items, std::int64_t bytes_each,
                            std::string_view what) const {
  if (budget_ && items % growth_chunk == 0)
    budget_->charge(saturating_product(std::int64_t(growth_chunk), bytes_each), source_,
                    "reading " + std::to_string(items) + " " + std::string(what));
}

void Scanner::fail_truncated() const {
  fail("the file ends in the middle of a line (is it truncated?)");
}

void Scanner::fail(std::string_view message) const {
  std::string where;
  if (locate_ == Locate::line) {
    const auto end = bytes_.begin() + std::ptrdiff_t(std::min(position_, bytes_.size()));
    where = "line " + std::to_string(1 + std::count(bytes_.begin(), end, '\n'));
  } else {
    where = "at byte " + std::to_string(position_);
  }
  throw InputError(source_ + ": " + where + ": " + std::string(message));
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > begin) words.push_back(line.substr(begin, i - begin));
  }
  return words;
}

std::string quoted(std::string_view text) {
  constexpr std::size_t longest = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < longest; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c < 32 || c == 127) ? '?' : char(c);
  }
  if (text.size() > longest) out += "...";
  return out + "'";
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::optional<double> parse_real(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

bool same_keyword(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [&](char x, char y) { return lower(x) == lower(y); });
}

std::string encode_name(std::string_view name) {
  static constexpr char digits[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c < '!' || c > '~' || c == '"' || c == '%') {
      out += '%';
      out += digits[c >> 4];
      out += digits[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

std::string decode_name(std::string_view encoded) {
  std::string out;
  for (std::size_t i = 0; i < encoded.size(); ++i) {
    const bool escape = encoded[i] == '%' && i + 2 < encoded.size();
    const int high = escape ? hex_value(encoded[i + 1]) : -1;
    const int low = escape ? hex_value(encoded[i + 2]) : -1;
    if (high >= 0 && low >= 0) {
      out += char(high * 16 + low);
      i += 2;
    } else {
      out += encoded[i];
    }
  }
  return out;
}

std::string format_real(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace vamir::inline meshio::detail
