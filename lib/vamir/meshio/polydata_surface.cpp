// Surface formats of other tools: OBJ (read and written), OFF and STL (read).
#include <algorithm>
#include <charconv>
#include <map>

#include "vamir/limits.h"
#include "vamir/meshio/detail/mesh_scanner.h"
#include "vamir/meshio/detail/polydata.h"

namespace vamir::inline meshio::detail {
namespace {

// The words of the next line holding data, with `#` comments cut off; empty at the end of the
// file. The last line needs no line break: OBJ and OFF do not require one, and editors and
// exporters often leave it out (the counts of OFF and of vamir's `# vamir counts` catch cuts).
// `comment` receives the text of each whole-line comment passed on the way.
template <class OnComment>
std::vector<std::string_view> data_line(Scanner& s, OnComment&& comment) {
  while (!s.at_end()) {
    std::string_view text = s.line();
    const std::size_t hash = text.find('#');
    if (hash != std::string_view::npos) {
      comment(split_words(text.substr(hash + 1)));
      text = text.substr(0, hash);
    }
    auto words = split_words(text);
    if (words.empty()) continue;
    return words;
  }
  return {};
}

std::vector<std::string_view> data_line(Scanner& s) {
  return data_line(s, [](const std::vector<std::string_view>&) {});
}

double number(const Scanner& s, std::string_view word, std::string_view what) {
  const auto v = parse_real(word);
  if (!v) s.fail("expected a number for " + std::string(what) + ", found " + quoted(word));
  return *v;
}

std::int64_t whole_number(const Scanner& s, std::string_view word, std::string_view what) {
  const auto v = parse_integer(word);
  if (!v) s.fail("expected an integer for " + std::string(what) + ", found " + quoted(word));
  return *v;
}

// OBJ.

// `front_<id>_back_<id>`, the group name vamir writes before faces of those materials.
std::optional<std::pair<std::int64_t, std::int64_t>> material_group(std::string_view name) {
  constexpr std::string_view front = "front_", back = "_back_";
  if (name.substr(0, front.size()) != front) return std::nullopt;
  const std::size_t split = name.find(back, front.size());
  if (split == std::string_view::npos) return std::nullopt;
  const auto f = parse_integer(name.substr(front.size(), split - front.size()));
  const auto b = parse_integer(name.substr(split + back.size()));
  if (!f || !b) return std::nullopt;
  return std::pair{*f, *b};
}

class ObjReader {
 public:
  ObjReader(std::string_view bytes, const std::string& source, MemoryBudget& budget)
      : s_(bytes, source, &budget) {}

  PolyData read() {
    const auto on_comment = [this](const std::vector<std::string_view>& words) {
      read_comment(words);
    };
    for (auto words = data_line(s_, on_comment); !words.empty();
         words = data_line(s_, on_comment)) {
      const std::string_view key = words[0];
      if (key == "v") {
        if (words.size() < 4) s_.fail("a vertex needs x, y and z");
        if (std::int64_t(data_.points.size()) >= max_mesh_points) s_.fail("too many vertices");
        data_.points.push_back(
            {number(s_, words[1], "x"), number(s_, words[2], "y"), number(s_, words[3], "z")});
        s_.charge_growth(data_.points.size(), mesh_bytes_per_point, "vertices");
      } else if (key == "f" || key == "l") {
        add_cell(words, key == "f" ? data_.polys : data_.lines,
                 key == "f" ? poly_groups_ : line_groups_);
      } else if (key == "g") {
        group_ = words.size() == 2 ? material_group(words[1]) : std::nullopt;
      }
    }
    check_counts();
    attach_materials();
    if (!names_.empty()) {
      std::vector<std::string> list;
      for (const auto& [id, name] : names_) {
        if (id != std::int64_t(list.size()))
          s_.fail("material names must be numbered 0, 1, 2, ...");
        list.push_back(name);
      }
      data_.material_names = std::move(list);
    }
    return std::move(data_);
  }

 private:
  void read_comment(const std::vector<std::string_view>& words) {
    if (words.size() < 2 || words[0] != "vamir") return;
    if (words[1] == "counts" && words.size() == 4) {
      counts_ = {whole_number(s_, words[2], "the point count"),
                 whole_number(s_, words[3], "the face count")};
    } else if (words[1] == "dimension" && words.size() == 3) {
      data_.dimension = whole_number(s_, words[2], "the dimension");
    } else if (words[1] == "material" && words.size() == 4) {
      const std::int64_t id = whole_number(s_, words[2], "a material id");
      if (id < 0 || id >= max_materials || names_.count(id))
        s_.fail("malformed or repeated material comment");
      names_[id] = decode_name(words[3]);
    }
  }

  void add_cell(const std::vector<std::string_view>& words, Cells& cells,
                std::vector<std::optional<std::pair<std::int64_t, std::int64_t>>>& groups) {
    if (data_.cell_count() >= max_mesh_faces) s_.fail("too many faces");
    vertices_.clear();
    for (std::size_t i = 1; i < words.size(); ++i) {
      const std::string_view ref = words[i].substr(0, words[i].find('/'));
      const std::int64_t v = whole_number(s_, ref, "a vertex index");
      // OBJ counts from 1; negative indices count back from the latest vertex.
      const std::int64_t index = v > 0 ? v - 1 : std::int64_t(data_.points.size()) + v;
      if (v == 0 || index < 0 || index > max_mesh_indices)
        s_.fail("vertex index " + quoted(ref) + " out of range");
      vertices_.push_back(index);
    }
    cells.add(vertices_);
    groups.push_back(group_);
    s_.charge_growth(std::size_t(data_.cell_count()), mesh_bytes_per_cell + sizeof(group_),
                     "faces");
    for (std::size_t k = 0; k < vertices_.size(); ++k)
      s_.charge_growth(++references_, mesh_bytes_per_index, "vertex references");
  }

  void check_counts() {
    if (!counts_) return;
    const std::int64_t faces = data_.cell_count();
    if (counts_->first != std::int64_t(data_.points.size()) || counts_->second != faces)
      s_.fail("the file declares " + std::to_string(counts_->first) + " points and " +
              std::to_string(counts_->second) + " faces but holds " +
              std::to_string(data_.points.size()) + " and " + std::to_string(faces) +
              " (is it truncated?)");
  }

  // Cell arrays follow VTK's order: lines, then polygons.
  void attach_materials() {
    std::vector<double> front, back;
    for (const auto* groups : {&line_groups_, &poly_groups_})
      for (const auto& g : *groups) {
        if (!g) return;
        front.push_back(double(g->first));
        back.push_back(double(g->second));
      }
    if (front.empty() && !counts_) return;
    data_.cell_arrays.push_back({"front_material", 1, ValueType::int32, std::move(front)});
    data_.cell_arrays.push_back({"back_material", 1, ValueType::int32, std::move(back)});
  }

  Scanner s_;
  PolyData data_;
  std::optional<std::pair<std::int64_t, std::int64_t>> group_;
  std::vector<std::optional<std::pair<std::int64_t, std::int64_t>>> line_groups_, poly_groups_;
  std::optional<std::pair<std::int64_t, std::int64_t>> counts_;
  std::map<std::int64_t, std::string> names_;
  std::vector<std::int64_t> vertices_;
  std::size_t references_ = 0;
};

// Faces grouped by their materials; a plain surface (no material arrays) has no groups.
void write_obj_cells(std::ostream& out, const Cells& cells, char key, const Array* front,
                     const Array* back, std::int64_t first) {
  std::optional<std::pair<double, double>> group;
  for (std::int64_t c = 0; c < cells.count(); ++c) {
    if (front && back) {
      const std::pair<double, double> materials{front->values[std::size_t(first + c)],
                                                back->values[std::size_t(first + c)]};
      if (group != materials) {
        out << "g front_" << std::int64_t(materials.first) << "_back_"
            << std::int64_t(materials.second) << "\n";
        group = materials;
      }
    }
    out << key;
    for (const std::int64_t v : cells.cell(c)) out << ' ' << v + 1;
    out << '\n';
  }
}

// OFF.

class OffReader {
 public:
  OffReader(std::string_view bytes, const std::string& source, MemoryBudget& budget)
      : s_(bytes, source, &budget) {}

  PolyData read() {
    auto words = data_line(s_);
    if (words.empty()) s_.fail("empty file");
    const std::string_view key = words[0];
    if (key.size() < 3 || key.substr(key.size() - 3) != "OFF")
      s_.fail("not an OFF file (no OFF keyword)");
    const std::string_view prefix = key.substr(0, key.size() - 3);
    if (prefix.find('n') != std::string_view::npos)
      s_.fail("nOFF (any dimension) files are not supported");
    const bool homogeneous = prefix.find('4') != std::string_view::npos;
    if (words.size() > 1 && words[1] == "BINARY") s_.fail("binary OFF files are not supported");
    if (words.size() == 1)
      words = data_line(s_);
    else
      words.erase(words.begin());
    if (words.size() < 2) s_.fail("expected the vertex and face counts");
    const std::int64_t vertices = whole_number(s_, words[0], "the vertex count");
    const std::int64_t faces = whole_number(s_, words[1], "the face count");
    s_.require_fits(vertices, 6, max_mesh_points, "vertices");
    s_.require_fits(faces, 2, max_mesh_faces, "faces");
    s_.charge(vertices, mesh_bytes_per_point, "vertices");
    s_.charge(faces, mesh_bytes_per_cell + 3 * mesh_bytes_per_index, "faces");
    data_.points.reserve(std::size_t(vertices));
    for (std::int64_t i = 0; i < vertices; ++i) read_vertex(homogeneous);
    std::vector<std::int64_t> cell;
    std::size_t extra_references = 0;
    for (std::int64_t f = 0; f < faces; ++f) {
      words = data_line(s_);
      if (words.empty())
        s_.fail("the file ends after " + std::to_string(f) + " of " + std::to_string(faces) +
                " faces");
      const std::int64_t n = whole_number(s_, words[0], "a face's vertex count");
      if (n < 0 || n + 1 > std::int64_t(words.size()))
        s_.fail("a face lists fewer vertices than it declares");
      cell.clear();
      for (std::int64_t k = 1; k <= n; ++k) {
        const std::int64_t v = whole_number(s_, words[std::size_t(k)], "a vertex index");
        if (v < 0 || v > max_mesh_indices)
          s_.fail("vertex index " + std::to_string(v) + " out of range");
        cell.push_back(v);
        // The faces were charged three references each; longer polygons are charged as read.
        if (k > 3)
          s_.charge_growth(++extra_references, mesh_bytes_per_index,
                           "polygon vertex references beyond three");
      }
      data_.polys.add(cell);
    }
    return std::move(data_);
  }

 private:
  void read_vertex(bool homogeneous) {
    const auto words = data_line(s_);
    if (words.empty()) s_.fail("the file ends inside the vertex list");
    if (words.size() < (homogeneous ? 4u : 3u)) s_.fail("a vertex needs x, y and z");
    Vec3 p{number(s_, words[0], "x"), number(s_, words[1], "y"), number(s_, words[2], "z")};
    if (homogeneous) p *= 1 / number(s_, words[3], "w");
    data_.points.push_back(p);
  }

  Scanner s_;
  PolyData data_;
};

// STL.

constexpr std::size_t stl_header = 84;
constexpr std::size_t stl_triangle = 50;

bool looks_binary(std::string_view bytes) {
  if (bytes.size() < stl_header) return false;
  std::uint64_t count = 0;
  for (int b = 3; b >= 0; --b)
    count = count << 8 | static_cast<unsigned char>(bytes[80 + std::size_t(b)]);
  if (stl_header + count * stl_triangle == bytes.size()) return true;
  // Binary headers may also begin with "solid"; text files hold no NUL bytes.
  return bytes.substr(0, 1024).find('\0') != std::string_view::npos;
}

PolyData read_binary_stl(Scanner& s) {
  s.locate_by(Scanner::Locate::byte);
  PolyData data;
  s.take(80, "the header");
  const std::uint32_t count = s.binary<std::uint32_t>(std::endian::little, "the triangle count");
  if (stl_header + std::uint64_t(count) * stl_triangle != s.bytes().size())
    s.fail("binary STL declares " + std::to_string(count) + " triangles (" +
           std::to_string(stl_header + std::uint64_t(count) * stl_triangle) +
           " bytes) but the file has " + std::to_string(s.bytes().size()) + " bytes");
  s.require_fits(count, stl_triangle, max_mesh_faces, "triangles");
  s.charge(count, 3 * mesh_bytes_per_point + mesh_bytes_per_cell + 3 * mesh_bytes_per_index,
           "triangles");
  data.points.reserve(3 * std::size_t(count));
  for (std::uint32_t t = 0; t < count; ++t) {
    s.take(12, "a normal");
    for (int k = 0; k < 3; ++k) {
      Vec3 p;
      for (int axis = 0; axis < 3; ++axis)
        p[axis] = s.binary<float>(std::endian::little, "a vertex");
      data.points.push_back(p);
    }
    s.take(2, "an attribute");
    const std::int64_t first = 3 * std::int64_t(t);
    data.polys.add(std::vector<std::int64_t>{first, first + 1, first + 2});
  }
  return data;
}

void expect_word(Scanner& s, std::string_view word) {
  const std::string_view t = s.token();
  if (t.empty()) s.fail("the file ends where '" + std::string(word) + "' should be");
  if (!same_keyword(t, word)) s.fail("expected '" + std::string(word) + "', found " + quoted(t));
}

PolyData read_ascii_stl(Scanner& s) {
  PolyData data;
  expect_word(s, "solid");
  s.line();
  std::vector<std::int64_t> cell;
  while (true) {
    const std::string_view t = s.token();
    if (t.empty()) s.fail("the file ends before 'endsolid' (is it truncated?)");
    if (same_keyword(t, "endsolid")) {
      s.line();
      s.skip_whitespace();
      if (s.at_end()) break;
      expect_word(s, "solid");
      s.line();
      continue;
    }
    if (!same_keyword(t, "facet")) s.fail("expected 'facet' or 'endsolid', found " + quoted(t));
    expect_word(s, "normal");
    for (int i = 0; i < 3; ++i) s.real("the facet normal");
    expect_word(s, "outer");
    expect_word(s, "loop");
    cell.clear();
    std::string_view word = s.token();
    while (same_keyword(word, "vertex")) {
      if (std::int64_t(data.points.size()) >= 3 * max_mesh_faces) s.fail("too many vertices");
      cell.push_back(std::int64_t(data.points.size()));
      data.points.push_back({s.real("x"), s.real("y"), s.real("z")});
      s.charge_growth(data.points.size(), mesh_bytes_per_point + mesh_bytes_per_index, "vertices");
      word = s.token();
    }
    if (!same_keyword(word, "endloop"))
      s.fail("expected 'vertex' or 'endloop', found " + quoted(word));
    expect_word(s, "endfacet");
    data.polys.add(cell);
    s.charge_growth(std::size_t(data.polys.count()), mesh_bytes_per_cell, "facets");
  }
  return data;
}

}  // namespace

PolyData read_obj(std::string_view bytes, const std::string& source, MemoryBudget& budget) {
  return ObjReader(bytes, source, budget).read();
}

void write_obj(const PolyData& data, std::ostream& out) {
  const Array* front = data.cell_array("front_material");
  const Array* back = data.cell_array("back_material");
  out << "# vamir counts " << data.points.size() << " " << data.cell_count() << "\n";
  if (data.dimension) out << "# vamir dimension " << *data.dimension << "\n";
  if (data.material_names)
    for (std::size_t i = 0; i < data.material_names->size(); ++i)
      out << "# vamir material " << i << " " << encode_name((*data.material_names)[i]) << "\n";
  for (const Vec3& p : data.points)
    out << "v " << format_real(p.x) << ' ' << format_real(p.y) << ' ' << format_real(p.z) << '\n';
  write_obj_cells(out, data.lines, 'l', front, back, data.verts.count());
  write_obj_cells(out, data.polys, 'f', front, back, data.verts.count() + data.lines.count());
}

PolyData read_off(std::string_view bytes, const std::string& source, MemoryBudget& budget) {
  return OffReader(bytes, source, budget).read();
}

PolyData read_stl(std::string_view bytes, const std::string& source, MemoryBudget& budget) {
  Scanner s(bytes, source, &budget);
  if (looks_binary(bytes)) return read_binary_stl(s);
  s.skip_whitespace();
  if (!same_keyword(bytes.substr(s.position(), 5), "solid"))
    s.fail("not an STL file (neither 'solid' text nor a binary STL of matching size)");
  s.seek(0);
  return read_ascii_stl(s);
}

}  // namespace vamir::inline meshio::detail
