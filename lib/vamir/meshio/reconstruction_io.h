#pragma once
// Reconstruction files (what every command writes and `vamir score` reads) and region files
// (closed surfaces of one material made by other tools).
//
// The reconstruction file is VTK polydata: legacy `.vtk` (DATASET POLYDATA) or XML `.vtp`.
// In 3D its cells are triangles (POLYGONS / <Polys> of 3 points), in 2D line segments (LINES /
// <Lines> of 2 points, every point at z = 0). Two integer cell arrays give each face's materials:
// `front_material`, the side the face's normal points to (3D: the right-hand-rule normal of its
// three points; 2D: for a segment p -> q, the normal (q.y - p.y, p.x - q.x)), and
// `back_material`. Faces on the domain boundary carry outside_material (-1) outside, so every
// region is closed. Field data holds the material names (a string array `material_names`; legacy
// files encode blanks and special characters as %XX, as VTK does) and the dimension (an integer
// array `dimension` of one value, 2 or 3; when absent it is inferred from the cell type).
// vamir writes legacy version 4.2 and XML version 1.0 (UInt64 headers), the materials as the
// last cell arrays, so a file cut short loses them and fails to read rather than reading wrong.
//
// Other formats written and read back: PLY (`vertex` x y z, `face` vertex_indices in 3D or `edge`
// vertex1 vertex2 in 2D, each with int properties front_material and back_material; names and
// dimension as `comment vamir material <id> <name>` and `comment vamir dimension <d>`) and OBJ
// (`f` triangles in 3D or `l` segments in 2D; each run of faces with the same materials is
// preceded by `g front_<id>_back_<id>`; names and dimension as `# vamir ...` comments, as PLY;
// a first line `# vamir counts <points> <faces>` lets a cut file be detected). OBJ holds no data
// arrays. In VTK and PLY text a number that runs into the end of the file is refused, since a
// cut may have shortened it; OBJ and OFF need no final line break (their counts catch cuts).
// Every reader refuses paths that are not regular files (directories, FIFOs, devices) before
// opening them (regular_file.h), and a file whose size or declared sizes (point, cell and value
// counts; in .vtp each binary array's decoded or zlib-decompressed size) bring the estimated
// peak memory of reading it above its memory limit (budget.h), before allocating them.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vamir/budget.h"
#include "vamir/reconstruction.h"

namespace vamir::inline meshio {

enum class MeshFormat { vtk, vtp, ply, obj, off, stl };

/// The format of `path` by its extension (.vtk .vtp .ply .obj .off .stl, any letter case).
/// \throw UsageError naming the known extensions for any other.
MeshFormat mesh_format_from_path(const std::string& path);

/// True when `path` names a reconstruction rather than a fraction file: .vtp, .ply or .obj, or a
/// legacy .vtk whose header's DATASET line is POLYDATA (legacy files hold either).
bool is_reconstruction_file(const std::string& path);

/// A named scalar array with one value per face or per point, e.g. "cell_error" for pseudocolor.
struct DataArray {
  std::string name;
  std::vector<double> values;
};

enum class Encoding {
  ascii,   ///< text: legacy ASCII, XML format="ascii", PLY ascii
  binary,  ///< legacy BINARY (big-endian), XML raw appended data, PLY binary_little_endian
};

enum class Compression {
  none,
  zlib,  ///< XML binary only: blocks compressed as VTK's vtkZLibDataCompressor does
};

struct MeshWriteOptions {
  Encoding encoding = Encoding::binary;  ///< OBJ is always text
  Compression compression = Compression::none;
  std::vector<DataArray> face_arrays;   ///< one value per face (.vtk, .vtp, .ply)
  std::vector<DataArray> point_arrays;  ///< one value per point (.vtk, .vtp, .ply)
};

/// Writes `reconstruction` to `path` in the format of its extension (.vtk, .vtp, .ply or .obj),
/// through write_atomically. Coordinates and array values are written as doubles and read back
/// exactly, in either encoding.
/// \throw UsageError when the extension is unknown or is .off/.stl (no materials there); when
/// the reconstruction is inconsistent (dimension not 2 or 3, a vertex index out of range, a 2D
/// face whose vertex[2] differs from vertex[1], a material outside [-1, max_materials) or
/// without a name when names are given); when an array's length differs from the face or point
/// count, or its name is not printable ASCII without blanks, repeats another or is reserved
/// (front_material, back_material; in PLY also x, y, z, vertex_indices, vertex_index, vertex1,
/// vertex2); when arrays are given for OBJ or zlib compression for anything but a binary .vtp.
/// \throw InputError when the file cannot be written.
void write_reconstruction(const Reconstruction& reconstruction, const std::string& path,
                          const MeshWriteOptions& options = {});

/// A plain closed surface (no materials): points and triangles.
struct TriangleSurface {
  std::vector<Vec3> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
};

/// Writes `surface` to `path` as .ply (in `encoding`) or .obj, with double-precision
/// coordinates that read back exactly (read_region), through write_atomically.
/// \throw UsageError for another extension or an index out of range.
/// \throw InputError when the file cannot be written.
void write_surface(const TriangleSurface& surface, const std::string& path,
                   Encoding encoding = Encoding::binary);

/// A reconstruction file's contents: the reconstruction and its other one-component point and
/// cell arrays (multi-component arrays are not kept).
struct ReconstructionFile {
  Reconstruction reconstruction;
  std::vector<DataArray> face_arrays;
  std::vector<DataArray> point_arrays;
};

/// Reads a reconstruction file: .vtk (legacy ASCII or BINARY, file versions up to 5.x), .vtp
/// (ascii, inline base64 binary, appended raw or base64 data; UInt32 or UInt64 headers; either
/// byte order; uncompressed or vtkZLibDataCompressor), or .ply and .obj as written above.
/// \throw UsageError when the extension is unknown or is .off/.stl.
/// \throw InputError, with one line naming the file and the problem, when the file cannot be
/// read or is truncated or malformed; declares counts beyond limits.h or the file's size; lacks
/// front_material or back_material; has an array whose length differs from its cell or point
/// count; a vertex index out of range; a polygon that is not a triangle (3D) or a line that is
/// not a segment (2D), or cells of the other dimension; a 2D point off z = 0; a non-finite
/// coordinate; a material value that is not an integer in [-1, max_materials), or that has no
/// name when names are given; a dimension that is not 2 or 3; or, naming the estimate, the limit
/// and --max-memory, when the declared sizes exceed `memory.bytes` (0: default_memory_limit()).
ReconstructionFile read_reconstruction_file(const std::string& path,
                                            const MemoryLimit& memory = {});

/// read_reconstruction_file(path, memory).reconstruction.
Reconstruction read_reconstruction(const std::string& path, const MemoryLimit& memory = {});

/// Reads a closed, outward-oriented surface of one material: OBJ, OFF, STL (ascii or binary),
/// PLY, or VTK polydata (.vtk/.vtp; any material arrays are ignored). Several components are
/// allowed. In 3D, polygons (and VTK triangle strips) are fan-triangulated; in 2D (`dimension`
/// 2) the region's boundary is given as line segments and polylines (VTK LINES, OBJ `l`, PLY
/// `edge`) and z is ignored. Vertices at exactly the same position are welded (STL shares none),
/// only points used by faces are kept, and faces that become degenerate (a repeated vertex) are
/// dropped. Every face gets back = `material`, front = outside_material; names are left empty.
/// \throw UsageError when the extension is unknown, `dimension` is not 2 or 3, or `material` is
/// not in [0, max_materials).
/// \throw InputError naming the file and the problem when it is unreadable, truncated or
/// malformed, has an index out of range, a polygon of fewer than 3 points, a non-finite
/// coordinate, or no faces of the requested dimension; as read_reconstruction_file when the
/// declared sizes exceed `memory`.
Reconstruction read_region(const std::string& path, MaterialId material, int dimension,
                           const MemoryLimit& memory = {});

/// The union of `parts` (e.g. one read_region per material): points and faces concatenated in
/// order, vertex indices shifted; no vertices are welded across parts. Names are merged by index
/// (a part may leave them empty). An empty list gives an empty 3D reconstruction.
/// \throw UsageError when the parts differ in dimension or give different names to one id.
Reconstruction merge(std::vector<Reconstruction> parts);

}  // namespace vamir::inline meshio
