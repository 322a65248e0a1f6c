#include "vamir/openfoam/foam_lists.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>

namespace vamir::inline openfoam {
namespace {

bool binary(const Scanner& s) { return s.file().header.format == FoamFormat::binary; }

/// The unsigned integer of `width` bytes at `p` in the file's byte order.
std::uint64_t raw_word(const char* p, int width, bool big_endian) {
  unsigned char b[8];
  std::memcpy(b, p, std::size_t(width));
  if (big_endian != (std::endian::native == std::endian::big))
    for (int i = 0; i < width / 2; ++i) std::swap(b[i], b[width - 1 - i]);
  if (width == 4) {
    std::uint32_t v;
    std::memcpy(&v, b, 4);
    return v;
  }
  std::uint64_t v;
  std::memcpy(&v, b, 8);
  return v;
}

std::int64_t raw_label(const char* p, const FoamHeader& h) {
  const std::uint64_t v = raw_word(p, h.label_bytes, h.big_endian);
  return h.label_bytes == 4 ? std::int64_t(std::int32_t(std::uint32_t(v))) : std::int64_t(v);
}

double raw_scalar(const char* p, const FoamHeader& h) {
  const std::uint64_t v = raw_word(p, h.scalar_bytes, h.big_endian);
  if (h.scalar_bytes == 4) return double(std::bit_cast<float>(std::uint32_t(v)));
  return std::bit_cast<double>(v);
}

std::int64_t ascii_label(Scanner& s, const std::string& what) {
  const std::string w = s.word("a label of " + what);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || end != w.data() + w.size())
    s.fail("expected a label (an integer) in " + what + ", found '" + w + "'");
  return v;
}

double finite(Scanner& s, double v, const std::string& what) {
  if (!std::isfinite(v)) s.fail(what + " holds a value that is not finite");
  return v;
}

/// How one item type is stored: its binary size, the fewest ascii characters it can take (to
/// refuse counts the rest of the file cannot hold), and its two decoders.
struct LabelItem {
  using Type = std::int64_t;
  static std::size_t bytes(const FoamHeader& h) { return std::size_t(h.label_bytes); }
  static constexpr std::size_t min_chars = 2;  // "0 "
  static Type ascii(Scanner& s, const std::string& what) { return ascii_label(s, what); }
  static Type decode(Scanner&, const char* p, const std::string&, const FoamHeader& h) {
    return raw_label(p, h);
  }
};

struct ScalarItem {
  using Type = double;
  static std::size_t bytes(const FoamHeader& h) { return std::size_t(h.scalar_bytes); }
  static constexpr std::size_t min_chars = 2;
  static Type ascii(Scanner& s, const std::string& what) { return s.number("a value of " + what); }
  static Type decode(Scanner& s, const char* p, const std::string& what, const FoamHeader& h) {
    return finite(s, raw_scalar(p, h), what);
  }
};

struct VectorItem {
  using Type = Vec3;
  static std::size_t bytes(const FoamHeader& h) { return 3 * std::size_t(h.scalar_bytes); }
  static constexpr std::size_t min_chars = 8;  // "(0 0 0) "
  static Type ascii(Scanner& s, const std::string& what) {
    s.expect('(', "a vector of " + what);
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = s.number("a vector component of " + what);
    s.expect(')', "a vector of " + what);
    return v;
  }
  static Type decode(Scanner& s, const char* p, const std::string& what, const FoamHeader& h) {
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = finite(s, raw_scalar(p + a * h.scalar_bytes, h), what);
    return v;
  }
};

template <class Item>
std::vector<typename Item::Type> read_list(Scanner& s, const ListLimits& limits,
                                           const std::string& what) {
  const std::int64_t max_count = limits.max_count;
  using T = typename Item::Type;
  const FoamHeader& h = s.file().header;
  std::vector<T> items;
  if (s.peek() == '(' && !binary(s)) {
    // An ascii list may omit its size; it is then bounded by the file's length.
    s.expect('(', what);
    while (!s.accept(')')) {
      if (s.at_end()) s.fail("the file is truncated inside " + what);
      if (std::int64_t(items.size()) >= max_count)
        s.fail(what + " has more than the " + std::to_string(max_count) + " items vamir reads");
      items.push_back(Item::ascii(s, what));
    }
    return items;
  }
  const std::int64_t n = s.count("the size of " + what, max_count);
  const std::size_t bytes = Item::bytes(h);
  if (s.accept('{')) {
    if (n > limits.max_uniform)
      s.fail(what + " is a uniform list of " + std::to_string(n) + " items; at most " +
             std::to_string(limits.max_uniform) + " are accepted here");
    const T item = binary(s) ? Item::decode(s, s.raw_bytes(bytes, what).data(), what, h)
                             : Item::ascii(s, what);
    s.expect('}', what);
    items.assign(std::size_t(n), item);
    return items;
  }
  s.expect('(', what);
  if (binary(s)) {
    if (std::uint64_t(n) * bytes > s.remaining())
      s.fail("the file is truncated: " + what + " of " + std::to_string(n) + " items needs " +
             std::to_string(std::uint64_t(n) * bytes) + " bytes, " + std::to_string(s.remaining()) +
             " remain");
    const char* data = s.raw_bytes(std::size_t(n) * bytes, what).data();
    items.resize(std::size_t(n));
    for (std::int64_t i = 0; i < n; ++i)
      items[std::size_t(i)] = Item::decode(s, data + i * bytes, what, h);
  } else {
    if (std::uint64_t(n) * Item::min_chars > s.remaining() + Item::min_chars)
      s.fail("the file is truncated: " + what + " of " + std::to_string(n) +
             " items cannot fit in the " + std::to_string(s.remaining()) + " bytes that remain");
    items.reserve(std::size_t(n));
    for (std::int64_t i = 0; i < n; ++i) {
      if (s.peek() == ')' || s.at_end())
        s.fail(what + " ends after " + std::to_string(i) + " of its " + std::to_string(n) +
               " items");
      items.push_back(Item::ascii(s, what));
    }
  }
  if (s.peek() != ')') {
    if (s.at_end()) s.fail("the file is truncated: " + what + " has no closing ')'");
    s.fail(what + " has more than its " + std::to_string(n) + " items (no ')' after them)");
  }
  s.expect(')', what);
  return items;
}

}  // namespace

std::vector<std::int64_t> read_labels(Scanner& s, const ListLimits& limits,
                                      const std::string& what) {
  return read_list<LabelItem>(s, limits, what);
}

std::vector<double> read_scalars(Scanner& s, const ListLimits& limits, const std::string& what) {
  return read_list<ScalarItem>(s, limits, what);
}

std::vector<Vec3> read_vectors(Scanner& s, const ListLimits& limits, const std::string& what) {
  return read_list<VectorItem>(s, limits, what);
}

CompactLists read_label_lists(Scanner& s, std::int64_t max_lists, std::int64_t max_labels,
                              const std::string& what) {
  const std::int64_t n = s.count("the size of " + what, max_lists);
  // Each inner list takes at least "0()" in either format.
  if (std::uint64_t(n) * 3 > s.remaining() + 3)
    s.fail("the file is truncated: " + what + " of " + std::to_string(n) +
           " lists cannot fit in the " + std::to_string(s.remaining()) + " bytes that remain");
  s.expect('(', what);
  CompactLists lists;
  lists.offsets.reserve(std::size_t(n) + 1);
  for (std::int64_t i = 0; i < n; ++i) {
    if (s.peek() == ')' || s.at_end())
      s.fail(what + " ends after " + std::to_string(i) + " of its " + std::to_string(n) + " lists");
    const std::int64_t room = max_labels - std::int64_t(lists.labels.size());
    const std::vector<std::int64_t> inner =
        read_labels(s, {room, 1}, "list " + std::to_string(i) + " of " + what);
    lists.labels.insert(lists.labels.end(), inner.begin(), inner.end());
    lists.offsets.push_back(std::int64_t(lists.labels.size()));
  }
  if (s.peek() != ')') s.fail(what + " has more than its " + std::to_string(n) + " lists");
  s.expect(')', what);
  return lists;
}

}  // namespace vamir::openfoam
