#include "vamir/io/detail/vtk_parallel.h"

#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

#include "vamir/box_lattice.h"
#include "vamir/error.h"
#include "vamir/io/detail/vtk_unstructured.h"
#include "vamir/io/detail/vtk_xml.h"
#include "vamir/io/detail/xml_arrays.h"
#include "vamir/limits.h"
#include "vamir/regular_file.h"

namespace vamir::inline io::detail {
namespace {

// Structured pieces share their boundary nodes exactly (each computed from the same origin and
// spacing, or written from the same coordinate arrays): only round-off is merged.
constexpr double structured_node_tolerance = 1e-6;

constexpr const char* structured_supported =
    "; vamir reads parallel indexes whose pieces tile one grid without ghost cells";

[[noreturn]] void fail(const std::string& index, const std::string& what) {
  throw InputError(index + ": " + what + " (VTK parallel XML index)");
}

struct PieceFile {
  std::string path;   ///< as the messages name it: the index's folder joined with Source
  std::string bytes;  ///< the file's content
};

// The files the index's <Piece Source=...> elements name, read.
std::vector<PieceFile> piece_files(const XmlElement& dataset, const std::string& index) {
  const auto pieces = dataset.children_named("Piece");
  if (pieces.empty()) fail(index, "the <" + dataset.name + "> names no Piece");
  const std::filesystem::path folder = std::filesystem::path(index).parent_path();
  std::vector<PieceFile> files;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const std::string* source = pieces[p]->attribute("Source");
    if (!source || source->empty()) fail(index, "Piece " + std::to_string(p) + " has no Source");
    PieceFile f;
    f.path = (folder / *source).lexically_normal().string();
    try {
      f.bytes = read_regular_file(f.path);
    } catch (const InputError& e) {
      throw InputError(index + ": piece " + e.what());
    }
    files.push_back(std::move(f));
  }
  return files;
}

// Runs a piece's reader; its InputError (naming the piece's file) is prefixed by the index.
template <class Read>
auto in_piece(const std::string& index, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const InputError& e) {
    throw InputError(index + ": piece " + e.what());
  }
}

// Appends `piece`'s arrays to `arrays` (the first piece sets them), checking they match.
void check_same_arrays(const std::vector<VtkCellArray>& first,
                       const std::vector<VtkCellArray>& piece, const std::string& index,
                       const std::string& piece_path) {
  bool same = first.size() == piece.size();
  for (std::size_t k = 0; same && k < first.size(); ++k)
    same = first[k].name == piece[k].name && first[k].components == piece[k].components;
  if (!same) fail(index, "piece " + piece_path + " has other cell arrays than the first piece");
}

std::vector<Box> cell_boxes(const Grid& grid) {
  std::vector<Box> boxes;
  boxes.reserve(std::size_t(grid.cell_count()));
  for (CellIndex c = 0; c < grid.cell_count(); ++c) {
    const CellCoord k = grid.coord(c);
    Box b;
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = grid.nodes[a][std::size_t(k[a])];
      b.hi[a] = grid.nodes[a][std::size_t(k[a]) + 1];
    }
    boxes.push_back(b);
  }
  return boxes;
}

// The cell counts of the index's WholeExtent ("x0 x1 y0 y1 z0 z1", point indices).
CellCoord whole_extent_cells(const XmlElement& dataset, const std::string& index,
                             MemoryBudget& budget) {
  const std::string* text = dataset.attribute("WholeExtent");
  if (!text) fail(index, "the <" + dataset.name + "> has no WholeExtent");
  XmlArrays x(std::string_view(), index, budget);
  const auto e = x.numbers<std::int64_t>(dataset, "WholeExtent", 6);
  CellCoord cells{};
  for (int a = 0; a < 3; ++a) {
    if (e[2 * a + 1] < e[2 * a] || e[2 * a + 1] - e[2 * a] > max_cells_per_axis)
      fail(index, "the WholeExtent has an empty or absurd range along " + std::string(1, "xyz"[a]));
    cells[a] = int(std::max<std::int64_t>(e[2 * a + 1] - e[2 * a], a == 2 ? 1 : 0));
  }
  return cells;
}

VtkCellData read_structured(const XmlElement& dataset, const std::string& serial_type,
                            const std::string& index, MemoryBudget& budget) {
  const std::vector<PieceFile> files = piece_files(dataset, index);
  std::vector<VtkCellData> pieces;
  std::int64_t total = 0;
  for (const PieceFile& f : files) {
    pieces.push_back(in_piece(
        index, [&] { return read_vtk_xml_of_type(f.bytes, f.path, serial_type, budget); }));
    total += pieces.back().grid.cell_count();
    if (total > max_cells)
      fail(index, "the pieces hold more than " + std::to_string(max_cells) + " cells");
    if (pieces.back().grid.dimension != pieces.front().grid.dimension)
      fail(index, "piece " + f.path + " is " + std::to_string(pieces.back().grid.dimension) +
                      "D and the first piece " + std::to_string(pieces.front().grid.dimension) +
                      "D");
    check_same_arrays(pieces.front().arrays, pieces.back().arrays, index, f.path);
  }
  LatticeSource names{{}, structured_supported};
  std::vector<std::vector<Box>> boxes;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    names.part_names.push_back(index + ": piece " + files[p].path);
    boxes.push_back(cell_boxes(pieces[p].grid));
  }
  BoxLattice lattice = box_lattice(boxes, structured_node_tolerance, names);
  VtkCellData data;
  data.grid = make_grid(pieces.front().grid.dimension, std::move(lattice.nodes), index);
  const CellCoord declared = whole_extent_cells(dataset, index, budget);
  if (data.grid.cells() != declared)
    fail(index, "the pieces tile " + std::to_string(data.grid.cells()[0]) + " x " +
                    std::to_string(data.grid.cells()[1]) + " x " +
                    std::to_string(data.grid.cells()[2]) + " cells and the WholeExtent declares " +
                    std::to_string(declared[0]) + " x " + std::to_string(declared[1]) + " x " +
                    std::to_string(declared[2]));
  const auto cells = std::size_t(data.grid.cell_count());
  for (const VtkCellArray& a : pieces.front().arrays) {
    VtkCellArray whole = a;
    whole.values.assign(cells * std::size_t(a.components), 0.0);
    data.arrays.push_back(std::move(whole));
  }
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t k = 0; k < data.arrays.size(); ++k) {
      const auto n = std::size_t(data.arrays[k].components);
      const std::vector<double>& from = pieces[p].arrays[k].values;
      for (std::size_t c = 0; c < lattice.cells[p].size(); ++c)
        std::copy_n(
            from.begin() + std::ptrdiff_t(c * n), n,
            data.arrays[k].values.begin() + std::ptrdiff_t(std::size_t(lattice.cells[p][c]) * n));
    }
  return data;
}

VtkCellData read_unstructured(const XmlElement& dataset, const std::string& index,
                              MemoryBudget& budget) {
  const std::vector<PieceFile> files = piece_files(dataset, index);
  std::vector<VtkCells> cells;
  std::vector<std::string> names;
  VtkCellData data;
  for (const PieceFile& f : files) {
    in_piece(index, [&] {
      const XmlElement root = parse_xml(f.bytes, f.path);
      XmlArrays x(f.bytes, f.path, budget);
      if (root.name != "VTKFile") x.fail("the root element is <" + root.name + ">, not <VTKFile>");
      if (const std::string type = x.attribute(root, "type"); type != "UnstructuredGrid")
        x.fail("the file holds " + type + " where its index names a piece of UnstructuredGrid");
      x.read_settings(root);
      std::vector<VtkCells> own;
      std::vector<VtkCellArray> arrays;
      read_unstructured_pieces(root, x, own, arrays);
      if (cells.empty()) {
        data.arrays = std::move(arrays);
      } else {
        check_same_arrays(data.arrays, arrays, index, f.path);
        for (std::size_t k = 0; k < arrays.size(); ++k)
          data.arrays[k].values.insert(data.arrays[k].values.end(), arrays[k].values.begin(),
                                       arrays[k].values.end());
      }
      for (std::size_t p = 0; p < own.size(); ++p) {
        names.push_back(index + ": piece " + f.path +
                        (own.size() > 1 ? " piece " + std::to_string(p) : ""));
        cells.push_back(std::move(own[p]));
      }
    });
  }
  LatticeCells lattice = lattice_cells(cells, index, names);
  to_grid_order(data.arrays, lattice.order);
  data.grid = std::move(lattice.grid);
  return data;
}

}  // namespace

bool is_parallel_type(std::string_view type) {
  return type == "PImageData" || type == "PRectilinearGrid" || type == "PUnstructuredGrid";
}

VtkCellData read_vtk_parallel(const XmlElement& root, const std::string& index,
                              MemoryBudget& budget) {
  const std::string type = *root.attribute("type");
  const auto datasets = root.children_named(type);
  if (datasets.size() != 1) fail(index, "expected one <" + type + "> element");
  const XmlElement& dataset = *datasets[0];
  if (const std::string* ghosts = dataset.attribute("GhostLevel"); ghosts && *ghosts != "0")
    fail(index, "GhostLevel " + *ghosts +
                    ": the pieces overlap by ghost cells; vamir reads pieces "
                    "that tile the grid (GhostLevel 0)");
  if (type == "PUnstructuredGrid") return read_unstructured(dataset, index, budget);
  return read_structured(dataset, type.substr(1), index, budget);
}

}  // namespace vamir::inline io::detail
