#pragma once
// VTK legacy files (.vtk) holding STRUCTURED_POINTS or RECTILINEAR_GRID with cell data, or (read
// only) an UNSTRUCTURED_GRID on a lattice (vtk_unstructured.h).
#include <ostream>
#include <string>
#include <string_view>

#include "vamir/io/detail/vtk_dataset.h"

namespace vamir::inline io::detail {

/// The start of every legacy file's first line (VTK File Formats, "Simple Legacy Formats").
inline constexpr std::string_view legacy_magic = "# vtk DataFile Version";

/// True when `bytes` starts with the legacy header line.
bool is_vtk_legacy(std::string_view bytes);

/// Reads the grid and every numeric cell array (SCALARS, VECTORS, NORMALS, TENSORS, TEXTURE_
/// COORDINATES, COLOR_SCALARS, GLOBAL_IDS, PEDIGREE_IDS and FIELD arrays, with METADATA
/// COMPONENT_NAMES). Point data, dataset field data and string arrays are read past.
/// \throw InputError naming `source` and what is malformed, missing or truncated.
VtkCellData read_vtk_legacy(std::string_view bytes, const std::string& source,
                            MemoryBudget& budget);

enum class LegacyEncoding { ascii, binary };

/// Writes STRUCTURED_POINTS for a uniform grid, RECTILINEAR_GRID otherwise, and the arrays as
/// one CELL_DATA FIELD block of double arrays (component names as METADATA COMPONENT_NAMES).
void write_vtk_legacy(const VtkCellDataOut& data, LegacyEncoding encoding, std::ostream& out);

}  // namespace vamir::io::detail
