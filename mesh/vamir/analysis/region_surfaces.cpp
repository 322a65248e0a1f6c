#include "vamir/analysis/region_surfaces.h"

#include <tbb/parallel_sort.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/meshio/reconstruction_io.h"

namespace vamir::analysis {
namespace {

// OpenMesh's writers store coordinates in single precision (STL holds nothing else); 9 digits
// read a float back exactly.
constexpr int single_precision_digits = 9;

using Triangle = std::array<std::uint32_t, 3>;

// One material's boundary: the faces with the material on one side, oriented so their normal
// points out of the region. A side is an edge of a triangle (side i of face f: vertex i to vertex
// i+1) or, in 2D, an endpoint of a segment (side 0: its start, side 1: its end).
struct Boundary {
  int dimension = 3;
  MaterialId material = 0;
  std::vector<Triangle> faces;  // 2D: the segment v[0] -> v[1]

  int sides_per_face() const { return dimension == 3 ? 3 : 2; }
  std::int64_t side_count() const { return std::int64_t(faces.size()) * sides_per_face(); }
};

std::string material_text(MaterialId m) { return "material " + std::to_string(m); }

Boundary outward_boundary(const Reconstruction& r, MaterialId material) {
  if (material < 0)
    throw UsageError("a region surface needs a material id >= 0, not " + std::to_string(material));
  Boundary b;
  b.dimension = r.dimension;
  b.material = material;
  const int corners = r.dimension == 3 ? 3 : 2;
  for (std::size_t f = 0; f < r.faces.size(); ++f) {
    const Face& face = r.faces[f];
    if (face.front == face.back || (face.front != material && face.back != material)) continue;
    Triangle t = face.vertex;
    for (int i = 0; i < corners; ++i) {
      if (t[i] >= r.points.size()) {
        std::ostringstream msg;
        msg << "face " << f << " names vertex " << t[i] << " of " << r.points.size();
        throw InputError(msg.str());
      }
      for (int j = 0; j < i; ++j) {
        if (t[j] == t[i]) {
          std::ostringstream msg;
          msg << "face " << f << " repeats vertex " << t[i] << "; faces need distinct vertices";
          throw InputError(msg.str());
        }
      }
    }
    // The normal points to the front: a face with the material in front is turned around.
    if (face.front == material) std::swap(t[corners - 2], t[corners - 1]);
    if (corners == 2) t[2] = t[1];
    b.faces.push_back(t);
  }
  return b;
}

std::uint32_t side_start(const Boundary& b, std::int64_t s) {
  const int n = b.sides_per_face();
  return b.faces[s / n][s % n];
}
std::uint32_t side_end(const Boundary& b, std::int64_t s) {
  const int n = b.sides_per_face();
  return n == 3 ? b.faces[s / 3][(s % 3 + 1) % 3] : b.faces[s / 2][s % 2];
}

// What sides are matched on: the undirected edge (3D) or the vertex (2D).
std::uint64_t side_key(const Boundary& b, std::int64_t s) {
  if (b.dimension == 2) return side_start(b, s);
  const std::uint64_t u = side_start(b, s), v = side_end(b, s);
  return std::min(u, v) << 32 | std::max(u, v);
}

// Around an edge from a to b (a the lower vertex id; angles turn right-handed about b - a), a
// face running from b to a has the region on its side of increasing angle; in 2D around a vertex
// (angles counter-clockwise), the segment leaving the vertex does.
bool opens_forward(const Boundary& b, std::int64_t s) {
  if (b.dimension == 2) return s % 2 == 0;
  return side_start(b, s) > side_end(b, s);
}

// The angle about the edge (3D) or vertex (2D) of side s at which its face lies.
double side_angle(const Boundary& b, const std::vector<Vec3>& points, std::int64_t s) {
  if (b.dimension == 2) {
    const std::uint32_t here = side_start(b, s);
    const Triangle& t = b.faces[s / 2];
    const Vec3 r = points[t[0] == here ? t[1] : t[0]] - points[here];
    return std::atan2(r.y, r.x);
  }
  const std::uint32_t u = side_start(b, s), v = side_end(b, s);
  const Vec3 a = points[std::min(u, v)];
  const Vec3 d = points[std::max(u, v)] - a;
  const Vec3 axis = std::abs(d.x) <= std::abs(d.y) && std::abs(d.x) <= std::abs(d.z)
                        ? Vec3{1, 0, 0}
                        : (std::abs(d.y) <= std::abs(d.z) ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const Vec3 e1 = cross(d, axis);
  const Vec3 e2 = cross(d, e1);
  const Vec3 r = points[b.faces[s / 3][(s % 3 + 2) % 3]] - a;
  return std::atan2(dot(r, e2) / norm(d), dot(r, e1));
}

// Which side meets which: per side its partner or -1, and the non-manifold places (edges in 3D,
// vertices in 2D with four or more sides), each as the forward sides of its pairs.
struct Pairing {
  std::vector<std::int64_t> partner;
  std::vector<std::vector<std::int64_t>> junctions;
};

// Pairs the sides around one place where the region touches itself: sorted by angle, each
// forward side bounds a wedge of the region together with the next side, which runs the other
// way. Where an evolved mesh has folded faces past each other about the edge (a sliver overlap
// the metric's volumes do not see), the angles no longer alternate; each forward side then pairs
// with the next unpaired reverse side in angle order, which still closes every wedge. A group
// with unequal numbers of forward and reverse sides is left unpaired (open).
void pair_junction(const Boundary& b, const std::vector<Vec3>& points,
                   std::vector<std::int64_t> sides, Pairing& p) {
  std::vector<std::pair<double, std::int64_t>> around;
  for (std::int64_t s : sides) around.push_back({side_angle(b, points, s), s});
  std::sort(around.begin(), around.end());
  const std::size_t n = around.size();
  std::size_t forward_count = 0;
  for (const auto& [angle, s] : around) forward_count += opens_forward(b, s) ? 1 : 0;
  if (2 * forward_count != n) return;
  std::vector<char> paired(n, 0);
  std::vector<std::int64_t> forward;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t f = around[i].second;
    if (!opens_forward(b, f)) continue;
    std::size_t k = (i + 1) % n;
    while (opens_forward(b, around[k].second) || paired[k]) k = (k + 1) % n;
    paired[k] = 1;
    p.partner[f] = around[k].second;
    p.partner[around[k].second] = f;
    forward.push_back(f);
  }
  p.junctions.push_back(std::move(forward));
}

Pairing pair_sides(const Boundary& b, const std::vector<Vec3>& points) {
  const std::int64_t sides = b.side_count();
  std::vector<std::pair<std::uint64_t, std::int64_t>> keyed(sides);
  for (std::int64_t s = 0; s < sides; ++s) keyed[s] = {side_key(b, s), s};
  tbb::parallel_sort(keyed.begin(), keyed.end());

  Pairing p;
  p.partner.assign(sides, -1);
  for (std::int64_t i = 0; i < sides;) {
    std::int64_t j = i + 1;
    while (j < sides && keyed[j].first == keyed[i].first) ++j;
    const std::int64_t n = j - i;
    if (n == 2) {
      const std::int64_t s = keyed[i].second, t = keyed[i + 1].second;
      if (opens_forward(b, s) != opens_forward(b, t)) {
        p.partner[s] = t;
        p.partner[t] = s;
      }
    } else if (n >= 4 && n % 2 == 0) {
      std::vector<std::int64_t> group;
      for (std::int64_t k = i; k < j; ++k) group.push_back(keyed[k].second);
      pair_junction(b, points, std::move(group), p);
    }
    i = j;
  }
  return p;
}

struct UnionFind {
  std::vector<std::int64_t> parent;
  explicit UnionFind(std::int64_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::int64_t find(std::int64_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::int64_t x, std::int64_t y) {
    x = find(x);
    y = find(y);
    if (x != y) parent[std::max(x, y)] = std::min(x, y);
  }
};

// The signed volume (area in 2D) a face adds relative to `origin`: positive for a closed surface
// oriented outward.
double face_volume(const Boundary& b, const std::vector<Vec3>& points, const Triangle& t,
                   const Vec3& origin) {
  const Vec3 p = points[t[0]] - origin, q = points[t[1]] - origin;
  if (b.dimension == 2) return 0.5 * (p.x * q.y - p.y * q.x);
  return dot(p, cross(q, points[t[2]] - origin)) / 6.0;
}

// The surface's vertices: one per fan of faces around each original vertex, then the sheet
// midpoints.
struct SurfaceVertices {
  std::vector<Vec3> position;
  std::vector<std::uint32_t> corner;                         // per face corner (3 per face)
  std::unordered_map<std::int64_t, std::uint32_t> midpoint;  // per side on a split edge
};

// The corners of faces that meet through paired sides are one vertex: a vertex per fan.
void split_fans(const Boundary& b, const Pairing& p, const std::vector<Vec3>& points,
                SurfaceVertices& v) {
  const std::int64_t corners = std::int64_t(b.faces.size()) * 3;
  UnionFind fans(corners);
  for (std::int64_t s = 0; s < corners; ++s) {
    const std::int64_t t = p.partner[s];
    if (t < s) continue;
    const std::int64_t fs = s / 3 * 3, ft = t / 3 * 3;
    fans.unite(s, ft + (t % 3 + 1) % 3);
    fans.unite(fs + (s % 3 + 1) % 3, t);
  }
  v.corner.resize(corners);
  std::vector<std::int64_t> root_id(corners, -1);
  for (std::int64_t c = 0; c < corners; ++c) {
    const std::int64_t root = fans.find(c);
    if (root_id[root] < 0) {
      root_id[root] = std::int64_t(v.position.size());
      v.position.push_back(points[b.faces[c / 3][c % 3]]);
    }
    v.corner[c] = std::uint32_t(root_id[root]);
  }
}

// A midpoint vertex per sheet on the non-manifold edges whose sheets still share both end
// vertices after the fans are split.
void split_sheets(const Pairing& p, SurfaceVertices& v) {
  const auto end_corner = [](std::int64_t s) { return s / 3 * 3 + (s % 3 + 1) % 3; };
  for (const std::vector<std::int64_t>& pairs : p.junctions) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ends;
    for (std::int64_t s : pairs) ends.push_back({v.corner[s], v.corner[end_corner(s)]});
    std::sort(ends.begin(), ends.end());
    if (std::adjacent_find(ends.begin(), ends.end()) == ends.end()) continue;
    for (std::int64_t s : pairs) {
      const std::uint32_t id = std::uint32_t(v.position.size());
      v.position.push_back(0.5 * (v.position[v.corner[s]] + v.position[v.corner[end_corner(s)]]));
      v.midpoint[s] = id;
      v.midpoint[p.partner[s]] = id;
    }
  }
}

SurfaceVertices surface_vertices(const Boundary& b, const Pairing& p,
                                 const std::vector<Vec3>& points) {
  SurfaceVertices v;
  split_fans(b, p, points, v);
  split_sheets(p, v);
  return v;
}

// Face f with its surface vertex ids, split at the midpoints of those of its sides that have one.
void split_face(std::int64_t f, const SurfaceVertices& v, std::vector<Triangle>& out) {
  const Triangle whole{v.corner[3 * f], v.corner[3 * f + 1], v.corner[3 * f + 2]};
  std::vector<Triangle> pieces{whole};
  for (int i = 0; i < 3; ++i) {
    const auto m = v.midpoint.find(3 * f + i);
    if (m == v.midpoint.end()) continue;
    const std::uint32_t u = whole[i], w = whole[(i + 1) % 3];
    for (Triangle& t : pieces) {
      const int j = t[0] == u ? 0 : (t[1] == u ? 1 : (t[2] == u ? 2 : -1));
      if (j < 0 || t[(j + 1) % 3] != w) continue;
      const std::uint32_t opposite = t[(j + 2) % 3];
      t = {u, m->second, opposite};
      pieces.push_back({m->second, w, opposite});
      break;
    }
  }
  out.insert(out.end(), pieces.begin(), pieces.end());
}

// Faces in breadth-first order over paired sides, so OpenMesh grows each surface as one patch.
std::vector<std::int64_t> breadth_first_faces(const Boundary& b, const Pairing& p) {
  const std::int64_t n = std::int64_t(b.faces.size());
  std::vector<char> seen(n, 0);
  std::vector<std::int64_t> order;
  order.reserve(n);
  std::deque<std::int64_t> queue;
  for (std::int64_t start = 0; start < n; ++start) {
    if (seen[start]) continue;
    seen[start] = 1;
    queue.push_back(start);
    while (!queue.empty()) {
      const std::int64_t f = queue.front();
      queue.pop_front();
      order.push_back(f);
      for (int i = 0; i < 3; ++i) {
        const std::int64_t t = p.partner[3 * f + i];
        if (t >= 0 && !seen[t / 3]) {
          seen[t / 3] = 1;
          queue.push_back(t / 3);
        }
      }
    }
  }
  return order;
}

// OpenMesh writes to its own streams: omlog for every file it writes, omerr for every face
// add_face refuses ("PolyMeshT::add_face: complex edge"). vamir reports such failures with its own
// exception naming the region and the face, and a library's log is not its caller's stderr, so both
// are disabled once for the process (streams shared by every thread: toggling them per call would
// race between the threads building surfaces).
void silence_openmesh() {
  static std::once_flag once;
  std::call_once(once, [] {
    omlog().disable();
    omerr().disable();
  });
}

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

RegionComponents region_components(const Reconstruction& reconstruction, MaterialId material) {
  const Boundary b = outward_boundary(reconstruction, material);
  const Pairing p = pair_sides(b, reconstruction.points);
  const std::int64_t faces = std::int64_t(b.faces.size());
  UnionFind surfaces(faces);
  RegionComponents result;
  for (std::int64_t s = 0; s < b.side_count(); ++s) {
    if (p.partner[s] < 0)
      ++result.open_sides;
    else
      surfaces.unite(s / b.sides_per_face(), p.partner[s] / b.sides_per_face());
  }
  if (faces == 0) return result;
  const Vec3 origin = reconstruction.points[b.faces[0][0]];
  std::vector<double> enclosed(faces, 0.0);
  for (std::int64_t f = 0; f < faces; ++f)
    enclosed[surfaces.find(f)] += face_volume(b, reconstruction.points, b.faces[f], origin);
  for (std::int64_t f = 0; f < faces; ++f) {
    if (surfaces.find(f) != f) continue;
    ++result.surface_components;
    if (enclosed[f] > 0) ++result.solid_components;
    result.volume += enclosed[f];
  }
  return result;
}

SurfaceMesh region_surface(const Reconstruction& reconstruction, MaterialId material) {
  if (reconstruction.dimension != 3)
    throw UsageError("region surfaces are 3D; this reconstruction is " +
                     std::to_string(reconstruction.dimension) + "D");
  const Boundary b = outward_boundary(reconstruction, material);
  const Pairing p = pair_sides(b, reconstruction.points);
  const auto open = std::count(p.partner.begin(), p.partner.end(), -1);
  if (open > 0) {
    std::ostringstream msg;
    msg << "the region of " << material_text(material) << " is not closed: " << open
        << " edges of its boundary have no matching, oppositely oriented face";
    throw InputError(msg.str());
  }

  silence_openmesh();
  const SurfaceVertices v = surface_vertices(b, p, reconstruction.points);
  SurfaceMesh mesh;
  mesh.reserve(v.position.size(), 3 * b.faces.size() / 2, b.faces.size());
  std::vector<SurfaceMesh::VertexHandle> vertex;
  vertex.reserve(v.position.size());
  for (const Vec3& x : v.position) vertex.push_back(mesh.add_vertex({x.x, x.y, x.z}));

  std::vector<Triangle> pieces;
  for (std::int64_t f : breadth_first_faces(b, p)) {
    pieces.clear();
    split_face(f, v, pieces);
    for (const Triangle& t : pieces) {
      if (!mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]).is_valid()) {
        std::ostringstream msg;
        msg << "the region of " << material_text(material)
            << " cannot be made a 2-manifold: its boundary face " << f << " overlaps another face";
        throw InputError(msg.str());
      }
    }
  }
  return mesh;
}

namespace {

TriangleSurface triangle_surface(const SurfaceMesh& mesh) {
  TriangleSurface surface;
  surface.points.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    surface.points.push_back({p[0], p[1], p[2]});
  }
  surface.triangles.reserve(mesh.n_faces());
  for (const auto f : mesh.faces()) {
    std::array<std::int64_t, 3> t{};
    int k = 0;
    for (const auto v : mesh.fv_range(f)) t[k++] = v.idx();
    surface.triangles.push_back(t);
  }
  return surface;
}

}  // namespace

void write_region_surface(const SurfaceMesh& surface, const std::string& path,
                          const SurfaceWriteOptions& options) {
  const std::string ext = lowercase_extension(path);
  if (ext != "ply" && ext != "obj" && ext != "stl")
    throw UsageError(path + ": unknown surface format '" + ext + "'; known: ply, obj, stl");
  if (ext != "stl") {
    // PLY and OBJ in double precision, so the region reads back to the same volumes.
    write_surface(triangle_surface(surface), path,
                  options.encoding == SurfaceEncoding::binary ? Encoding::binary : Encoding::ascii);
    return;
  }
  OpenMesh::IO::Options flags;
  if (options.encoding == SurfaceEncoding::binary) flags += OpenMesh::IO::Options::Binary;
  silence_openmesh();
  write_atomically(path, [&](std::ostream& out) {
    if (!OpenMesh::IO::write_mesh(surface, out, ext, flags, single_precision_digits))
      throw InputError(path + ": writing the " + ext + " surface failed");
  });
}

}  // namespace vamir::analysis
