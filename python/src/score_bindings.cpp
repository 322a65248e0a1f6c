// vamir.score: the metric (metric/score.h) of a mesh against a problem, under the keys of the
// CLI's report, with the per-cell volumes and errors on request.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "mesh_object.h"
#include "vamir/metric/score.h"

namespace vamir::python {
namespace {

// Volumes (materials, [nz,] ny, nx), world units, from the metric's sparse table.
py::array_t<double> volume_array(const Problem& problem, const RegionVolumes& volumes) {
  std::vector<py::ssize_t> shape = grid_shape(problem.grid);
  shape.insert(shape.begin(), problem.material_count());
  py::array_t<double> out(shape);
  double* data = out.mutable_data();
  const CellIndex cells = problem.grid.cell_count();
  std::fill(data, data + cells * problem.material_count(), 0.0);
  for (CellIndex c = 0; c < cells; ++c)
    for (const MaterialFraction& v : volumes.cell(c))
      if (v.material < problem.material_count()) data[v.material * cells + c] = v.fraction;
  return out;
}

py::dict score_mesh(const Problem& problem, const MeshObject& mesh, bool per_cell) {
  Score s;
  RegionVolumes volumes;
  {
    py::gil_scoped_release release;
    volumes = region_volumes(problem.grid, mesh.mesh());
    s = score(problem, mesh.mesh(), volumes);
  }
  py::dict d = score_dict(problem, s);
  if (per_cell) {
    d["volumes"] = volume_array(problem, volumes);
    d["cell_error"] = grid_array(problem.grid, s.cell_error);
  }
  return d;
}

}  // namespace

py::dict score_dict(const Problem& problem, const Score& score) {
  py::dict d;
  d["e_mixed"] = score.e_mixed;
  d["e_max"] = score.e_max;
  d["e_all"] = score.e_all;
  d["partition_defect"] = score.partition_defect;
  d["open_edges"] = score.open_edges;
  d["crack_measure"] = score.crack_measure;
  d["mixed_cells"] = score.mixed_cells;
  d["faces"] = score.faces;
  d["vertices"] = score.vertices;
  py::list materials;
  for (std::size_t m = 0; m < score.materials.size(); ++m) {
    py::dict material;
    material["name"] = m < problem.materials.size() ? problem.materials[m] : std::to_string(m);
    material["reconstructed_volume"] = score.materials[m].reconstructed;
    material["given_volume"] = score.materials[m].given;
    materials.append(material);
  }
  d["materials"] = materials;
  return d;
}

void bind_score(py::module_& m) {
  m.def("score", &score_mesh, py::arg("problem"), py::arg("mesh"), py::kw_only(),
        py::arg("per_cell") = false, R"doc(
The metric of `mesh` against `problem`'s fractions, from the mesh's faces alone (exact per-cell
volumes of its closed regions), as `vamir score --json` reports it: e_mixed (the paper's E, mean
over mixed cells of the max error), e_max, e_all, partition_defect, open_edges, crack_measure,
mixed_cells, faces, vertices, materials (name, reconstructed_volume, given_volume), all in
fraction units or world units.

per_cell=True adds `volumes`, each material's reconstructed volume in each cell (world units,
shaped (materials, [nz,] ny, nx) as the fractions), and `cell_error`, each cell's
max_i |reconstructed - given fraction| (shaped like the grid).
Raises ValueError when the mesh's dimension or materials do not fit the problem.)doc");
}

}  // namespace vamir::python
