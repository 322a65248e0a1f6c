#pragma once
// Reading and writing fraction files: the problem (grid, named materials, fractions, extra cell
// fields) as VTK legacy (.vtk), VTK XML ImageData (.vti) or VTK XML RectilinearGrid (.vtr).
//
// Grids. A .vtk file holds DATASET STRUCTURED_POINTS (DIMENSIONS are point counts, cells + 1;
// ORIGIN; SPACING) or DATASET RECTILINEAR_GRID (X/Y/Z_COORDINATES); a .vti file a uniform
// ImageData (WholeExtent, Origin, Spacing, identity Direction); a .vtr file a RectilinearGrid; a
// .vtu file an UnstructuredGrid (read only) whose hexahedra, voxels, quads or pixels are the boxes
// of one rectilinear lattice (detail/vtk_unstructured.h), its cells taken into grid order.
// A 2D problem is a grid with one point along z (DIMENSIONS nx+1 ny+1 1, WholeExtent "0 nx 0 ny
// 0 0"); it maps to vamir's 2D Grid (nodes[2] = {0, 1}) and is written back in that form.
//
// Which cell arrays are material fractions (the first rule that applies decides):
//  1. A cell array named `fractions` holds every material, one component each, in material-id
//     order. Material names are its component names (XML `ComponentName<i>` attributes, legacy
//     METADATA COMPONENT_NAMES), or `material_<i>` where a component has none. Every other cell
//     array is a field.
//  2. Otherwise each floating-point, one-component cell array named `vf_<name>` is the material
//     `<name>`, in the order of the file; every other cell array is a field.
//  3. Otherwise each floating-point, one-component cell array named `alpha.<phase>` (OpenFOAM's
//     phase fractions, as foamToVTK writes them) is the material `<phase>`; a single one is
//     interFoam's first phase, whose second phase (1 - alpha) becomes the material `not_<phase>`.
//  4. Otherwise every floating-point, one-component cell array is a material named after the
//     array; integer arrays (vtkGhostType, ids) and multi-component arrays are fields.
// Fields keep their names; a multi-component field array becomes one field per component, named
// `<array>_<component name>` (or `<array>_<i>`). Point data, dataset-level field data and string
// arrays are read past and ignored. vamir writes rule 1 (multi_component layout) or rule 2
// (array_per_material layout), so its files read back whatever their fields are called.
//
// Encodings read: legacy ASCII and BINARY (big-endian); XML ascii, inline base64 binary and
// appended data (raw or base64) with header_type UInt32 or UInt64, either byte order, uncompressed
// or compressed with vtkZLibDataCompressor; Int8..UInt64, Float32 and Float64 arrays. A .vti or
// .vtr file holds a single Piece covering the whole extent (what serial VTK writers produce); a
// parallel index (.pvti, .pvtr, .pvtu: PImageData, PRectilinearGrid, PUnstructuredGrid) names
// piece files that are read and assembled into one grid (detail/vtk_parallel.h). vamir writes
// Float64 values (ASCII in shortest round-trip form), UInt64 headers, little-endian XML,
// uncompressed; legacy files get STRUCTURED_POINTS for uniform grids, RECTILINEAR_GRID otherwise,
// and all arrays in one CELL_DATA FIELD block (which VTK readers load without options), component
// names as METADATA COMPONENT_NAMES.
//
// Truncation: every declared size is checked against limits.h and against what the rest of the
// file can hold before anything is allocated, and a legacy word or line cut by the end of the file
// is an error (VTK ends every line with a newline). Legacy files have no end marker, though: one
// cut exactly before the METADATA block of its last array is a valid file without component names.
#include <string>
#include <string_view>
#include <vector>

#include "vamir/budget.h"
#include "vamir/problem.h"

namespace vamir::inline io {

enum class FractionFormat {
  automatic,   ///< chosen from the path's extension (see format_for_path)
  vtk_ascii,   ///< legacy .vtk, ASCII
  vtk_binary,  ///< legacy .vtk, BINARY (big-endian)
  vti_ascii,   ///< XML ImageData, ascii values
  vti_base64,  ///< XML ImageData, inline base64 binary
  vti_raw,     ///< XML ImageData, raw appended data
  vtr_ascii,   ///< XML RectilinearGrid, ascii values
  vtr_base64,  ///< XML RectilinearGrid, inline base64 binary
  vtr_raw,     ///< XML RectilinearGrid, raw appended data
};

struct WriteOptions {
  FractionFormat format = FractionFormat::automatic;
  enum class Layout {
    array_per_material,  ///< one Float64 cell array `vf_<material>` per material (rule 2)
    multi_component,     ///< one cell array `fractions`, a component per material (rule 1)
  } layout = Layout::array_per_material;
};

/// Reads a fraction file. The format is recognized from the content (a legacy header
/// `# vtk DataFile Version` or an XML `<VTKFile type="...">` of ImageData, RectilinearGrid or
/// UnstructuredGrid, or a parallel index of one of them), whatever the extension. The problem is
/// validated (vamir::validate). \throw InputError, with a one-line message starting with `path`,
/// when the file cannot be read, is malformed or truncated, declares sizes beyond limits.h or
/// beyond the file's length, breaks a fraction rule (the message then names the cell), or is an
/// unstructured grid off a lattice (the message names the first cell that breaks it); when a
/// material name is empty or not valid UTF-8, or a field name not valid UTF-8 (naming the array);
/// when the file's declared sizes bring the estimated peak memory (budget.h: the file, every
/// declared value as a double and as a sparse entry, the cells' offsets, and
/// memory.bytes_per_cell_after per cell) above the limit.
Problem read_fractions(const std::string& path, const MemoryLimit& memory = {});

/// Writes `problem` to `path` through write_atomically, in options.format (automatic: by the
/// extension). Material and field names are written as given; legacy files encode blanks and
/// other special characters as %XX, as VTK does.
/// \throw UsageError when the format is unknown for the path, contradicts its extension (.vtk,
/// .vti, .vtr), or is .vti for a grid that is not uniform; InputError when names would not read
/// back (duplicate material names, a field named `fractions`, `vf_...` or like a material) or the
/// file cannot be written.
void write_fractions(const Problem& problem, const std::string& path,
                     const WriteOptions& options = {});

/// The format `automatic` stands for at `path`: .vtk -> vtk_binary, .vti -> vti_raw,
/// .vtr -> vtr_raw. \throw UsageError for any other extension.
FractionFormat format_for_path(const std::string& path);

/// The name of a format as the CLI spells it ("auto", "vtk_ascii", ..., "vtr_raw").
std::string_view format_name(FractionFormat format);
/// The format of that name. \throw UsageError naming the known names for an unknown one.
FractionFormat format_from_name(std::string_view name);
/// Every format name, in enum order (for help texts).
std::vector<std::string_view> format_names();

/// "array_per_material" or "multi_component".
std::string_view layout_name(WriteOptions::Layout layout);
/// \throw UsageError naming the known names for an unknown one.
WriteOptions::Layout layout_from_name(std::string_view name);

}  // namespace vamir::io
