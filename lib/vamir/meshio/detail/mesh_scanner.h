#pragma once
// A cursor over the bytes of a mesh file for the readers in polydata_*.cpp (internal to the I/O
// library): whitespace-separated tokens and lines for text, fixed-size values for binary, and
// errors naming the file and the line (text) or the byte offset (binary), in one line.
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vamir/budget.h"

namespace vamir::inline meshio::detail {

class Scanner {
 public:
  /// Where error messages point: at the line (text) or at the byte offset (binary).
  enum class Locate { line, byte };

  /// `budget`: what charge() charges; none for a scanner over text already charged.
  Scanner(std::string_view bytes, const std::string& source, MemoryBudget* budget = nullptr)
      : bytes_(bytes), source_(source), budget_(budget) {}

  const std::string& source() const { return source_; }
  std::string_view bytes() const { return bytes_; }
  std::size_t position() const { return position_; }
  std::size_t remaining() const { return bytes_.size() - position_; }
  bool at_end() const { return position_ >= bytes_.size(); }
  void seek(std::size_t position) {
    position_ = position < bytes_.size() ? position : bytes_.size();
  }
  void locate_by(Locate locate) { locate_ = locate; }

  /// Skips spaces, tabs, carriage returns and line feeds.
  void skip_whitespace();
  /// The next whitespace-separated token; empty at the end of the file.
  std::string_view token();
  /// The rest of the current line without its line break, advancing past the break.
  std::string_view line();
  /// The next line that is not blank, trimmed of surrounding blanks; empty at the end of the file.
  std::string_view content_line();
  /// True when the next non-blank line starts with `keyword` (ASCII case-insensitively);
  /// the position is unchanged.
  bool next_line_starts_with(std::string_view keyword) const;

  /// The next token as an integer / a number. `what` names the value for the error message.
  /// A number that runs into the end of the file is refused: its last digits may be cut off.
  std::int64_t integer(std::string_view what);
  double real(std::string_view what);

  /// `size` raw bytes. \throw InputError when fewer remain.
  std::string_view take(std::size_t size, std::string_view what);
  /// A fixed-size value stored in byte order `order`.
  template <class T>
  T binary(std::endian order, std::string_view what) {
    const std::string_view raw = take(sizeof(T), what);
    unsigned char b[sizeof(T)];
    std::memcpy(b, raw.data(), sizeof(T));
    if (order != std::endian::native)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T value;
    std::memcpy(&value, b, sizeof(T));
    return value;
  }

  /// Checks a declared count before anything is allocated for it: it must lie in [0, limit] and
  /// `count` items of at least `bytes_each` bytes must fit in the rest of the file.
  void require_fits(std::int64_t count, std::int64_t bytes_each, std::int64_t limit,
                    std::string_view what) const;

  /// Charges `count` declared items holding `bytes_each` bytes each to the budget, after
  /// require_fits (a count the file cannot hold is reported as such, not as a memory excess).
  /// \throw InputError "<source>: declaring <count> <what> brings the estimated peak memory to
  /// X, above the limit of Y (--max-memory)".
  void charge(std::int64_t count, std::int64_t bytes_each, std::string_view what) const;
  /// Charges items of formats that declare no counts (OBJ, ASCII STL) as they are read: every
  /// growth_chunk-th item charges the chunk, so the estimate runs at most a chunk behind.
  void charge_growth(std::size_t items, std::int64_t bytes_each, std::string_view what) const;
  static constexpr std::size_t growth_chunk = 1 << 16;

  [[noreturn]] void fail_truncated() const;

  /// \throw InputError "<source>: line <n>: <message>" (or "at byte <n>" in binary parts).
  [[noreturn]] void fail(std::string_view message) const;

 private:
  std::string_view bytes_;
  const std::string& source_;
  MemoryBudget* budget_;
  std::size_t position_ = 0;
  Locate locate_ = Locate::line;
};

/// The blank-separated words of one line.
std::vector<std::string_view> split_words(std::string_view line);

/// `text` cut to a few dozen characters, control characters replaced, in quotes: for messages.
std::string quoted(std::string_view text);

/// All of `text` as a number (a leading '+' allowed); nullopt when it is not one.
std::optional<std::int64_t> parse_integer(std::string_view text);
std::optional<double> parse_real(std::string_view text);

/// ASCII case-insensitive equality, for keywords.
bool same_keyword(std::string_view a, std::string_view b);

/// Names in text headers (VTK legacy, PLY and OBJ comments) as VTK's legacy writer encodes them:
/// bytes outside '!'..'~', '"' and '%' become %XX, so a name is one blank-free token.
std::string encode_name(std::string_view name);
std::string decode_name(std::string_view encoded);

/// Shortest decimal text that reads back to exactly `value` (std::to_chars).
std::string format_real(double value);

}  // namespace vamir::inline meshio::detail
