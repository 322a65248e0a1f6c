#pragma once
// VTK's parallel XML indexes (VTK File Formats, "Parallel File Formats"): a .pvti (PImageData),
// .pvtr (PRectilinearGrid) or .pvtu (PUnstructuredGrid) file names the files of its pieces
// (<Piece Source="...">, relative to the index's folder), each a serial file of the matching
// type. vtkXMLPImageDataWriter and vtkXMLPUnstructuredGridWriter write them with one piece file
// per process or per requested piece.
//
// Every piece is read with the serial reader and its checks, and the pieces are assembled into
// one lattice cell by cell (vamir/box_lattice.h): structured pieces by their cells' boxes,
// unstructured pieces by mapping the cells of all of them together, as the pieces of one .vtu.
// The pieces must tile the lattice once: ghost cells (GhostLevel > 0) are refused, as are
// overlapping or missing pieces, pieces with other cell arrays, and a structured index whose
// WholeExtent the pieces do not cover. Errors name the index and the piece file at fault.
#include <string>
#include <string_view>

#include "vamir/io/detail/vtk_dataset.h"
#include "vamir/io/detail/xml.h"

namespace vamir::inline io::detail {

/// True for PImageData, PRectilinearGrid and PUnstructuredGrid.
bool is_parallel_type(std::string_view type);

/// The grid and cell arrays (in grid order) of the parsed index `root` read from `index`, its
/// pieces read from their files.
/// \throw InputError naming `index` (and the piece file) when the index is malformed, a piece
/// cannot be read or breaks a reader's rule, or the pieces do not tile one lattice.
/// Every piece is charged to `budget`.
VtkCellData read_vtk_parallel(const XmlElement& root, const std::string& index,
                              MemoryBudget& budget);

}  // namespace vamir::inline io::detail
