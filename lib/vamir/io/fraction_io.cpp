#include "vamir/io/fraction_io.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/io/detail/vtk_legacy.h"
#include "vamir/io/detail/vtk_xml.h"
#include "vamir/regular_file.h"
#include "vamir/utf8.h"
#include "vamir/validate.h"

namespace vamir::inline io {
using namespace vamir::io::detail;  // the parsers of io/detail
namespace {

constexpr std::string_view fractions_array = "fractions";
constexpr std::string_view material_prefix = "vf_";
constexpr std::string_view openfoam_prefix = "alpha.";
constexpr std::string_view complement_prefix = "not_";

struct FormatEntry {
  FractionFormat format;
  std::string_view name;
  std::string_view extension;
};

constexpr FormatEntry format_table[] = {
    {FractionFormat::automatic, "auto", ""},
    {FractionFormat::vtk_ascii, "vtk_ascii", ".vtk"},
    {FractionFormat::vtk_binary, "vtk_binary", ".vtk"},
    {FractionFormat::vti_ascii, "vti_ascii", ".vti"},
    {FractionFormat::vti_base64, "vti_base64", ".vti"},
    {FractionFormat::vti_raw, "vti_raw", ".vti"},
    {FractionFormat::vtr_ascii, "vtr_ascii", ".vtr"},
    {FractionFormat::vtr_base64, "vtr_base64", ".vtr"},
    {FractionFormat::vtr_raw, "vtr_raw", ".vtr"},
};

const FormatEntry& entry(FractionFormat format) {
  for (const auto& e : format_table)
    if (e.format == format) return e;
  throw UsageError("unknown fraction file format");
}

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

enum class MaterialRule { fractions_array, prefixed_arrays, openfoam_alphas, floating_arrays };

struct MaterialArrays {
  MaterialRule rule = MaterialRule::floating_arrays;
  std::vector<std::size_t> indices;  ///< in material-id order
};

// The rules of fraction_io.h: which arrays are materials.
MaterialArrays material_arrays(const std::vector<VtkCellArray>& arrays) {
  for (std::size_t i = 0; i < arrays.size(); ++i)
    if (arrays[i].name == fractions_array) return {MaterialRule::fractions_array, {i}};
  auto single = [&](std::size_t i) {
    return arrays[i].floating_point && arrays[i].components == 1;
  };
  MaterialArrays chosen{MaterialRule::prefixed_arrays, {}};
  for (std::size_t i = 0; i < arrays.size(); ++i)
    if (single(i) && arrays[i].name.size() > material_prefix.size() &&
        starts_with(arrays[i].name, material_prefix))
      chosen.indices.push_back(i);
  if (!chosen.indices.empty()) return chosen;
  chosen.rule = MaterialRule::openfoam_alphas;
  for (std::size_t i = 0; i < arrays.size(); ++i)
    if (single(i) && arrays[i].name.size() > openfoam_prefix.size() &&
        starts_with(arrays[i].name, openfoam_prefix))
      chosen.indices.push_back(i);
  if (!chosen.indices.empty()) return chosen;
  chosen.rule = MaterialRule::floating_arrays;
  for (std::size_t i = 0; i < arrays.size(); ++i)
    if (single(i)) chosen.indices.push_back(i);
  return chosen;
}

void add_fields(VtkCellArray& array, std::vector<CellField>& fields, CellIndex cells) {
  if (array.components == 1) {
    fields.push_back({array.name, std::move(array.values)});
    return;
  }
  for (int k = 0; k < array.components; ++k) {
    const std::string suffix = std::size_t(k) < array.component_names.size() &&
                                       !array.component_names[std::size_t(k)].empty()
                                   ? array.component_names[std::size_t(k)]
                                   : std::to_string(k);
    CellField f{array.name + "_" + suffix, std::vector<double>(std::size_t(cells))};
    for (CellIndex c = 0; c < cells; ++c)
      f.values[std::size_t(c)] = array.values[std::size_t(c * array.components + k)];
    fields.push_back(std::move(f));
  }
}

// Material names must be non-empty UTF-8 and field names UTF-8 (utf8.h), named here by the array
// they come from; validate() checks the materials again for problems built in memory.
void check_names(const VtkCellData& data, const MaterialArrays& materials,
                 const std::string& source) {
  for (std::size_t i = 0; i < data.arrays.size(); ++i) {
    const VtkCellArray& a = data.arrays[i];
    const std::string array = "array " + std::to_string(i);
    const bool material =
        std::find(materials.indices.begin(), materials.indices.end(), i) != materials.indices.end();
    if (material && materials.rule == MaterialRule::fractions_array) {
      for (std::size_t k = 0; k < a.component_names.size(); ++k)
        if (!a.component_names[k].empty())
          check_material_name(a.component_names[k], source,
                              "material name of component " + std::to_string(k) + " of " + array);
    } else if (material) {
      check_material_name(a.name, source, "material name of " + array);
    } else if (!is_valid_utf8(a.name)) {
      throw InputError(source + ": the name of " + array + " (a field) is not valid UTF-8");
    }
    for (const std::string& c : a.component_names)
      if (!is_valid_utf8(c))
        throw InputError(source + ": a component name of " + array + " is not valid UTF-8");
  }
}

Problem problem_from(VtkCellData data, const std::string& source) {
  Problem p;
  p.grid = std::move(data.grid);
  const CellIndex cells = p.grid.cell_count();
  const MaterialArrays materials = material_arrays(data.arrays);
  const std::vector<std::size_t>& chosen = materials.indices;
  if (chosen.empty())
    throw InputError(source +
                     ": no cell array holds material fractions (vamir reads a "
                     "multi-component array 'fractions', arrays 'vf_<material>', or else "
                     "every floating-point one-component cell array)");
  check_names(data, materials, source);
  const VtkCellArray& first = data.arrays[chosen[0]];
  if (materials.rule == MaterialRule::fractions_array) {
    const int n = first.components;
    for (int m = 0; m < n; ++m) {
      const bool named = std::size_t(m) < first.component_names.size() &&
                         !first.component_names[std::size_t(m)].empty();
      p.materials.push_back(named ? first.component_names[std::size_t(m)]
                                  : "material_" + std::to_string(m));
    }
    p.fractions = Fractions::from_dense(
        cells, n, [&](CellIndex c, int m) { return first.values[std::size_t(c * n + m)]; });
  } else {
    std::vector<const double*> columns;
    for (const std::size_t i : chosen) {
      const std::string& name = data.arrays[i].name;
      p.materials.push_back(
          materials.rule == MaterialRule::prefixed_arrays   ? name.substr(material_prefix.size())
          : materials.rule == MaterialRule::openfoam_alphas ? name.substr(openfoam_prefix.size())
                                                            : name);
      columns.push_back(data.arrays[i].values.data());
    }
    // interFoam writes the first phase's alpha only; the second phase is the rest of the cell.
    std::vector<double> complement;
    if (materials.rule == MaterialRule::openfoam_alphas && chosen.size() == 1) {
      complement.resize(std::size_t(cells));
      for (CellIndex c = 0; c < cells; ++c) complement[std::size_t(c)] = 1 - columns[0][c];
      p.materials.push_back(std::string(complement_prefix) + p.materials[0]);
      columns.push_back(complement.data());
    }
    p.fractions = Fractions::from_dense(
        cells, int(columns.size()), [&](CellIndex c, int m) { return columns[std::size_t(m)][c]; });
  }
  std::set<std::string> seen;
  for (const auto& name : p.materials)
    if (!seen.insert(name).second)
      throw InputError(source + ": two arrays give the material '" + name + "'");
  for (std::size_t i = 0; i < data.arrays.size(); ++i)
    if (std::find(chosen.begin(), chosen.end(), i) == chosen.end())
      add_fields(data.arrays[i], p.fields, cells);
  validate(p, source);
  return p;
}

FractionFormat resolve_format(FractionFormat format, const std::string& path) {
  if (format == FractionFormat::automatic) return format_for_path(path);
  const std::string ext = extension_of(path);
  const std::string_view wanted = entry(format).extension;
  if ((ext == ".vtk" || ext == ".vti" || ext == ".vtr") && ext != wanted)
    throw UsageError(path + ": format " + std::string(format_name(format)) + " writes " +
                     std::string(wanted) + " files, not " + ext);
  return format;
}

// Names must read back under the rules of fraction_io.h, and ids and sizes must fit the grid.
void check_writable(const Problem& problem, const std::string& path) {
  const CellIndex cells = problem.grid.cell_count();
  if (problem.fractions.cell_count() != cells)
    throw InputError(path + ": " + std::to_string(problem.fractions.cell_count()) +
                     " cells of fractions for a grid of " + std::to_string(cells) + " cells");
  if (problem.materials.empty()) throw InputError(path + ": the problem has no materials");
  std::set<std::string> names;
  for (const auto& m : problem.materials) {
    if (m.empty()) throw InputError(path + ": a material has an empty name");
    if (!names.insert(m).second) throw InputError(path + ": two materials are named '" + m + "'");
  }
  std::set<std::string> fields;
  for (const auto& f : problem.fields) {
    if (f.name.empty() || f.name == fractions_array || starts_with(f.name, material_prefix) ||
        !fields.insert(f.name).second)
      throw InputError(path + ": the field name '" + f.name +
                       "' would not read back as a field (empty, 'fractions', 'vf_...' or "
                       "repeated)");
    if (CellIndex(f.values.size()) != cells)
      throw InputError(path + ": field '" + f.name + "' has " + std::to_string(f.values.size()) +
                       " values for " + std::to_string(cells) + " cells");
  }
  for (CellIndex c = 0; c < cells; ++c)
    for (const auto& e : problem.fractions.cell(c))
      if (e.material < 0 || e.material >= problem.material_count())
        throw InputError(path + ": cell " + std::to_string(c) + " refers to material #" +
                         std::to_string(e.material) + " of " +
                         std::to_string(problem.material_count()));
}

VtkCellDataOut arrays_out(const Problem& problem, WriteOptions::Layout layout) {
  VtkCellDataOut out;
  out.grid = &problem.grid;
  const Fractions& fractions = problem.fractions;
  if (layout == WriteOptions::Layout::multi_component) {
    const int n = problem.material_count();
    out.arrays.push_back({std::string(fractions_array), n, problem.materials,
                          [&fractions, n](std::int64_t c, double* values) {
                            std::fill(values, values + n, 0.0);
                            for (const auto& e : fractions.cell(c)) values[e.material] = e.fraction;
                          }});
  } else {
    for (MaterialId m = 0; m < problem.material_count(); ++m)
      out.arrays.push_back(
          {std::string(material_prefix) + problem.materials[std::size_t(m)],
           1,
           {},
           [&fractions, m](std::int64_t c, double* values) { *values = fractions.of(c, m); }});
  }
  for (const auto& f : problem.fields)
    out.arrays.push_back({f.name, 1, {}, [&f](std::int64_t c, double* values) {
                            *values = f.values[std::size_t(c)];
                          }});
  return out;
}

}  // namespace

Problem read_fractions(const std::string& path, const MemoryLimit& memory) {
  MemoryBudget budget(memory);
  const std::string bytes = read_regular_file(path, budget);
  if (is_vtk_legacy(bytes)) return problem_from(read_vtk_legacy(bytes, path, budget), path);
  if (is_vtk_xml(bytes)) return problem_from(read_vtk_xml(bytes, path, budget), path);
  throw InputError(path +
                   ": neither a legacy VTK file ('# vtk DataFile Version') nor a VTK XML "
                   "file (<VTKFile>)" +
                   (bytes.empty() ? "; the file is empty" : ""));
}

void write_fractions(const Problem& problem, const std::string& path, const WriteOptions& options) {
  const FractionFormat format = resolve_format(options.format, path);
  const bool image = format == FractionFormat::vti_ascii || format == FractionFormat::vti_base64 ||
                     format == FractionFormat::vti_raw;
  if (image && !problem.grid.is_uniform())
    throw UsageError(path +
                     ": .vti (ImageData) holds uniform grids only and this grid is not "
                     "uniform; write .vtk or .vtr");
  check_writable(problem, path);
  const VtkCellDataOut data = arrays_out(problem, options.layout);
  write_atomically(path, [&](std::ostream& out) {
    switch (format) {
      case FractionFormat::vtk_ascii:
        return write_vtk_legacy(data, LegacyEncoding::ascii, out);
      case FractionFormat::vtk_binary:
        return write_vtk_legacy(data, LegacyEncoding::binary, out);
      case FractionFormat::vti_ascii:
        return write_vtk_xml(data, XmlDataset::image_data, XmlEncoding::ascii, out);
      case FractionFormat::vti_base64:
        return write_vtk_xml(data, XmlDataset::image_data, XmlEncoding::base64, out);
      case FractionFormat::vti_raw:
        return write_vtk_xml(data, XmlDataset::image_data, XmlEncoding::raw_appended, out);
      case FractionFormat::vtr_ascii:
        return write_vtk_xml(data, XmlDataset::rectilinear_grid, XmlEncoding::ascii, out);
      case FractionFormat::vtr_base64:
        return write_vtk_xml(data, XmlDataset::rectilinear_grid, XmlEncoding::base64, out);
      case FractionFormat::vtr_raw:
        return write_vtk_xml(data, XmlDataset::rectilinear_grid, XmlEncoding::raw_appended, out);
      case FractionFormat::automatic:
        break;
    }
  });
}

FractionFormat format_for_path(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext == ".vtk") return FractionFormat::vtk_binary;
  if (ext == ".vti") return FractionFormat::vti_raw;
  if (ext == ".vtr") return FractionFormat::vtr_raw;
  throw UsageError(path + ": cannot tell the fraction file format from the extension '" + ext +
                   "'; use .vtk, .vti or .vtr, or name a format");
}

std::string_view format_name(FractionFormat format) { return entry(format).name; }

FractionFormat format_from_name(std::string_view name) {
  for (const auto& e : format_table)
    if (e.name == name) return e.format;
  std::string known;
  for (const auto& e : format_table)
    known += std::string(known.empty() ? "" : ", ") + std::string(e.name);
  throw UsageError("unknown fraction file format '" + std::string(name) + "'; known: " + known);
}

std::vector<std::string_view> format_names() {
  std::vector<std::string_view> names;
  for (const auto& e : format_table) names.push_back(e.name);
  return names;
}

std::string_view layout_name(WriteOptions::Layout layout) {
  return layout == WriteOptions::Layout::multi_component ? "multi_component" : "array_per_material";
}

WriteOptions::Layout layout_from_name(std::string_view name) {
  if (name == "array_per_material") return WriteOptions::Layout::array_per_material;
  if (name == "multi_component") return WriteOptions::Layout::multi_component;
  throw UsageError("unknown fraction layout '" + std::string(name) +
                   "'; known: array_per_material, multi_component");
}

}  // namespace vamir::inline io
