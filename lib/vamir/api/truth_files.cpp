#include "vamir/api/truth_files.h"

#include <filesystem>
#include <stdexcept>

#include "vamir/cases/surface_fractions.h"
#include "vamir/error.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/truth/case_truth.h"

namespace vamir::inline api {
namespace {

constexpr std::string_view case_prefix = "case:";

MaterialId material_named(const Problem& problem, const std::string& key, const std::string& spec) {
  for (int m = 0; m < problem.material_count(); ++m)
    if (problem.materials[m] == key) return m;
  if (!key.empty() && key.find_first_not_of("0123456789") == std::string::npos && key.size() < 9 &&
      std::stoi(key) < problem.material_count())
    return std::stoi(key);
  throw UsageError("--truth " + spec + ": no material `" + key +
                   "` (known: " + comma_list(problem.materials) + ")");
}

MaterialId background(const Problem& problem, const std::vector<char>& named) {
  MaterialId left = outside_material;
  int count = 0;
  for (int m = 0; m < problem.material_count(); ++m)
    if (!named[m]) ++count, left = m;
  if (count == 1) return left;
  for (int m = 0; m < problem.material_count(); ++m)
    if (problem.materials[m] == "background" && !named[m]) return m;
  throw UsageError("--truth: the surfaces leave " + std::to_string(count) +
                   " materials unnamed and none is `background`; name the solid of every "
                   "material but the background");
}

// `case:NAME` or `case:NAME:SEED`.
TruthSurface named_case_truth(const Problem& problem, const std::string& spec) {
  std::string name = spec.substr(case_prefix.size());
  CaseTruthOptions options;
  if (const auto colon = name.find(':'); colon != std::string::npos) {
    const std::string seed = name.substr(colon + 1);
    name.resize(colon);
    try {
      if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument(seed);
      options.random_seed = std::stoull(seed);
    } catch (const std::logic_error&) {
      throw UsageError("--truth " + spec + ": the seed `" + seed +
                       "` is not an integer from 0 to 2^64 - 1");
    }
  }
  return case_truth(name, problem, options);
}

}  // namespace

TruthSurface read_truth(const Problem& problem, const std::vector<std::string>& specs,
                        const MemoryLimit& memory) {
  if (specs.empty()) throw UsageError("--truth needs a surface file or case:NAME");
  if (specs[0].starts_with(case_prefix)) {
    if (specs.size() > 1)
      throw UsageError("--truth " + specs[0] + " is a whole truth; give it alone");
    return named_case_truth(problem, specs[0]);
  }
  std::vector<NamedSurface> surfaces;
  std::vector<MaterialId> materials;
  std::vector<char> named(problem.material_count(), 0);
  for (const std::string& spec : specs) {
    if (spec.starts_with(case_prefix))
      throw UsageError("--truth " + spec + " is a whole truth; give it alone");
    const auto eq = spec.find('=');
    const std::string path = eq == std::string::npos ? spec : spec.substr(eq + 1);
    const std::string key =
        eq == std::string::npos ? std::filesystem::path(spec).stem().string() : spec.substr(0, eq);
    const MaterialId m = material_named(problem, key, spec);
    if (named[m])
      throw UsageError("--truth: material `" + problem.materials[m] + "` is given twice");
    named[m] = 1;
    if (problem.grid.dimension != 3)
      throw UsageError("--truth " + spec + ": surface files are truths of 3D problems only");
    surfaces.push_back({problem.materials[m], path, read_region(path, m, 3, memory)});
    materials.push_back(m);
  }
  // The partition's materials are k + 1 for surfaces[k] and 0 for the background.
  const MaterialId outside = background(problem, named);
  TruthSurface truth;
  truth.mesh = surface_partition(surfaces);
  for (Face& f : truth.mesh.faces)
    for (MaterialId* side : {&f.front, &f.back})
      *side = *side == 0 ? outside : materials[*side - 1];
  return truth;
}

}  // namespace vamir::inline api
