#include "vamir/openfoam/fields.h"

#include <algorithm>
#include <filesystem>

#include "vamir/error.h"
#include "vamir/openfoam/foam_file.h"
#include "vamir/openfoam/foam_lists.h"

namespace vamir::inline openfoam {
namespace {

constexpr const char* component_suffixes[3] = {"_x", "_y", "_z"};

/// The axis of a `<vector>_x|_y|_z` name, or -1.
int component_of(const std::string& name) {
  if (name.size() < 3) return -1;
  for (int a = 0; a < 3; ++a)
    if (name.compare(name.size() - 2, 2, component_suffixes[a]) == 0) return a;
  return -1;
}

int components_of_class(const FoamFile& file) {
  if (file.header.class_name == "volScalarField") return 1;
  if (file.header.class_name == "volVectorField") return 3;
  throw InputError(file.path + ": the field has class '" + file.header.class_name +
                   "'; vamir reads volScalarField and volVectorField");
}

std::vector<double> uniform_values(Scanner& s, int components, std::int64_t cells) {
  std::vector<double> value(static_cast<std::size_t>(components));
  if (components == 1) {
    value[0] = s.number("the uniform internalField value");
  } else {
    s.expect('(', "the uniform internalField vector");
    for (double& v : value) v = s.number("a component of the uniform internalField");
    s.expect(')', "the uniform internalField vector");
  }
  std::vector<double> values;
  values.reserve(std::size_t(cells) * std::size_t(components));
  for (std::int64_t c = 0; c < cells; ++c) values.insert(values.end(), value.begin(), value.end());
  return values;
}

std::vector<double> nonuniform_values(Scanner& s, int components, std::int64_t cells) {
  const std::string type = s.word("the list type of the internalField");
  const std::string expected = components == 1 ? "List<scalar>" : "List<vector>";
  if (type != expected)
    s.fail("the internalField is a " + type + "; a " +
           (components == 1 ? "volScalarField" : "volVectorField") + " holds a " + expected);
  // The expected count is the limit, so a lying size fails before anything is allocated.
  if (components == 1) return read_scalars(s, {cells, cells}, "the internalField list");
  std::vector<double> values;
  values.reserve(std::size_t(cells) * 3);
  for (const Vec3& v : read_vectors(s, {cells, cells}, "the internalField list"))
    values.insert(values.end(), {v.x, v.y, v.z});
  return values;
}

}  // namespace

CellValues read_cell_values(const std::string& path, std::int64_t cells) {
  const FoamFile file = read_foam_file(path);
  CellValues result;
  result.path = file.path;
  result.components = components_of_class(file);
  Scanner s(file);
  if (!s.find_entry("internalField")) s.fail("the field has no internalField entry");
  const std::string kind = s.word("uniform or nonuniform after internalField");
  if (kind == "uniform")
    result.values = uniform_values(s, result.components, cells);
  else if (kind == "nonuniform")
    result.values = nonuniform_values(s, result.components, cells);
  else
    s.fail("the internalField is '" + kind + "'; it is uniform or nonuniform");
  s.expect(';', "the internalField entry");
  const auto count = std::int64_t(result.values.size()) / result.components;
  if (count != cells)
    throw InputError(file.path + ": the internalField has " + std::to_string(count) +
                     " values for the mesh's " + std::to_string(cells) + " cells");
  return result;
}

std::vector<std::string> expand_field_name(const std::string& time_dir, const std::string& name) {
  const std::string path = existing_foam_path(time_dir + "/" + name);
  if (!path.empty()) {
    if (components_of_class(read_foam_file(path)) == 1) return {name};
    const std::string base = name + "_";
    return {base + "x", base + "y", base + "z"};
  }
  const int axis = component_of(name);
  if (axis >= 0) {
    const std::string base = name.substr(0, name.size() - 2);
    const std::string base_path = existing_foam_path(time_dir + "/" + base);
    if (!base_path.empty() && components_of_class(read_foam_file(base_path)) == 3) return {name};
  }
  throw InputError(time_dir + ": no field '" + name + "' (no file " + name +
                   (axis >= 0 ? ", nor a volVectorField " + name.substr(0, name.size() - 2) : "") +
                   ")");
}

std::vector<std::string> cell_field_files(const std::string& time_dir,
                                          const std::vector<std::string>& skipped) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(time_dir, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    std::string name = entry.path().filename().string();
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".gz") == 0)
      name.resize(name.size() - 3);
    if (std::find(skipped.begin(), skipped.end(), name) != skipped.end() ||
        std::find(names.begin(), names.end(), name) != names.end())
      continue;
    try {
      const FoamFile file = read_foam_file(time_dir + "/" + name);
      if (file.header.class_name == "volScalarField" || file.header.class_name == "volVectorField")
        names.push_back(name);
    } catch (const InputError&) {
      // Not a field vamir reads (a log, a dictionary of another kind): left out.
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<double> read_cell_field(const std::string& time_dir, const std::string& name,
                                    std::int64_t cells) {
  const std::string direct = time_dir + "/" + name;
  const int axis = component_of(name);
  if (!existing_foam_path(direct).empty() || axis < 0) {
    CellValues field = read_cell_values(direct, cells);
    if (field.components != 1)
      throw InputError(field.path + ": '" + name + "' is a volVectorField; its cell fields are " +
                       name + "_x, " + name + "_y and " + name + "_z");
    return std::move(field.values);
  }
  const CellValues field =
      read_cell_values(time_dir + "/" + name.substr(0, name.size() - 2), cells);
  if (field.components != 3)
    throw InputError(field.path + ": a volScalarField has no component " + name);
  std::vector<double> values(static_cast<std::size_t>(cells));
  for (std::int64_t c = 0; c < cells; ++c)
    values[std::size_t(c)] = field.values[std::size_t(3 * c + axis)];
  return values;
}

}  // namespace vamir::openfoam
