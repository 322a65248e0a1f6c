#include "vamir/openfoam/foam_scanner.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "vamir/error.h"

namespace vamir::inline openfoam {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

/// Characters that end a word (OpenFOAM's punctuation tokens and string quotes).
bool ends_word(char c) {
  return is_blank(c) || c == '"' || c == ';' || c == '(' || c == ')' || c == '{' || c == '}' ||
         c == '[' || c == ']';
}

char closer_of(char open) { return open == '(' ? ')' : open == '{' ? '}' : ']'; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

void Scanner::fail(const std::string& what) const {
  const std::string& text = file_.content;
  const auto line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(pos_), '\n');
  throw InputError(file_.path + ": " + what + " (line " + std::to_string(line) + ")");
}

void Scanner::skip_blanks() {
  const std::string& text = file_.content;
  while (pos_ < text.size()) {
    if (is_blank(text[pos_])) {
      ++pos_;
    } else if (text.compare(pos_, 2, "//") == 0) {
      const std::size_t end = text.find('\n', pos_);
      pos_ = end == std::string::npos ? text.size() : end + 1;
    } else if (text.compare(pos_, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", pos_ + 2);
      if (end == std::string::npos) fail("a /* comment is not closed");
      pos_ = end + 2;
    } else {
      return;
    }
  }
}

bool Scanner::at_end() {
  skip_blanks();
  return pos_ >= file_.content.size();
}

char Scanner::peek() {
  skip_blanks();
  return pos_ < file_.content.size() ? file_.content[pos_] : '\0';
}

bool Scanner::accept(char c) {
  if (peek() != c || c == '\0') return false;
  ++pos_;
  return true;
}

void Scanner::expect(char c, const std::string& what) {
  if (accept(c)) return;
  if (at_end()) fail("the file ends where " + what + " should continue with '" + c + "'");
  fail("expected '" + std::string(1, c) + "' in " + what + ", found '" + file_.content[pos_] + "'");
}

std::string Scanner::word(const std::string& what) {
  skip_blanks();
  const std::string& text = file_.content;
  const std::size_t start = pos_;
  while (pos_ < text.size() && !ends_word(text[pos_])) ++pos_;
  if (pos_ == start) {
    if (pos_ >= text.size()) fail("the file ends where " + what + " should be");
    fail("expected " + what + ", found '" + std::string(1, text[pos_]) + "'");
  }
  return text.substr(start, pos_ - start);
}

std::string Scanner::word_or_string(const std::string& what) {
  if (peek() != '"') return word(what);
  const std::string& text = file_.content;
  const std::size_t end = text.find('"', pos_ + 1);
  if (end == std::string::npos) fail("a quoted string in " + what + " is not closed");
  const std::string s = text.substr(pos_ + 1, end - pos_ - 1);
  pos_ = end + 1;
  return s;
}

std::int64_t Scanner::count(const std::string& what, std::int64_t max) {
  const std::string w = word(what);
  std::int64_t n = -1;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), n);
  if (ec != std::errc() || end != w.data() + w.size() || n < 0)
    fail("expected " + what + " (a non-negative integer), found '" + w + "'");
  if (n > max) fail(what + " is " + w + ", more than the " + std::to_string(max) + " vamir reads");
  return n;
}

double Scanner::number(const std::string& what) {
  const std::string w = word(what);
  double v = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v))
    fail("expected " + what + " (a finite number), found '" + w + "'");
  return v;
}

std::string_view Scanner::raw_bytes(std::size_t n, const std::string& what) {
  if (remaining() < n)
    fail("the file is truncated: " + what + " needs " + std::to_string(n) + " bytes, " +
         std::to_string(remaining()) + " remain");
  const std::string_view bytes(file_.content.data() + pos_, n);
  pos_ += n;
  return bytes;
}

void Scanner::skip_block(const std::string& what) {
  const std::string& text = file_.content;
  std::string closers(1, closer_of(text[pos_]));
  ++pos_;
  while (!closers.empty()) {
    skip_blanks();
    if (pos_ >= text.size()) fail("the file ends inside " + what + " (a bracket is not closed)");
    const char c = text[pos_];
    if (c == '"') {
      word_or_string(what);
      continue;
    }
    if (c == '(' || c == '{' || c == '[') closers.push_back(closer_of(c));
    if (c == ')' || c == '}' || c == ']') {
      if (c != closers.back())
        fail("'" + std::string(1, c) + "' closes a bracket opened as '" + closers.back() + "' in " +
             what);
      closers.pop_back();
    }
    ++pos_;
  }
}

std::string Scanner::value_text(const std::string& what) {
  const std::string& text = file_.content;
  skip_blanks();
  const std::size_t start = pos_;
  while (true) {
    skip_blanks();
    if (pos_ >= text.size()) fail("the file ends before the ';' of " + what);
    const char c = text[pos_];
    if (c == ';') break;
    if (c == '}' || c == ')' || c == ']')
      fail("'" + std::string(1, c) + "' before the ';' of " + what);
    if (c == '(' || c == '{' || c == '[')
      skip_block(what);
    else if (c == '"')
      word_or_string(what);
    else
      ++pos_;
  }
  const std::string value(trimmed(std::string_view(text).substr(start, pos_ - start)));
  ++pos_;
  return value;
}

void Scanner::skip_entry_value(const std::string& keyword) {
  if (peek() == '{')
    skip_block("the entry '" + keyword + "'");
  else
    value_text("the entry '" + keyword + "'");
}

bool Scanner::find_entry(const std::string& keyword) {
  const std::string& text = file_.content;
  while (true) {
    const char c = peek();
    if (c == '\0' || c == '}') return false;
    const std::string key = word_or_string("a keyword");
    if (key == keyword) return true;
    if (key.front() == '#') {
      // A directive (#include "file", #inputMode merge) runs to the end of its line.
      const std::size_t end = text.find('\n', pos_);
      pos_ = end == std::string::npos ? text.size() : end + 1;
      continue;
    }
    skip_entry_value(key);
  }
}

std::map<std::string, std::string> Scanner::flat_dictionary(const std::string& what) {
  std::map<std::string, std::string> entries;
  expect('{', what);
  while (!accept('}')) {
    if (at_end()) fail("the file ends inside " + what + " (no closing '}')");
    const std::string key = word_or_string("a keyword in " + what);
    if (peek() == '{')
      skip_block(what);
    else
      entries[key] = value_text("'" + key + "' in " + what);
  }
  return entries;
}

}  // namespace vamir::openfoam
