#include "vamir/openfoam/case_reader.h"

#include <algorithm>

#include "vamir/error.h"
#include "vamir/openfoam/fields.h"
#include "vamir/openfoam/phases.h"
#include "vamir/openfoam/poly_mesh.h"
#include "vamir/utf8.h"
#include "vamir/validate.h"

namespace vamir::inline openfoam {
namespace {

/// The cell fields asked for, vector names expanded into their components, checked once each;
/// with CaseFields::every, the time's field files come first and may be named again.
std::vector<std::string> field_names(const std::string& time_dir,
                                     const std::vector<std::string>& phases,
                                     const CaseReadOptions& options) {
  std::vector<std::string> names;
  if (options.field_selection == CaseFields::every) {
    std::vector<std::string> alpha_files;
    for (const std::string& phase : phases) alpha_files.push_back("alpha." + phase);
    for (const std::string& name : cell_field_files(time_dir, alpha_files))
      for (const std::string& field : expand_field_name(time_dir, name)) names.push_back(field);
  }
  const std::size_t listed = names.size();
  for (const std::string& name : options.fields)
    for (const std::string& field : expand_field_name(time_dir, name)) {
      const auto seen = std::find(names.begin(), names.end(), field);
      if (seen == names.end())
        names.push_back(field);
      else if (seen - names.begin() >= std::ptrdiff_t(listed))
        throw UsageError("the cell field '" + field + "' is asked for twice");
    }
  return names;
}

/// Copies one mesh's values into the grid's cell order.
void scatter(const std::vector<double>& values, const std::vector<CellIndex>& to,
             std::vector<double>& grid_values) {
  for (std::size_t c = 0; c < values.size(); ++c) grid_values[std::size_t(to[c])] = values[c];
}

}  // namespace

CaseRead read_case(const std::string& case_dir, const CaseReadOptions& options) {
  const CleanupOptions cleanup{options.solver_tolerance};
  if (!(cleanup.solver_tolerance >= 0 && cleanup.solver_tolerance < 0.5))
    throw UsageError("the solver tolerance must be in [0, 0.5)");
  const ChosenTime time = choose_time(case_dir, options.time, options.layout);
  const std::vector<std::string> parts = time.layout == CaseLayout::decomposed
                                             ? processor_directories(case_dir)
                                             : std::vector<std::string>{case_dir};
  std::vector<PolyMesh> meshes;
  for (const std::string& part : parts)
    meshes.push_back(read_poly_mesh(part + "/constant/polyMesh"));
  const Lattice lattice = lattice_of(meshes, options.lattice);

  CaseRead result;
  result.time = time.name;
  result.layout = time.layout;
  result.processors = time.layout == CaseLayout::decomposed ? int(parts.size()) : 0;
  Problem& problem = result.problem;
  problem.grid = make_grid(lattice.dimension, lattice.nodes, case_dir);
  const std::vector<std::string> phases = phase_names(case_dir);
  for (std::size_t i = 0; i < phases.size(); ++i) {
    check_material_name(phases[i], case_dir,
                        "the name of phase " + std::to_string(i) + " of the case's `phases` list");
    problem.materials.push_back(phases[i]);
  }
  const auto cells = std::size_t(problem.grid.cell_count());
  std::vector<std::vector<double>> fractions(phases.size(), std::vector<double>(cells));
  const std::vector<std::string> fields =
      field_names(parts.front() + "/" + time.name, phases, options);
  for (const std::string& name : fields)
    problem.fields.push_back({name, std::vector<double>(cells)});

  for (std::size_t m = 0; m < parts.size(); ++m) {
    const std::string time_dir = parts[m] + "/" + time.name;
    PhaseFractions read = read_phase_fractions(time_dir, phases, meshes[m].cell_count);
    result.cleanup += clean_fractions(read, cleanup);
    for (std::size_t p = 0; p < phases.size(); ++p)
      scatter(read.values[p], lattice.cells[m], fractions[p]);
    for (CellField& field : problem.fields)
      scatter(read_cell_field(time_dir, field.name, meshes[m].cell_count), lattice.cells[m],
              field.values);
  }
  problem.fractions = Fractions::from_dense(CellIndex(cells), int(phases.size()),
                                            [&](CellIndex c, int p) { return fractions[p][c]; });
  validate(problem, case_dir + "/" + time.name);
  return result;
}

}  // namespace vamir::openfoam
