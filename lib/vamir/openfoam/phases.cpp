#include "vamir/openfoam/phases.h"

#include <algorithm>

#include "vamir/error.h"
#include "vamir/openfoam/fields.h"
#include "vamir/openfoam/foam_file.h"
#include "vamir/openfoam/foam_scanner.h"

namespace vamir::inline openfoam {
namespace {

/// The `phases` entry of a properties file: a list of words, or of `name { ... }` dictionaries.
std::vector<std::string> phases_entry(const std::string& path) {
  const FoamFile file = read_foam_file(path);
  Scanner s(file);
  if (!s.find_entry("phases")) return {};
  std::vector<std::string> names;
  s.expect('(', "the phases list");
  while (!s.accept(')')) {
    if (s.at_end()) s.fail("the file ends inside the phases list");
    const std::string name = s.word("a phase name");
    if (std::find(names.begin(), names.end(), name) != names.end())
      s.fail("the phases list names " + name + " twice");
    names.push_back(name);
    if (s.peek() == '{') s.skip_block("the properties of phase " + name);
  }
  return names;
}

}  // namespace

std::vector<std::string> phase_names(const std::string& case_dir) {
  std::vector<std::string> looked;
  for (const char* name : {"transportProperties", "phaseProperties"}) {
    const std::string path = case_dir + "/constant/" + name;
    looked.push_back(path);
    if (existing_foam_path(path).empty()) continue;
    std::vector<std::string> phases = phases_entry(path);
    if (phases.empty()) continue;
    if (phases.size() < 2)
      throw InputError(existing_foam_path(path) + ": the phases list names one phase (" +
                       phases.front() + "); a volume-of-fluid case has at least two");
    return phases;
  }
  throw InputError(comma_list(looked) +
                   ": no phases list (vamir reads the phases of interFoam and multiphaseInterFoam "
                   "cases)");
}

PhaseFractions read_phase_fractions(const std::string& time_dir,
                                    const std::vector<std::string>& phases, std::int64_t cells) {
  PhaseFractions f;
  f.sum_source = time_dir;
  std::vector<std::size_t> missing;
  for (std::size_t p = 0; p < phases.size(); ++p) {
    const std::string path = time_dir + "/alpha." + phases[p];
    f.names.push_back("alpha." + phases[p]);
    if (existing_foam_path(path).empty()) {
      missing.push_back(p);
      f.sources.push_back(path);
      f.values.emplace_back();
      continue;
    }
    CellValues field = read_cell_values(path, cells);
    if (field.components != 1)
      throw InputError(field.path + ": a volume fraction is a volScalarField, not a vector field");
    f.sources.push_back(field.path);
    f.values.push_back(std::move(field.values));
  }
  if (missing.size() > 1) {
    std::vector<std::string> names;
    for (const std::size_t p : missing) names.push_back(f.names[p]);
    throw InputError(time_dir + ": no " + comma_list(names) +
                     " files; every phase but one needs its alpha field");
  }
  if (missing.size() == 1) {
    const std::size_t d = missing.front();
    std::string formula = "1";
    std::vector<double> derived(std::size_t(cells), 1.0);
    for (std::size_t p = 0; p < phases.size(); ++p) {
      if (p == d) continue;
      formula += " - " + f.names[p];
      for (std::size_t c = 0; c < derived.size(); ++c) derived[c] -= f.values[p][c];
    }
    f.sources[d] += " (not written; " + formula + ")";
    f.values[d] = std::move(derived);
  }
  return f;
}

}  // namespace vamir::openfoam
