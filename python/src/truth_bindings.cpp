// vamir.truth_distance: the distance from a mesh's interfaces to the true surface and back
// (truth/interface_distance.h), under the keys of the CLI's `truth` report section.
#include <pybind11/stl.h>

#include "bindings.h"
#include "memory_limit.h"
#include "mesh_object.h"
#include "vamir/api/truth_files.h"
#include "vamir/truth/interface_distance.h"

namespace vamir::python {
namespace {

py::dict figures_dict(const DistanceFigures& f, double cell_width) {
  py::dict d;
  d["mean"] = f.mean;
  d["p95"] = f.p95;
  d["max"] = f.max;
  d["mean_cells"] = f.mean / cell_width;
  d["p95_cells"] = f.p95 / cell_width;
  d["max_cells"] = f.max / cell_width;
  return d;
}

py::dict pair_dict(const Problem& problem, const PairDistance& p, double cell_width) {
  py::dict d;
  if (p.pair.first != outside_material)
    d["materials"] =
        py::make_tuple(problem.materials.at(p.pair.first), problem.materials.at(p.pair.second));
  d["reconstructed_area"] = p.reconstructed_area;
  d["true_area"] = p.true_area;
  d["matched"] = p.matched;
  d["samples"] = p.samples;
  d["to_truth"] = figures_dict(p.to_truth, cell_width);
  d["from_truth"] = figures_dict(p.from_truth, cell_width);
  d["two_sided"] = figures_dict(p.two_sided, cell_width);
  return d;
}

py::dict truth_distance(const Problem& problem, const MeshObject& mesh,
                        const std::vector<std::string>& truth, double samples_per_cell,
                        std::optional<std::int64_t> max_memory) {
  const DistanceOptions options{.samples_per_cell = samples_per_cell};
  const MemoryLimit memory = memory_limit(max_memory);
  InterfaceDistance d;
  {
    py::gil_scoped_release release;
    d = interface_distance(problem.grid, mesh.mesh(), read_truth(problem, truth, memory), options);
  }
  py::dict out;
  out["cell_width"] = d.cell_width;
  out["spacing"] = d.spacing;
  out["samples_per_cell"] = samples_per_cell;
  out["unmatched_reconstructed_area"] = d.unmatched_reconstructed_area;
  out["unmatched_true_area"] = d.unmatched_true_area;
  out["all"] = pair_dict(problem, d.all, d.cell_width);
  py::list pairs;
  for (const PairDistance& p : d.pairs) pairs.append(pair_dict(problem, p, d.cell_width));
  out["pairs"] = pairs;
  return out;
}

}  // namespace

void bind_truth(py::module_& m) {
  m.def("truth_distance", &truth_distance, py::arg("problem"), py::arg("mesh"), py::arg("truth"),
        py::kw_only(), py::arg("samples_per_cell") = DistanceOptions{}.samples_per_cell,
        py::arg("max_memory") = py::none(), R"doc(
The distance from `mesh`'s interfaces to the true surface and back, per material pair, as the
`truth` section of `vamir score --truth ... --json`: cell_width, spacing, samples_per_cell,
unmatched areas, `all` (every matched pair pooled) and `pairs`, each with to_truth, from_truth
and two_sided {mean, p95, max} in world units and {mean, p95, max}_cells in cell widths.
`truth` lists the specs of --truth: ["case:NAME"] (a generated case's exact model), or closed
surface files, "FILE" (the material named after its stem) or "MATERIAL=FILE".
max_memory: as vamir.read_reconstruction, for each surface file.
Raises ValueError on an unknown case or material, or a surface that cannot be read or whose
declared sizes exceed max_memory.)doc");
}

}  // namespace vamir::python
