#pragma once
// VTK unstructured grids (XML UnstructuredGrid .vtu, legacy DATASET UNSTRUCTURED_GRID) whose cells
// are the boxes of one rectilinear lattice, mapped onto vamir's grid cell by cell
// (vamir/box_lattice.h).
//
// Cells read: VTK_HEXAHEDRON (12) and VTK_VOXEL (11) for 3D grids, VTK_QUAD (9) and VTK_PIXEL
// (8) for 2D grids in a plane of constant z (VTK File Formats, "Cell types"). A cell must have
// its 8 (4) points at the 8 (4) distinct corners of its axis-aligned bounding box, in any order.
// Hexahedra one cell thick along z make a 2D problem, as OpenFOAM's 2D cases (one cell thick)
// come out of foamToVTK. Any other cell type, a cell that is not a box, or boxes that do not tile
// one lattice are refused, naming the first cell at fault.
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/io/detail/vtk_dataset.h"
#include "vamir/io/detail/xml_arrays.h"
#include "vamir/vec.h"

namespace vamir::inline io::detail {

/// The cells of one piece of an unstructured grid as read.
struct VtkCells {
  std::vector<Vec3> points;
  std::vector<std::int64_t>
      offsets;  ///< cells + 1 entries: cell c's ids are [offsets[c], offsets[c+1])
  std::vector<std::int64_t> connectivity;  ///< point ids
  std::vector<int> types;                  ///< one VTK cell type per cell
};

/// Checks that offsets start at 0, never decrease, end at connectivity.size(), and that every
/// point id names a point. \throw InputError naming `source` and the first bad cell.
void check_cells(const VtkCells& cells, const std::string& source);

/// The grid the pieces' cells tile, and where each cell lands.
struct LatticeCells {
  Grid grid;
  std::vector<CellIndex> order;  ///< order[c]: the grid cell of cell c (pieces one after another)
};

/// Maps the cells of every piece onto one lattice. \pre check_cells passed for every piece.
/// \throw InputError as described above, naming `source` (and the piece when there are several:
/// part_names[p] when given, one per piece, else `source piece p`).
LatticeCells lattice_cells(const std::vector<VtkCells>& pieces, const std::string& source,
                           const std::vector<std::string>& part_names = {});

/// Moves each array's tuples from file order to grid order: tuple c goes to order[c].
void to_grid_order(std::vector<VtkCellArray>& arrays, const std::vector<CellIndex>& order);

/// Appends the cells of every Piece of the <UnstructuredGrid> of a parsed .vtu to `pieces`
/// (checked by check_cells) and their cell arrays to `arrays`: the first piece of all (pieces
/// empty) sets the arrays, every later one must have the same names and components in the same
/// order. `x` has read the file's settings.
/// \throw InputError naming the file and what is malformed, missing or truncated.
void read_unstructured_pieces(const XmlElement& root, const XmlArrays& x,
                              std::vector<VtkCells>& pieces, std::vector<VtkCellArray>& arrays);

/// The grid and cell arrays of the <UnstructuredGrid> of a parsed .vtu (every Piece: Points,
/// Cells connectivity/offsets/types, CellData); `arrays` has read the file's settings.
/// \throw InputError naming the file and what is malformed, missing, truncated or off-lattice.
VtkCellData read_unstructured_xml(const XmlElement& root, const XmlArrays& arrays);

}  // namespace vamir::inline io::detail
