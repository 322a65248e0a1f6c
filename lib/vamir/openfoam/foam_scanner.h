#pragma once
// A cursor over an OpenFOAM file's text: blanks and C/C++ comments, words, numbers, punctuation,
// and the entries of dictionaries (`keyword value;` and `keyword { ... }`), as the OpenFOAM
// User Guide ("Input/output file format") describes them. Binary list data is read by
// foam_lists.h through raw_bytes; the scanner never skips over binary data it has not sized.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "vamir/openfoam/foam_file.h"

namespace vamir::inline openfoam {

class Scanner {
 public:
  /// Starts after the file's header. \pre `file` outlives the scanner.
  explicit Scanner(const FoamFile& file) : file_(file), pos_(file.body) {}
  Scanner(const FoamFile& file, std::size_t pos) : file_(file), pos_(pos) {}

  const FoamFile& file() const { return file_; }
  std::size_t position() const { return pos_; }

  /// Skips white space, `// ...` and `/* ... */` comments.
  void skip_blanks();
  /// True when only blanks and comments remain.
  bool at_end();
  /// The next character after blanks (0 at the end), without consuming it.
  char peek();
  /// Consumes `c` after blanks when it is next; returns whether it was.
  bool accept(char c);
  /// Consumes `c` after blanks. \throw InputError naming `what` when something else is next.
  void expect(char c, const std::string& what);

  /// A word: a run of characters other than blanks, quotes and ( ) { } [ ] ;.
  /// \throw InputError naming `what` when no word is next.
  std::string word(const std::string& what);
  /// A word or a "quoted string" (without its quotes).
  std::string word_or_string(const std::string& what);
  /// A non-negative integer word, at most `max`. \throw InputError naming `what` otherwise.
  std::int64_t count(const std::string& what, std::int64_t max);
  /// A finite number word. \throw InputError naming `what` otherwise.
  double number(const std::string& what);

  /// The next `n` bytes exactly as stored (binary list data); advances past them.
  /// \throw InputError naming `what` when fewer remain.
  std::string_view raw_bytes(std::size_t n, const std::string& what);
  /// Bytes left after the cursor.
  std::size_t remaining() const { return file_.content.size() - pos_; }

  /// Moves past the next entry with this keyword at the current dictionary level, leaving the
  /// cursor at its value; returns false (cursor at the level's end) when there is none. Other
  /// entries are skipped by their brackets, so this is only used on text before any binary data.
  bool find_entry(const std::string& keyword);
  /// The text of an entry's value up to its `;` (which is consumed), trimmed.
  std::string value_text(const std::string& what);
  /// Skips a balanced `{ ... }`, `( ... )` or `[ ... ]` block starting at the cursor.
  void skip_block(const std::string& what);
  /// The `keyword value;` entries of a `{ ... }` dictionary at the cursor, as text; nested
  /// dictionaries are skipped.
  std::map<std::string, std::string> flat_dictionary(const std::string& what);

  /// \throw InputError "<path>: <what> (line L)".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  /// Skips to the end of the current entry: past its `;` or its `{ ... }`.
  void skip_entry_value(const std::string& keyword);

  const FoamFile& file_;
  std::size_t pos_ = 0;
};

}  // namespace vamir::openfoam
