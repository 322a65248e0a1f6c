#include "vamir/geometry/detail/polyhedral_complex.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <limits>
#include <unordered_map>

namespace vamir::inline geometry::detail {
namespace {

constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

bool lexicographically_less(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

double det(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

bool has_side(const Facet& f, int piece) { return f.back == piece || f.front == piece; }

void replace_side(Facet& f, int from, int to) {
  if (f.back == from) f.back = to;
  if (f.front == from) f.front = to;
}

// Exact coordinates as a hash key (-0 folded into +0, so equal values weld).
struct PointKey {
  std::uint64_t x, y, z;
  friend bool operator==(const PointKey&, const PointKey&) = default;
};

PointKey key_of(const Vec3& p) {
  return {std::bit_cast<std::uint64_t>(p.x + 0.0), std::bit_cast<std::uint64_t>(p.y + 0.0),
          std::bit_cast<std::uint64_t>(p.z + 0.0)};
}

struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const {
    std::uint64_t h = k.x * 0x9e3779b97f4a7c15ULL;
    h ^= (k.y + 0x632be59bd9b4e019ULL + (h << 6) + (h >> 2));
    h ^= (k.z + 0x94d049bb133111ebULL + (h << 6) + (h >> 2));
    return std::size_t(h ^ (h >> 31));
  }
};

// Fan triangles from the first vertex, unless one of them is degenerate (collinear vertices of
// a convex loop): then fan from the loop's vertex centroid, which lies inside.
void triangulate(std::span<const std::uint32_t> ids, MaterialId back, MaterialId front,
                 Reconstruction& r) {
  const std::size_t n = ids.size();
  const Vec3& o = r.points[ids[0]];
  Vec3 normal;
  for (std::size_t k = 1; k + 1 < n; ++k)
    normal += cross(r.points[ids[k]] - o, r.points[ids[k + 1]] - o);
  const double limit = 1e-10 * norm(normal);
  bool degenerate = !(limit > 0);
  for (std::size_t k = 1; k + 1 < n && !degenerate; ++k)
    degenerate = norm(cross(r.points[ids[k]] - o, r.points[ids[k + 1]] - o)) <= limit;
  if (!degenerate) {
    for (std::size_t k = 1; k + 1 < n; ++k)
      r.faces.push_back({{ids[0], ids[k], ids[k + 1]}, front, back});
    return;
  }
  Vec3 centroid;
  for (std::uint32_t id : ids) centroid += r.points[id];
  centroid *= 1.0 / double(n);
  const auto c = std::uint32_t(r.points.size());
  r.points.push_back(centroid);
  for (std::size_t k = 0; k < n; ++k)
    r.faces.push_back({{c, ids[k], ids[(k + 1) % n]}, front, back});
}

}  // namespace

void PolyComplex::clear(int values_per_point_) {
  values_per_point = values_per_point_;
  points.clear();
  values.clear();
  loops.clear();
  facets.clear();
  material.clear();
}

std::uint32_t PolyComplex::add_point(const Vec3& p, const double* v) {
  points.push_back(p);
  if (values_per_point > 0) values.insert(values.end(), v, v + values_per_point);
  return std::uint32_t(points.size() - 1);
}

int PolyComplex::add_piece(MaterialId m) {
  material.push_back(m);
  return int(material.size()) - 1;
}

void PolyComplex::add_facet(std::span<const std::uint32_t> loop, int back, int front,
                            FacetKind kind, MaterialId face_material) {
  Facet f;
  f.back = back;
  f.front = front;
  f.kind = kind;
  f.face_material = face_material;
  set_loop(f, loop);
  facets.push_back(f);
}

void PolyComplex::set_loop(Facet& f, std::span<const std::uint32_t> loop) {
  f.begin = std::uint32_t(loops.size());
  f.size = std::uint32_t(loop.size());
  loops.insert(loops.end(), loop.begin(), loop.end());
}

std::uint32_t PolyComplex::split_point(std::uint32_t a, std::uint32_t b, std::vector<double>& d) {
  const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
  for (const EdgeSplit& s : splits_)
    if (s.a == lo && s.b == hi) return s.point;
  // The canonical order makes the point a function of the edge alone, not of its direction.
  std::uint32_t u = a, v = b;
  if (lexicographically_less(points[v], points[u]) || (points[u] == points[v] && v < u))
    std::swap(u, v);
  const double t = d[u] / (d[u] - d[v]);
  const Vec3 p = points[u] + t * (points[v] - points[u]);
  const int n = values_per_point;
  value_scratch_.resize(std::size_t(n));
  for (int k = 0; k < n; ++k) {
    const double vu = values[std::size_t(u) * n + k], vv = values[std::size_t(v) * n + k];
    value_scratch_[k] = vu + t * (vv - vu);
  }
  const std::uint32_t w = add_point(p, value_scratch_.data());
  d.push_back(0.0);
  splits_.push_back({lo, hi, w});
  return w;
}

void PolyComplex::insert_split_points() {
  const auto find = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    for (const EdgeSplit& s : splits_)
      if (s.a == lo && s.b == hi) return s.point;
    return none;
  };
  for (Facet& f : facets) {
    const std::span<const std::uint32_t> l = loop(f);
    bool touched = false;
    for (std::size_t i = 0; i < l.size() && !touched; ++i)
      touched = find(l[i], l[(i + 1) % l.size()]) != none;
    if (!touched) continue;
    scratch_.clear();
    for (std::size_t i = 0; i < l.size(); ++i) {
      scratch_.push_back(l[i]);
      const std::uint32_t w = find(l[i], l[(i + 1) % l.size()]);
      if (w != none) scratch_.push_back(w);
    }
    set_loop(f, scratch_);
  }
}

std::vector<int> PolyComplex::split(std::vector<double>& d, std::span<const int> pieces,
                                    MaterialId new_material) {
  assert(d.size() == points.size());
  std::vector<char> cut(material.size(), 0);
  for (int p : pieces) cut[p] = 1;
  const auto in_cut = [&](const Facet& f) { return cut[f.back] || (f.front >= 0 && cut[f.front]); };

  splits_.clear();
  for (std::size_t fi = 0; fi < facets.size(); ++fi) {
    if (!in_cut(facets[fi])) continue;
    const Facet f = facets[fi];
    for (std::uint32_t i = 0; i < f.size; ++i) {
      const std::uint32_t a = loops[f.begin + i], b = loops[f.begin + (i + 1) % f.size];
      if ((d[a] < 0 && d[b] > 0) || (d[a] > 0 && d[b] < 0)) split_point(a, b, d);
    }
  }
  if (!splits_.empty()) insert_split_points();

  std::vector<int> parts;
  parts.reserve(pieces.size());
  for (int p : pieces) {
    bool negative = false, positive = false;
    for (const Facet& f : facets) {
      if (!has_side(f, p)) continue;
      for (std::uint32_t v : loop(f)) {
        negative |= d[v] < 0;
        positive |= d[v] > 0;
      }
    }
    if (!negative) {
      parts.push_back(-1);
      continue;
    }
    if (!positive) {
      material[p] = new_material;
      for (Facet& f : facets) {
        if (f.kind != FacetKind::outer || !has_side(f, p)) continue;
        const auto l = loop(f);
        if (std::any_of(l.begin(), l.end(), [&](std::uint32_t v) { return d[v] < 0; }))
          f.face_material = new_material;
      }
      parts.push_back(p);
      continue;
    }
    const int q = add_piece(new_material);
    const std::size_t existing = facets.size();
    for (std::size_t fi = 0; fi < existing; ++fi) {
      if (!has_side(facets[fi], p)) continue;
      bool fneg = false, fpos = false;
      for (std::uint32_t v : loop(facets[fi])) {
        fneg |= d[v] < 0;
        fpos |= d[v] > 0;
      }
      if (!fneg) continue;
      if (!fpos) {
        replace_side(facets[fi], p, q);
        if (facets[fi].kind == FacetKind::outer) facets[fi].face_material = new_material;
        continue;
      }
      scratch_.clear();
      scratch2_.clear();
      for (std::uint32_t v : loop(facets[fi])) {
        if (d[v] <= 0) scratch_.push_back(v);
        if (d[v] >= 0) scratch2_.push_back(v);
      }
      Facet inside = facets[fi];
      set_loop(facets[fi], scratch2_);
      set_loop(inside, scratch_);
      replace_side(inside, p, q);
      if (inside.kind == FacetKind::outer) inside.face_material = new_material;
      facets.push_back(inside);
    }
    close_piece(q, p);
    parts.push_back(q);
  }
  return parts;
}

// Adds to `piece` the facets (towards `other`) made of the boundary edges its facets leave
// unmatched: the piece is then closed whatever the rounding did to the cut.
void PolyComplex::close_piece(int piece, int other) {
  edges_.clear();
  for (const Facet& f : facets) {
    if (!has_side(f, piece)) continue;
    const auto l = loop(f);
    for (std::size_t i = 0; i < l.size(); ++i) {
      std::uint32_t a = l[i], b = l[(i + 1) % l.size()];
      if (f.front == piece) std::swap(a, b);  // outward from the piece
      const auto reverse = std::find(edges_.begin(), edges_.end(), std::pair{b, a});
      if (reverse != edges_.end()) {
        *reverse = edges_.back();
        edges_.pop_back();
      } else {
        edges_.emplace_back(a, b);
      }
    }
  }
  if (edges_.empty()) return;
  // The closing facets run along the unmatched edges reversed.
  for (auto& e : edges_) std::swap(e.first, e.second);
  bool simple = true;
  for (std::size_t i = 0; i < edges_.size() && simple; ++i) {
    int starts = 0, ends = 0;
    for (const auto& e : edges_) {
      starts += e.first == edges_[i].first;
      ends += e.second == edges_[i].first;
    }
    simple = starts == 1 && ends == 1;
  }
  if (!simple) {
    // Not simple loops (possible only where rounding made a facet's signs non-convex): fan the
    // edges from one vertex; the fan's spokes cancel in pairs, so the piece is still closed.
    const std::uint32_t apex = edges_[0].first;
    for (const auto& [a, b] : edges_) {
      if (a == apex || b == apex) continue;
      const std::uint32_t triangle[3] = {apex, a, b};
      add_facet(triangle, piece, other, FacetKind::inner);
    }
    return;
  }
  std::vector<char> used(edges_.size(), 0);
  for (std::size_t start = 0; start < edges_.size(); ++start) {
    if (used[start]) continue;
    scratch_.clear();
    for (std::size_t e = start; !used[e];) {
      used[e] = 1;
      scratch_.push_back(edges_[e].first);
      const std::uint32_t to = edges_[e].second;
      for (std::size_t k = 0; k < edges_.size(); ++k)
        if (edges_[k].first == to) e = k;
    }
    if (scratch_.size() >= 3) add_facet(scratch_, piece, other, FacetKind::inner);
  }
}

double PolyComplex::volume(int piece) const {
  bool found = false;
  Vec3 r;
  double six_v = 0;
  for (const Facet& f : facets) {
    if (!has_side(f, piece)) continue;
    const auto l = loop(f);
    if (!found) {
      r = points[l[0]];
      found = true;
    }
    const double sign = f.back == piece ? 1.0 : -1.0;
    const Vec3 a = points[l[0]] - r;
    for (std::size_t k = 1; k + 1 < l.size(); ++k)
      six_v += sign * det(a, points[l[k]] - r, points[l[k + 1]] - r);
  }
  return six_v / 6;
}

void PolygonSoup::add(std::span<const Vec3> loop, MaterialId back_material,
                      MaterialId front_material) {
  points.insert(points.end(), loop.begin(), loop.end());
  sizes.push_back(std::uint32_t(loop.size()));
  back.push_back(back_material);
  front.push_back(front_material);
}

void add_to_soup(const PolyComplex& complex, const Facet& f, MaterialId back, MaterialId front,
                 int dimension, double z_bottom, PolygonSoup& soup) {
  const auto l = complex.loop(f);
  if (dimension == 3) {
    for (std::uint32_t v : l) soup.points.push_back(complex.points[v]);
    soup.sizes.push_back(std::uint32_t(l.size()));
    soup.back.push_back(back);
    soup.front.push_back(front);
    return;
  }
  // A vertical facet of a slab: its bottom edges, in loop order, are the 2D segments with the
  // facet's front on their normal side.
  for (std::size_t i = 0; i < l.size(); ++i) {
    const Vec3& p = complex.points[l[i]];
    const Vec3& q = complex.points[l[(i + 1) % l.size()]];
    if (p.z == z_bottom && q.z == z_bottom) {
      const Vec3 segment[2] = {p, q};
      soup.add(segment, back, front);
    }
  }
}

Vec3 box_corner(const Box& box, int corner) {
  return {corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
          corner & 4 ? box.hi.z : box.lo.z};
}

void make_box_complex(const Box& box, int dimension, MaterialId material, PolyComplex& complex) {
  complex.clear(0);
  for (int corner = 0; corner < 8; ++corner) complex.add_point(box_corner(box, corner));
  const int piece = complex.add_piece(material);
  for (int direction = 0; direction < 6; ++direction) {
    const std::uint32_t loop[4] = {
        std::uint32_t(box_faces[direction][0]), std::uint32_t(box_faces[direction][1]),
        std::uint32_t(box_faces[direction][2]), std::uint32_t(box_faces[direction][3])};
    const FacetKind kind = dimension == 2 && direction >= 4 ? FacetKind::cap : FacetKind::outer;
    complex.add_facet(loop, piece, -1, kind, material);
  }
}

void add_box_face(const Box& box, int direction, MaterialId back, MaterialId front, int dimension,
                  PolygonSoup& soup) {
  Vec3 loop[4];
  for (int k = 0; k < 4; ++k) loop[k] = box_corner(box, box_faces[direction][k]);
  if (dimension == 3) {
    soup.add(loop, back, front);
    return;
  }
  for (int k = 0; k < 4; ++k) {
    const Vec3& p = loop[k];
    const Vec3& q = loop[(k + 1) % 4];
    if (p.z == box.lo.z && q.z == box.lo.z) {
      const Vec3 segment[2] = {p, q};
      soup.add(segment, back, front);
    }
  }
}

Reconstruction assemble_reconstruction(int dimension, std::span<const PolygonSoup> soups) {
  Reconstruction r;
  r.dimension = dimension;
  std::size_t total = 0;
  for (const PolygonSoup& s : soups) total += s.points.size();
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> index;
  index.reserve(total / 2 + 16);
  std::vector<std::uint32_t> ids;
  for (const PolygonSoup& s : soups) {
    std::size_t at = 0;
    for (std::size_t poly = 0; poly < s.sizes.size(); ++poly) {
      ids.clear();
      for (std::uint32_t k = 0; k < s.sizes[poly]; ++k) {
        Vec3 p = s.points[at + k];
        if (dimension == 2) p.z = 0;
        const auto [it, added] = index.try_emplace(key_of(p), std::uint32_t(r.points.size()));
        if (added) r.points.push_back(p);
        if (ids.empty() || ids.back() != it->second) ids.push_back(it->second);
      }
      at += s.sizes[poly];
      while (ids.size() > 1 && ids.back() == ids.front()) ids.pop_back();
      if (dimension == 2) {
        if (ids.size() == 2)
          r.faces.push_back({{ids[0], ids[1], ids[1]}, s.front[poly], s.back[poly]});
        continue;
      }
      if (ids.size() >= 3) triangulate(ids, s.back[poly], s.front[poly], r);
    }
  }
  return r;
}

}  // namespace vamir::geometry::detail
