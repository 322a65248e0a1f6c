#pragma once
// VTK XML files: ImageData (.vti), RectilinearGrid (.vtr) and, read only, UnstructuredGrid (.vtu,
// vtk_unstructured.h) with cell data, and the parallel indexes of all three (vtk_parallel.h).
#include <ostream>
#include <string>
#include <string_view>

#include "vamir/io/detail/vtk_dataset.h"

namespace vamir::inline io::detail {

/// True when `bytes` starts (after a byte-order mark and blanks) with `<?xml` or `<VTKFile`.
bool is_vtk_xml(std::string_view bytes);

/// Reads the grid and every numeric CellData array of a single-piece ImageData or
/// RectilinearGrid, or of an UnstructuredGrid on a lattice (cells in grid order): ascii, inline
/// base64 binary, appended raw or base64 data; UInt32 or UInt64 headers; either byte order;
/// uncompressed or vtkZLibDataCompressor. String arrays, point data and dataset field data are
/// ignored.
/// \throw InputError naming `source` and what is malformed, missing, inconsistent or truncated.
VtkCellData read_vtk_xml(std::string_view bytes, const std::string& source, MemoryBudget& budget);

/// As read_vtk_xml for a file that must hold a serial dataset of `type` (ImageData or
/// RectilinearGrid): a piece of a parallel index.
/// \throw InputError as read_vtk_xml, and when the file holds another type.
VtkCellData read_vtk_xml_of_type(std::string_view bytes, const std::string& source,
                                 std::string_view type, MemoryBudget& budget);

enum class XmlDataset { image_data, rectilinear_grid };
enum class XmlEncoding { ascii, base64, raw_appended };

/// Writes Float64 arrays, little-endian, header_type UInt64, uncompressed. image_data requires a
/// uniform grid (the caller checks).
void write_vtk_xml(const VtkCellDataOut& data, XmlDataset dataset, XmlEncoding encoding,
                   std::ostream& out);

}  // namespace vamir::io::detail
