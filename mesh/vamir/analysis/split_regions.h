#pragma once
// One closed surface file per material: the regions of a reconstruction as separate meshes, for
// tools that take one watertight solid at a time (CAD, 3D printing, per-material rendering), and
// readable back by `vamir score FRACTIONS --region MATERIAL=FILE`.
#include <string>
#include <vector>

#include "vamir/analysis/region_surfaces.h"
#include "vamir/reconstruction.h"

namespace vamir::analysis {

enum class RegionFormat { ply, obj, stl };

struct SplitOptions {
  RegionFormat format = RegionFormat::ply;
  SurfaceEncoding encoding = SurfaceEncoding::binary;  ///< PLY and STL; OBJ is always text
};

struct RegionFile {
  MaterialId material = 0;
  std::string path;
};

/// A file name for material `m`'s region (without extension): its name with characters other than
/// letters, digits, '-' and '_' replaced by '_', or `material_<id>` when it has no name.
std::string region_file_stem(const Reconstruction& reconstruction, MaterialId m);

/// Writes the closed, outward-oriented surface of every material that has faces (region_surface)
/// into `directory` through write_region_surface, as one transaction (output_transaction.h): the
/// files are gathered in a temporary directory and put in place together, so a failure leaves
/// no file and no new directory. `directory` is created when missing (its parent must exist). A
/// file is named region_file_stem plus the format's extension. Every surface is built before
/// the first file is written. Returns the files in material order.
/// \throw UsageError when the reconstruction is not 3D, or two materials' file names coincide.
/// \throw InputError when a region is not closed (region_surface), `directory` is not a
/// directory or cannot be made, or a file cannot be written or put in place.
std::vector<RegionFile> split_regions(const Reconstruction& reconstruction,
                                      const std::string& directory,
                                      const SplitOptions& options = {});

/// "ply", "obj" or "stl". \throw UsageError naming the known names for another.
RegionFormat region_format_from_name(const std::string& name);

/// The file extension of `format`, without the dot.
std::string region_format_extension(RegionFormat format);

}  // namespace vamir::analysis
