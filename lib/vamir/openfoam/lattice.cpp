#include "vamir/openfoam/lattice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <sstream>

#include "vamir/box_lattice.h"
#include "vamir/error.h"

namespace vamir::inline openfoam {
namespace {

constexpr const char* supported =
    "; vamir reads meshes whose cells are the boxes of one rectilinear lattice (blockMesh "
    "hexahedra, uniform or graded, without refinement, holes or skewed blocks)";

[[noreturn]] void reject(const PolyMesh& mesh, std::int64_t cell, const std::string& what) {
  throw InputError(mesh.directory + ": cell " + std::to_string(cell) + " " + what + supported);
}

std::string point_text(const Vec3& p) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << p.x << " " << p.y << " " << p.z << ")";
  return s.str();
}

/// Each cell's faces (CSR): a face belongs to its owner and, when internal, its neighbour.
CompactLists cell_faces(const PolyMesh& mesh) {
  CompactLists cells;
  cells.offsets.assign(std::size_t(mesh.cell_count) + 1, 0);
  for (const std::int64_t c : mesh.owner) ++cells.offsets[std::size_t(c) + 1];
  for (const std::int64_t c : mesh.neighbour) ++cells.offsets[std::size_t(c) + 1];
  for (std::size_t c = 1; c < cells.offsets.size(); ++c) cells.offsets[c] += cells.offsets[c - 1];
  cells.labels.resize(std::size_t(cells.offsets.back()));
  std::vector<std::int64_t> next(cells.offsets.begin(), cells.offsets.end() - 1);
  for (std::size_t f = 0; f < mesh.owner.size(); ++f)
    cells.labels[next[mesh.owner[f]]++] = std::int64_t(f);
  for (std::size_t f = 0; f < mesh.neighbour.size(); ++f)
    cells.labels[next[mesh.neighbour[f]]++] = std::int64_t(f);
  return cells;
}

std::span<const std::int64_t> face_points(const PolyMesh& mesh, std::int64_t f) {
  const auto begin = std::size_t(mesh.faces.offsets[f]);
  return {mesh.faces.labels.data() + begin, std::size_t(mesh.faces.offsets[f + 1]) - begin};
}

/// The cell's bounding box, checked to be the cell itself: 6 faces of 4 points, 8 points at the
/// box's 8 corners, and the faces on the box's 6 sides.
Box hexahedron_box(const PolyMesh& mesh, std::int64_t cell, std::span<const std::int64_t> faces,
                   double relative_tolerance) {
  if (faces.size() != 6)
    reject(mesh, cell, "has " + std::to_string(faces.size()) + " faces, not the 6 of a box");
  std::vector<std::int64_t> points;
  for (const std::int64_t f : faces) {
    const auto corners = face_points(mesh, f);
    if (corners.size() != 4)
      reject(mesh, cell,
             "has a face of " + std::to_string(corners.size()) + " points (face " +
                 std::to_string(f) + "), not 4");
    points.insert(points.end(), corners.begin(), corners.end());
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() != 8)
    reject(mesh, cell, "has " + std::to_string(points.size()) + " points, not the 8 of a box");

  constexpr double inf = std::numeric_limits<double>::infinity();
  Box box{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (const std::int64_t p : points)
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = std::min(box.lo[a], mesh.points[p][a]);
      box.hi[a] = std::max(box.hi[a], mesh.points[p][a]);
    }
  double extent = inf;
  for (int a = 0; a < 3; ++a) extent = std::min(extent, box.hi[a] - box.lo[a]);
  if (!(extent > 0)) reject(mesh, cell, "has no extent along one axis");
  const double tol = relative_tolerance * extent;

  // Corner code of a point: bit a set when it is on the box's upper side along axis a.
  std::array<int, 8> code{};
  unsigned corners_seen = 0;
  for (std::size_t n = 0; n < points.size(); ++n) {
    const Vec3& p = mesh.points[points[n]];
    int k = 0;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(p[a] - box.hi[a]) <= tol)
        k |= 1 << a;
      else if (!(std::abs(p[a] - box.lo[a]) <= tol))
        reject(mesh, cell,
               "has point " + std::to_string(points[n]) + " " + point_text(p) +
                   " off the corners of its bounding box (the cell is not an "
                   "axis-aligned box)");
    }
    if (corners_seen & (1u << k))
      reject(mesh, cell, "has two points at one corner of its bounding box");
    corners_seen |= 1u << k;
    code[n] = k;
  }
  const auto code_of = [&](std::int64_t p) {
    return code[std::size_t(std::lower_bound(points.begin(), points.end(), p) - points.begin())];
  };
  unsigned sides_seen = 0;
  for (const std::int64_t f : faces) {
    int side = -1;
    for (int a = 0; a < 3 && side < 0; ++a)
      for (int upper = 0; upper < 2 && side < 0; ++upper) {
        bool on_side = true;
        for (const std::int64_t p : face_points(mesh, f))
          on_side = on_side && ((code_of(p) >> a) & 1) == upper;
        if (on_side) side = 2 * a + upper;
      }
    if (side < 0 || (sides_seen & (1u << side)))
      reject(mesh, cell, "has face " + std::to_string(f) + " off the sides of its bounding box");
    sides_seen |= 1u << side;
  }
  return box;
}

/// 2 when the mesh has empty patches (normal to z, one cell thick), else 3.
int dimension_of(const std::vector<PolyMesh>& meshes, const Lattice& lattice, double tol) {
  bool empty = false;
  for (const PolyMesh& mesh : meshes)
    for (const Patch& patch : mesh.patches) {
      if (patch.type != "empty") continue;
      empty = empty || patch.size > 0;
      for (std::int64_t f = patch.start; f < patch.start + patch.size; ++f) {
        const auto corners = face_points(mesh, f);
        const double z = mesh.points[corners[0]].z;
        for (const std::int64_t p : corners)
          if (!(std::abs(mesh.points[p].z - z) <= tol))
            throw InputError(mesh.directory + ": patch " + patch.name + " is empty (a 2D case) " +
                             "but its face " + std::to_string(f) + " is not normal to z; " +
                             "vamir's 2D problems lie in the x-y plane");
      }
    }
  if (!empty) return 3;
  if (lattice.nodes[2].size() != 2)
    throw InputError(meshes.front().directory + ": the mesh has empty patches (a 2D case) but " +
                     std::to_string(lattice.nodes[2].size() - 1) + " cells along z, not 1");
  return 2;
}

}  // namespace

Lattice lattice_of(const std::vector<PolyMesh>& meshes, const LatticeOptions& options) {
  if (!(options.node_tolerance > 0 && options.node_tolerance < 0.5))
    throw UsageError("the lattice node tolerance must be in (0, 0.5) of a cell");
  std::vector<std::vector<Box>> boxes(meshes.size());
  LatticeSource source{{}, supported};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const CompactLists faces = cell_faces(meshes[m]);
    boxes[m].reserve(std::size_t(meshes[m].cell_count));
    for (std::int64_t c = 0; c < meshes[m].cell_count; ++c) {
      const auto begin = std::size_t(faces.offsets[c]);
      boxes[m].push_back(hexahedron_box(
          meshes[m], c, {faces.labels.data() + begin, std::size_t(faces.offsets[c + 1]) - begin},
          options.node_tolerance));
    }
    source.part_names.push_back(meshes[m].directory);
  }
  if (meshes.empty()) source.part_names.push_back("the case");
  BoxLattice mapped = box_lattice(boxes, options.node_tolerance, source);
  Lattice lattice;
  lattice.nodes = std::move(mapped.nodes);
  lattice.cells = std::move(mapped.cells);
  lattice.dimension = dimension_of(meshes, lattice, mapped.tolerance);
  return lattice;
}

}  // namespace vamir::openfoam
