#include "vamir/io/detail/xml.h"

#include <charconv>

#include "vamir/error.h"

namespace vamir::inline io::detail {
namespace {

// Deeper nesting than VTK files ever have means a malformed or hostile file.
constexpr int max_depth = 64;

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
bool is_name_char(char c) {
  return !is_space(c) && c != '>' && c != '/' && c != '=' && c != '<' && c != '"' && c != '\'';
}

class Parser {
 public:
  Parser(std::string_view input, const std::string& source, std::string_view stop_at)
      : in_(input), source_(source), stop_at_(stop_at) {}

  XmlElement document() {
    skip_prolog();
    if (!at("<")) fail("expected the root element");
    XmlElement root;
    element(root, 0);
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ": malformed XML at byte " + std::to_string(pos_) + ": " + what);
  }
  bool at(std::string_view s) const { return in_.substr(pos_, s.size()) == s; }
  void skip_space() {
    while (pos_ < in_.size() && is_space(in_[pos_])) ++pos_;
  }
  void skip_past(std::string_view end, const char* what) {
    const std::size_t found = in_.find(end, pos_);
    if (found == std::string_view::npos) fail(std::string("unterminated ") + what);
    pos_ = found + end.size();
  }
  // Declarations, processing instructions and comments before the root.
  void skip_prolog() {
    if (at("\xEF\xBB\xBF")) pos_ += 3;
    for (;;) {
      skip_space();
      if (at("<?"))
        skip_past("?>", "processing instruction");
      else if (at("<!--"))
        skip_past("-->", "comment");
      else if (at("<!"))
        skip_past(">", "declaration");
      else
        return;
    }
  }

  std::string name() {
    const std::size_t begin = pos_;
    while (pos_ < in_.size() && is_name_char(in_[pos_])) ++pos_;
    if (pos_ == begin) fail("expected a name");
    return std::string(in_.substr(begin, pos_ - begin));
  }

  std::string decode_entities(std::string_view raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      // VTK 9.1 writes names without escaping them: a '&' that starts no entity is itself.
      const std::size_t end = raw.find(';', i);
      const std::string_view entity =
          end == std::string_view::npos || end - i > 10 ? "" : raw.substr(i + 1, end - i - 1);
      if (entity == "lt")
        out += '<';
      else if (entity == "gt")
        out += '>';
      else if (entity == "amp")
        out += '&';
      else if (entity == "quot")
        out += '"';
      else if (entity == "apos")
        out += '\'';
      else if (entity.size() > 1 && entity[0] == '#')
        append_code_point(out, entity);
      else {
        out += '&';
        continue;
      }
      i = end;
    }
    return out;
  }

  void append_code_point(std::string& out, std::string_view entity) {
    const bool hex = entity[1] == 'x' || entity[1] == 'X';
    const std::string_view digits = entity.substr(hex ? 2 : 1);
    std::uint32_t cp = 0;
    const auto [end, ec] =
        std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
    if (ec != std::errc() || end != digits.data() + digits.size() || cp == 0 || cp > 0x10FFFF)
      fail("bad character reference &" + std::string(entity) + ";");
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }

  // Reads `<name attr="v" ...>` or `.../>`; returns true when the element is self-closed.
  bool start_tag(XmlElement& e) {
    ++pos_;  // '<'
    e.name = name();
    for (;;) {
      skip_space();
      if (pos_ >= in_.size()) fail("unterminated start tag <" + e.name + ">");
      if (at("/>")) {
        pos_ += 2;
        return true;
      }
      if (at(">")) {
        ++pos_;
        return false;
      }
      std::string key = name();
      skip_space();
      if (!at("=")) fail("expected '=' after attribute " + key);
      ++pos_;
      skip_space();
      if (pos_ >= in_.size() || (in_[pos_] != '"' && in_[pos_] != '\''))
        fail("expected a quoted value for attribute " + key);
      const char quote = in_[pos_++];
      const std::size_t end = in_.find(quote, pos_);
      if (end == std::string_view::npos) fail("unterminated value of attribute " + key);
      e.attributes.emplace_back(std::move(key), decode_entities(in_.substr(pos_, end - pos_)));
      pos_ = end + 1;
    }
  }

  // Returns false when parsing stopped at `stop_at_`.
  bool element(XmlElement& e, int depth) {
    if (depth > max_depth) fail("elements nested deeper than " + std::to_string(max_depth));
    const bool closed = start_tag(e);
    e.content_offset = pos_;
    if (e.name == stop_at_) return false;
    if (closed) return true;
    for (;;) {
      const std::size_t text_begin = pos_;
      while (pos_ < in_.size() && in_[pos_] != '<') ++pos_;
      if (pos_ > text_begin) e.text.push_back(in_.substr(text_begin, pos_ - text_begin));
      if (pos_ >= in_.size()) fail("the file ends inside <" + e.name + ">");
      if (at("<!--")) {
        skip_past("-->", "comment");
      } else if (at("<![CDATA[")) {
        const std::size_t begin = pos_ + 9;
        skip_past("]]>", "CDATA section");
        e.text.push_back(in_.substr(begin, pos_ - 3 - begin));
      } else if (at("<?")) {
        skip_past("?>", "processing instruction");
      } else if (at("</")) {
        pos_ += 2;
        const std::string closing = name();
        if (closing != e.name) fail("</" + closing + "> closes <" + e.name + ">");
        skip_space();
        if (!at(">")) fail("expected '>' after </" + closing);
        ++pos_;
        return true;
      } else {
        e.children.emplace_back();
        if (!element(e.children.back(), depth + 1)) return false;
      }
    }
  }

  std::string_view in_;
  const std::string& source_;
  std::string_view stop_at_;
  std::size_t pos_ = 0;
};

}  // namespace

const std::string* XmlElement::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::children_named(std::string_view child_name) const {
  std::vector<const XmlElement*> found;
  for (const auto& c : children)
    if (c.name == child_name) found.push_back(&c);
  return found;
}

XmlElement parse_xml(std::string_view input, const std::string& source, std::string_view stop_at) {
  return Parser(input, source, stop_at).document();
}

}  // namespace vamir::io::detail
