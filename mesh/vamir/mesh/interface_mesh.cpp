#include "vamir/mesh/interface_mesh.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <string>
#include <tuple>
#include <utility>

#include "vamir/error.h"

namespace vamir::mesh {
namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;

// Lists from (list, item) pairs by a counting sort; each list sorted, duplicates dropped.
IndexLists lists_from_pairs(std::size_t count, const std::vector<Pair>& pairs) {
  std::vector<std::uint32_t> start(count + 1, 0);
  for (const auto& p : pairs) ++start[p.first + 1];
  for (std::size_t i = 0; i < count; ++i) start[i + 1] += start[i];
  std::vector<std::uint32_t> items(pairs.size());
  std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
  for (const auto& p : pairs) items[cursor[p.first]++] = p.second;
  IndexLists lists;
  lists.offsets.assign(count + 1, 0);
  lists.items.reserve(items.size());
  for (std::size_t i = 0; i < count; ++i) {
    const auto first = items.begin() + start[i], last = items.begin() + start[i + 1];
    std::sort(first, last);
    lists.items.insert(lists.items.end(), first, std::unique(first, last));
    lists.offsets[i + 1] = std::uint32_t(lists.items.size());
  }
  return lists;
}

// Each vertex's incident faces, ascending, by a counting sort in face order (a vertex named
// twice by one face lists it once).
IndexLists incident_faces(const Reconstruction& mesh) {
  const int n = face_vertex_count(mesh.dimension);
  const auto repeated = [&](const Face& face, int k) {
    for (int j = 0; j < k; ++j)
      if (face.vertex[j] == face.vertex[k]) return true;
    return false;
  };
  IndexLists lists;
  lists.offsets.assign(mesh.points.size() + 1, 0);
  for (const Face& face : mesh.faces)
    for (int k = 0; k < n; ++k)
      if (!repeated(face, k)) ++lists.offsets[face.vertex[k] + 1];
  for (std::size_t v = 0; v < mesh.points.size(); ++v) lists.offsets[v + 1] += lists.offsets[v];
  lists.items.resize(lists.offsets.back());
  std::vector<std::uint32_t> cursor(lists.offsets.begin(), lists.offsets.end() - 1);
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < n; ++k)
      if (!repeated(mesh.faces[f], k)) lists.items[cursor[mesh.faces[f].vertex[k]]++] = f;
  return lists;
}

// Lists whose list v holds the items `gather(v, out)` appends, sorted, duplicates dropped; the
// vertices are processed in parallel (gather runs twice per vertex: to size, then to fill).
template <class Gather>
IndexLists lists_per_vertex(std::size_t count, const Gather& gather) {
  const auto collect = [&](std::uint32_t v, std::vector<std::uint32_t>& out) {
    out.clear();
    gather(v, out);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  tbb::enumerable_thread_specific<std::vector<std::uint32_t>> buffers;
  IndexLists lists;
  lists.offsets.assign(count + 1, 0);
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t v) {
    auto& out = buffers.local();
    collect(std::uint32_t(v), out);
    lists.offsets[v + 1] = std::uint32_t(out.size());
  });
  for (std::size_t v = 0; v < count; ++v) lists.offsets[v + 1] += lists.offsets[v];
  lists.items.resize(lists.offsets.back());
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t v) {
    auto& out = buffers.local();
    collect(std::uint32_t(v), out);
    std::copy(out.begin(), out.end(), lists.items.begin() + lists.offsets[v]);
  });
  return lists;
}

std::pair<MaterialId, MaterialId> material_pair(const Face& f) {
  return {std::min(f.front, f.back), std::max(f.front, f.back)};
}

void check_indices(const Reconstruction& mesh) {
  const int n = face_vertex_count(mesh.dimension);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < n; ++k)
      if (mesh.faces[f].vertex[k] >= mesh.points.size())
        throw UsageError("Face " + std::to_string(f) + " names vertex " +
                         std::to_string(mesh.faces[f].vertex[k]) + " but the mesh has " +
                         std::to_string(mesh.points.size()) + " points.");
}

std::uint8_t held_axes_of(const Vec3& p, const Box& domain, int dimension) {
  std::uint8_t held = dimension == 2 ? 4 : 0;
  for (int a = 0; a < dimension; ++a)
    if (p[a] == domain.lo[a] || p[a] == domain.hi[a]) held |= std::uint8_t(1u << a);
  return held;
}

// An edge (3D) or a vertex (2D) is regular when exactly two faces meet there and both separate
// the same two materials; everything else is part of a junction.
struct Incidence {
  std::uint32_t key_a, key_b;  // the edge's vertices (2D: the vertex twice)
  std::uint32_t face;
  std::uint8_t edge;  // k: the face's edge from vertex k to vertex k + 1
};

std::vector<char> junction_flags_2d(const Reconstruction& mesh, const IndexLists& vertex_faces) {
  std::vector<char> junction(mesh.points.size(), 0);
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const auto faces = vertex_faces[v];
    junction[v] = faces.size() != 2 ||
                  material_pair(mesh.faces[faces[0]]) != material_pair(mesh.faces[faces[1]]);
  }
  return junction;
}

struct Edges3D {
  std::vector<Pair> junction;                        // the junction edges as vertex pairs (a < b)
  std::vector<std::array<std::uint32_t, 3>> across;  // see InterfaceMesh::face_across
};

Edges3D edges_3d(const Reconstruction& mesh) {
  // Sorted by (key_a, key_b, face): a counting sort by key_a keeps the faces ascending, then each
  // vertex's few incidences are sorted by key_b.
  std::vector<std::uint32_t> start(mesh.points.size() + 1, 0);
  for (const Face& face : mesh.faces)
    for (int k = 0; k < 3; ++k) ++start[std::min(face.vertex[k], face.vertex[(k + 1) % 3]) + 1];
  for (std::size_t v = 0; v < mesh.points.size(); ++v) start[v + 1] += start[v];
  std::vector<Incidence> incidences(mesh.faces.size() * 3);
  std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.faces[f].vertex[k], b = mesh.faces[f].vertex[(k + 1) % 3];
      incidences[cursor[std::min(a, b)]++] = {std::min(a, b), std::max(a, b), f, std::uint8_t(k)};
    }
  tbb::parallel_for(std::size_t(0), mesh.points.size(), [&](std::size_t v) {
    std::sort(incidences.begin() + start[v], incidences.begin() + start[v + 1],
              [](const Incidence& x, const Incidence& y) {
                return std::tie(x.key_b, x.face) < std::tie(y.key_b, y.face);
              });
  });
  Edges3D edges;
  edges.across.assign(mesh.faces.size(), {no_face, no_face, no_face});
  for (std::size_t i = 0; i < incidences.size();) {
    std::size_t j = i;
    while (j < incidences.size() && incidences[j].key_a == incidences[i].key_a &&
           incidences[j].key_b == incidences[i].key_b)
      ++j;
    if (j - i == 2) {
      const Incidence &x = incidences[i], &y = incidences[i + 1];
      edges.across[x.face][x.edge] = y.face;
      edges.across[y.face][y.edge] = x.face;
    }
    const bool regular = j - i == 2 && material_pair(mesh.faces[incidences[i].face]) ==
                                           material_pair(mesh.faces[incidences[i + 1].face]);
    if (!regular) edges.junction.emplace_back(incidences[i].key_a, incidences[i].key_b);
    i = j;
  }
  return edges;
}

bool lies_in_one_boundary_plane(const Reconstruction& mesh, std::span<const std::uint32_t> faces,
                                const Box& domain) {
  const int n = face_vertex_count(mesh.dimension);
  for (int a = 0; a < mesh.dimension; ++a)
    for (const double bound : {domain.lo[a], domain.hi[a]}) {
      bool all = true;
      for (const std::uint32_t f : faces)
        for (int k = 0; k < n && all; ++k) all = mesh.points[mesh.faces[f].vertex[k]][a] == bound;
      if (all) return true;
    }
  return false;
}

}  // namespace

InterfaceMesh interface_mesh(const Reconstruction& mesh, const Box& domain) {
  check_indices(mesh);
  const std::size_t count = mesh.points.size();
  const int n = face_vertex_count(mesh.dimension);
  InterfaceMesh result;
  result.dimension = mesh.dimension;

  result.vertex_faces = incident_faces(mesh);
  const IndexLists& vertex_faces = result.vertex_faces;
  result.neighbours =
      lists_per_vertex(count, [&](std::uint32_t v, std::vector<std::uint32_t>& out) {
        for (const std::uint32_t f : vertex_faces[v])
          for (int k = 0; k < n; ++k)
            if (mesh.faces[f].vertex[k] != v) out.push_back(mesh.faces[f].vertex[k]);
      });

  result.held_axes.resize(count);
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t v) {
    result.held_axes[v] = held_axes_of(mesh.points[v], domain, mesh.dimension);
  });

  std::vector<char> junction(count, 0);
  std::vector<Pair> along_junctions;
  if (mesh.dimension == 3) {
    Edges3D edges = edges_3d(mesh);
    for (const auto& [a, b] : edges.junction) {
      junction[a] = junction[b] = 1;
      along_junctions.emplace_back(a, b);
      along_junctions.emplace_back(b, a);
    }
    result.face_across = std::move(edges.across);
  } else {
    junction = junction_flags_2d(mesh, vertex_faces);
  }
  const IndexLists junction_neighbours = lists_from_pairs(count, along_junctions);

  result.role.resize(count);
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t v) {
    if (lies_in_one_boundary_plane(mesh, vertex_faces[v], domain))
      result.role[v] = VertexRole::boundary_patch;
    else
      result.role[v] = junction[v] ? VertexRole::junction : VertexRole::interface;
  });
  result.smoothing = lists_per_vertex(count, [&](std::uint32_t v, std::vector<std::uint32_t>& out) {
    const bool along_curve = mesh.dimension == 3 && junction[v];
    for (const std::uint32_t u : along_curve ? junction_neighbours[v] : result.neighbours[v]) {
      bool on_same_planes = true;
      for (int a = 0; a < mesh.dimension; ++a)
        if (result.held_axes[v] & (1u << a))
          on_same_planes = on_same_planes && mesh.points[u][a] == mesh.points[v][a];
      if (on_same_planes) out.push_back(u);
    }
  });
  return result;
}

void snap_to_domain(Reconstruction& mesh, const Box& domain, double tolerance) {
  for (Vec3& p : mesh.points)
    for (int a = 0; a < mesh.dimension; ++a) {
      if (std::abs(p[a] - domain.lo[a]) <= tolerance) p[a] = domain.lo[a];
      if (std::abs(p[a] - domain.hi[a]) <= tolerance) p[a] = domain.hi[a];
    }
}

bool collapse_keeps_link(const Reconstruction& mesh, std::span<const std::uint32_t> faces_of_v,
                         std::span<const std::uint32_t> around_v,
                         std::span<const std::uint32_t> around_u, std::uint32_t v, std::uint32_t u) {
  const int n = face_vertex_count(mesh.dimension);
  std::vector<std::uint32_t> opposite;
  int shared = 0;
  for (const std::uint32_t f : faces_of_v) {
    const Face& face = mesh.faces[f];
    if (std::find(face.vertex.begin(), face.vertex.begin() + n, u) == face.vertex.begin() + n)
      continue;
    ++shared;
    if (mesh.dimension == 3)
      for (const std::uint32_t w : face.vertex)
        if (w != u && w != v) opposite.push_back(w);
  }
  if (shared != (mesh.dimension == 3 ? 2 : 1)) return false;
  std::sort(opposite.begin(), opposite.end());
  std::vector<std::uint32_t> common;
  std::set_intersection(around_v.begin(), around_v.end(), around_u.begin(), around_u.end(),
                        std::back_inserter(common));
  return common == opposite;
}

void drop_faces(Reconstruction& mesh, const std::vector<char>& removed) {
  constexpr std::uint32_t unused = ~std::uint32_t(0);
  std::vector<Face> faces;
  faces.reserve(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (!removed[f]) faces.push_back(mesh.faces[f]);
  std::vector<std::uint32_t> index(mesh.points.size(), unused);
  for (const Face& f : faces)
    for (const std::uint32_t k : f.vertex) index[k] = 0;
  std::vector<Vec3> points;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (index[v] == 0) index[v] = std::uint32_t(points.size()), points.push_back(mesh.points[v]);
  for (Face& f : faces)
    for (auto& k : f.vertex) k = index[k];
  mesh.points = std::move(points);
  mesh.faces = std::move(faces);
}

}  // namespace vamir::mesh
