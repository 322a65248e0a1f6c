#include "vamir/io/detail/vtk_unstructured.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vamir/box_lattice.h"
#include "vamir/error.h"
#include "vamir/limits.h"

namespace vamir::inline io::detail {
namespace {

// VTK cell types (vtkCellType.h).
constexpr int vtk_pixel = 8, vtk_quad = 9, vtk_voxel = 11, vtk_hexahedron = 12;

// Points are one node when closer than this fraction of the smallest cell extent: Float32 points
// (foamToVTK's) carry 7 significant digits and ascii ones as few as 6, while distinct nodes are a
// whole cell apart (the node tolerance of openfoam/lattice.h, for the same reason).
constexpr double node_tolerance = 1e-2;

constexpr const char* supported =
    "; vamir reads unstructured grids whose cells are the boxes of one rectilinear lattice "
    "(hexahedra or voxels in 3D, quads or pixels in 2D)";

[[noreturn]] void reject(const std::string& part, std::int64_t cell, const std::string& what) {
  throw InputError(part + ": cell " + std::to_string(cell) + " " + what + supported);
}

bool is_planar_type(int type) { return type == vtk_pixel || type == vtk_quad; }
bool is_solid_type(int type) { return type == vtk_voxel || type == vtk_hexahedron; }

/// The cell's bounding box, checked to be the cell: its points on the box's distinct corners
/// (in 2D the box of the x-y rectangle, z set to [0, 1]).
Box cell_box(const VtkCells& cells, std::int64_t c, int dimension, const std::string& part) {
  const auto begin = std::size_t(cells.offsets[std::size_t(c)]);
  const auto end = std::size_t(cells.offsets[std::size_t(c) + 1]);
  const std::size_t corners = dimension == 3 ? 8 : 4;
  if (end - begin != corners)
    reject(part, c,
           "has " + std::to_string(end - begin) + " points, not the " + std::to_string(corners) +
               " of its cell type");
  constexpr double inf = std::numeric_limits<double>::infinity();
  Box box{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (std::size_t i = begin; i < end; ++i)
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = std::min(box.lo[a], cells.points[std::size_t(cells.connectivity[i])][a]);
      box.hi[a] = std::max(box.hi[a], cells.points[std::size_t(cells.connectivity[i])][a]);
    }
  double extent = inf;
  for (int a = 0; a < dimension; ++a) extent = std::min(extent, box.hi[a] - box.lo[a]);
  if (!(extent > 0 && std::isfinite(extent))) reject(part, c, "has no extent along one axis");
  const double tol = node_tolerance * extent;
  if (dimension == 2 && !(box.hi.z - box.lo.z <= tol))
    reject(part, c, "is a quad not normal to z; vamir's 2D problems lie in the x-y plane");
  unsigned seen = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3& p = cells.points[std::size_t(cells.connectivity[i])];
    int corner = 0;
    for (int a = 0; a < dimension; ++a) {
      if (std::abs(p[a] - box.hi[a]) <= tol)
        corner |= 1 << a;
      else if (!(std::abs(p[a] - box.lo[a]) <= tol))
        reject(part, c,
               "has point " + std::to_string(cells.connectivity[i]) +
                   " off the corners of its bounding box (the cell is not an "
                   "axis-aligned box)");
    }
    if (seen & (1u << corner)) reject(part, c, "has two points at one corner of its bounding box");
    seen |= 1u << corner;
  }
  if (dimension == 2) box.lo.z = 0, box.hi.z = 1;
  return box;
}

/// 3 for hexahedra and voxels, 2 for quads and pixels; the first cell of another type or
/// dimension is refused.
int dimension_of(const std::vector<VtkCells>& pieces, const std::vector<std::string>& parts) {
  int dimension = 0;
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t c = 0; c < pieces[p].types.size(); ++c) {
      const int type = pieces[p].types[c];
      const int d = is_solid_type(type) ? 3 : is_planar_type(type) ? 2 : 0;
      if (d == 0) reject(parts[p], std::int64_t(c), "has VTK cell type " + std::to_string(type));
      if (dimension != 0 && d != dimension)
        reject(parts[p], std::int64_t(c),
               "is " + std::string(d == 3 ? "a 3D" : "a 2D") + " cell among " +
                   (dimension == 3 ? "3D" : "2D") + " cells");
      dimension = d;
    }
  return dimension;
}

std::vector<std::int64_t> labels(const VtkCellArray& array) {
  std::vector<std::int64_t> out(array.values.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::int64_t(array.values[i]);
  return out;
}

const XmlElement& only_child(const XmlElement& e, std::string_view name, const XmlArrays& x) {
  const auto children = e.children_named(name);
  if (children.size() != 1)
    x.fail("<" + e.name + "> has " + std::to_string(children.size()) + " <" + std::string(name) +
           "> elements, not 1");
  return *children[0];
}

const XmlElement& named_array(const XmlElement& e, std::string_view name, const XmlArrays& x) {
  for (const XmlElement* a : e.children_named("DataArray"))
    if (const std::string* n = a->attribute("Name"); n && *n == name) return *a;
  x.fail("<" + e.name + "> has no DataArray named " + std::string(name));
}

/// One Piece: its cells, and its cell arrays appended to `arrays` (the first piece sets them).
VtkCells read_piece(const XmlElement& piece, const XmlArrays& x, bool first,
                    std::vector<VtkCellArray>& arrays) {
  const std::int64_t points = x.numbers<std::int64_t>(piece, "NumberOfPoints", 1)[0];
  const std::int64_t count = x.numbers<std::int64_t>(piece, "NumberOfCells", 1)[0];
  if (count < 0 || count > max_cells || points < 0 || points > max_dense_values / 3)
    x.fail("the piece declares " + std::to_string(count) + " cells and " + std::to_string(points) +
           " points, beyond what vamir reads");
  VtkCells cells;
  const auto xyz = x.data_array(only_child(only_child(piece, "Points", x), "DataArray", x), points);
  if (!xyz || xyz->components != 3) x.fail("the Points are not a numeric array of 3 components");
  for (std::int64_t p = 0; p < points; ++p)
    cells.points.push_back({xyz->values[3 * p], xyz->values[3 * p + 1], xyz->values[3 * p + 2]});
  const XmlElement& cell_element = only_child(piece, "Cells", x);
  const auto offsets = x.data_array(named_array(cell_element, "offsets", x), count);
  const auto types = x.data_array(named_array(cell_element, "types", x), count);
  if (!offsets || !types) x.fail("the Cells offsets and types are not numeric");
  cells.offsets.push_back(0);
  for (const std::int64_t o : labels(*offsets)) cells.offsets.push_back(o);
  for (const std::int64_t t : labels(*types)) cells.types.push_back(int(t));
  const std::int64_t ids = cells.offsets.back();
  if (ids < 0 || ids > max_dense_values) x.fail("the Cells offsets end at " + std::to_string(ids));
  const auto connectivity = x.data_array(named_array(cell_element, "connectivity", x), ids);
  if (!connectivity) x.fail("the Cells connectivity is not numeric");
  cells.connectivity = labels(*connectivity);

  std::size_t k = 0;
  for (const XmlElement* cell_data : piece.children_named("CellData"))
    for (const XmlElement* element : cell_data->children_named("DataArray")) {
      auto a = x.data_array(*element, count);
      if (!a) continue;
      if (first) {
        arrays.push_back(std::move(*a));
        continue;
      }
      if (k >= arrays.size() || arrays[k].name != a->name || arrays[k].components != a->components)
        x.fail("the pieces have different cell arrays (array '" + a->name + "')");
      arrays[k].values.insert(arrays[k].values.end(), a->values.begin(), a->values.end());
      ++k;
    }
  if (!first && k != arrays.size()) x.fail("the pieces have different cell arrays");
  return cells;
}

}  // namespace

void check_cells(const VtkCells& cells, const std::string& source) {
  const auto n = std::int64_t(cells.types.size());
  if (std::int64_t(cells.offsets.size()) != n + 1 || cells.offsets.front() != 0)
    throw InputError(source + ": the cell offsets do not describe " + std::to_string(n) + " cells");
  for (std::int64_t c = 0; c < n; ++c) {
    const std::int64_t begin = cells.offsets[std::size_t(c)],
                       end = cells.offsets[std::size_t(c) + 1];
    if (end < begin || end > std::int64_t(cells.connectivity.size()))
      throw InputError(source + ": cell " + std::to_string(c) + " has offsets " +
                       std::to_string(begin) + " to " + std::to_string(end) + " outside the " +
                       std::to_string(cells.connectivity.size()) + " point ids");
    for (std::int64_t i = begin; i < end; ++i)
      if (cells.connectivity[std::size_t(i)] < 0 ||
          cells.connectivity[std::size_t(i)] >= std::int64_t(cells.points.size()))
        throw InputError(source + ": cell " + std::to_string(c) + " names point " +
                         std::to_string(cells.connectivity[std::size_t(i)]) + " of " +
                         std::to_string(cells.points.size()));
  }
  if (cells.offsets.back() != std::int64_t(cells.connectivity.size()))
    throw InputError(source + ": the cells use " + std::to_string(cells.offsets.back()) + " of " +
                     std::to_string(cells.connectivity.size()) + " point ids");
}

LatticeCells lattice_cells(const std::vector<VtkCells>& pieces, const std::string& source,
                           const std::vector<std::string>& part_names) {
  LatticeSource names{part_names, supported};
  if (names.part_names.size() != pieces.size()) {
    names.part_names.clear();
    for (std::size_t p = 0; p < pieces.size(); ++p)
      names.part_names.push_back(pieces.size() == 1 ? source
                                                    : source + " piece " + std::to_string(p));
  }
  const int dimension = dimension_of(pieces, names.part_names);
  std::vector<std::vector<Box>> boxes(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t c = 0; c < pieces[p].types.size(); ++c)
      boxes[p].push_back(cell_box(pieces[p], std::int64_t(c), dimension == 0 ? 3 : dimension,
                                  names.part_names[p]));
  BoxLattice lattice = box_lattice(boxes, node_tolerance, names);
  const bool one_thick = dimension == 3 && lattice.nodes[2].size() == 2;
  LatticeCells result;
  result.grid = make_grid(one_thick ? 2 : dimension, std::move(lattice.nodes), source);
  for (const auto& part : lattice.cells)
    result.order.insert(result.order.end(), part.begin(), part.end());
  return result;
}

void to_grid_order(std::vector<VtkCellArray>& arrays, const std::vector<CellIndex>& order) {
  for (VtkCellArray& a : arrays) {
    std::vector<double> values(a.values.size());
    const auto k = std::size_t(a.components);
    for (std::size_t c = 0; c < order.size(); ++c)
      std::copy_n(a.values.begin() + std::ptrdiff_t(c * k), k,
                  values.begin() + std::ptrdiff_t(std::size_t(order[c]) * k));
    a.values = std::move(values);
  }
}

void read_unstructured_pieces(const XmlElement& root, const XmlArrays& x,
                              std::vector<VtkCells>& pieces, std::vector<VtkCellArray>& arrays) {
  const XmlElement& grid = only_child(root, "UnstructuredGrid", x);
  const auto elements = grid.children_named("Piece");
  if (elements.empty()) x.fail("the UnstructuredGrid has no Piece");
  for (const XmlElement* piece : elements) {
    pieces.push_back(read_piece(*piece, x, pieces.empty(), arrays));
    check_cells(pieces.back(), x.source());
  }
}

VtkCellData read_unstructured_xml(const XmlElement& root, const XmlArrays& x) {
  VtkCellData data;
  std::vector<VtkCells> cells;
  read_unstructured_pieces(root, x, cells, data.arrays);
  LatticeCells lattice = lattice_cells(cells, x.source());
  to_grid_order(data.arrays, lattice.order);
  data.grid = std::move(lattice.grid);
  return data;
}

}  // namespace vamir::inline io::detail
