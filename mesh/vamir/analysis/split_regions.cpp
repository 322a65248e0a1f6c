#include "vamir/analysis/split_regions.h"

#include <cctype>
#include <filesystem>
#include <set>

#include "vamir/error.h"
#include "vamir/output_transaction.h"

namespace vamir::analysis {
namespace {

/// The materials with at least one face that has them on exactly one side.
std::vector<MaterialId> present_materials(const Reconstruction& r) {
  std::set<MaterialId> present;
  for (const Face& f : r.faces) {
    if (f.front == f.back) continue;
    for (const MaterialId m : {f.front, f.back})
      if (m >= 0) present.insert(m);
  }
  return {present.begin(), present.end()};
}

}  // namespace

RegionFormat region_format_from_name(const std::string& name) {
  for (const RegionFormat f : {RegionFormat::ply, RegionFormat::obj, RegionFormat::stl})
    if (name == region_format_extension(f)) return f;
  throw UsageError("unknown region surface format '" + name + "' (known: ply, obj, stl)");
}

std::string region_format_extension(RegionFormat format) {
  switch (format) {
    case RegionFormat::ply:
      return "ply";
    case RegionFormat::obj:
      return "obj";
    case RegionFormat::stl:
      return "stl";
  }
  return "ply";
}

std::string region_file_stem(const Reconstruction& r, MaterialId m) {
  std::string name = std::size_t(m) < r.materials.size() && !r.materials[m].empty()
                         ? r.materials[m]
                         : "material_" + std::to_string(m);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return name;
}

std::vector<RegionFile> split_regions(const Reconstruction& reconstruction,
                                      const std::string& directory, const SplitOptions& options) {
  if (reconstruction.dimension != 3)
    throw UsageError("split regions are closed 3D surfaces; this reconstruction is " +
                     std::to_string(reconstruction.dimension) + "D");
  const std::vector<MaterialId> materials = present_materials(reconstruction);
  std::vector<RegionFile> files;
  std::set<std::string> names;
  for (const MaterialId m : materials) {
    const std::string name = region_file_stem(reconstruction, m);
    if (!names.insert(name).second)
      throw UsageError("two materials would both be written to " + name + "." +
                       region_format_extension(options.format) + "; rename one of them");
    files.push_back({m, (std::filesystem::path(directory) /
                         (name + "." + region_format_extension(options.format)))
                            .string()});
  }
  // Every surface first: a region that is not closed fails the call before any file is made.
  // The files are then gathered in a temporary directory and put in place together.
  std::vector<SurfaceMesh> surfaces;
  for (const RegionFile& f : files) surfaces.push_back(region_surface(reconstruction, f.material));
  OutputTransaction outputs;
  const std::filesystem::path staged = outputs.directory(directory);
  SurfaceWriteOptions write;
  write.encoding = options.encoding;
  for (std::size_t i = 0; i < files.size(); ++i)
    write_region_surface(
        surfaces[i], (staged / std::filesystem::path(files[i].path).filename()).string(), write);
  outputs.commit();
  return files;
}

}  // namespace vamir::analysis
