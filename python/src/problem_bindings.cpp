// vamir.Problem, vamir.read, vamir.generate: problems from arrays, files and the paper's cases.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "arrays.h"
#include "bindings.h"
#include "memory_limit.h"
#include "vamir/api/problem_files.h"
#include "vamir/cases/cases.h"
#include "vamir/error.h"

namespace vamir::python {
namespace {

std::shared_ptr<Problem> make_problem(const py::object& fractions, const py::object& spacing,
                                      const py::object& origin, const py::object& names,
                                      const py::object& nodes) {
  return std::make_shared<Problem>(problem_from_arrays(
      fractions, {.spacing = spacing, .origin = origin, .names = names, .nodes = nodes}));
}

// None, one number for every axis, or one per axis (x, y[, z]); `z` fills a 2D z.
std::optional<Vec3> optional_vec3(const py::object& value, const char* name, double z) {
  if (value.is_none()) return std::nullopt;
  if (!PySequence_Check(value.ptr())) {
    const double x = value.cast<double>();
    return Vec3{x, x, x};
  }
  const auto v = value.cast<std::vector<double>>();
  if (v.size() != 2 && v.size() != 3)
    throw UsageError(std::string(name) + ": one value per axis (x, y[, z]) or one for all");
  return Vec3{v[0], v[1], v.size() == 3 ? v[2] : z};
}

std::shared_ptr<Problem> read(const std::string& path, const py::object& spacing,
                              const py::object& origin, std::optional<std::int64_t> max_memory) {
  const ReadOptions options{.spacing = optional_vec3(spacing, "spacing", 1),
                            .origin = optional_vec3(origin, "origin", 0),
                            .memory = memory_limit(max_memory)};
  py::gil_scoped_release release;
  return std::make_shared<Problem>(read_problem(path, options));
}

py::tuple node_arrays(const Problem& p) {
  py::list axes;
  for (int a = 0; a < p.grid.dimension; ++a)
    axes.append(py::array_t<double>(py::ssize_t(p.grid.nodes[a].size()), p.grid.nodes[a].data()));
  return py::tuple(axes);
}

py::array_t<double> cell_volumes(const Problem& p) {
  std::vector<double> volumes(p.grid.cell_count());
  for (CellIndex c = 0; c < p.grid.cell_count(); ++c) volumes[c] = p.grid.cell_volume(c);
  return grid_array(p.grid, volumes);
}

std::string problem_repr(const Problem& p) {
  std::string shape;
  for (const py::ssize_t n : grid_shape(p.grid))
    shape += (shape.empty() ? "" : ", ") + std::to_string(n);
  return "<vamir.Problem " + std::to_string(p.grid.dimension) + "D (" + shape + ") cells, " +
         std::to_string(p.material_count()) + " materials: " + comma_list(p.materials) + ">";
}

}  // namespace

void bind_problem(py::module_& m) {
  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem", R"doc(
Cell volume fractions on a 2D or 3D rectilinear grid, validated as every reader validates them.

Problem(fractions, *, spacing=None, origin=None, names=None, nodes=None)

fractions: an array (materials, nz, ny, nx) (3D) or (materials, ny, nx) (2D), element [m, k, j, i]
  the fraction of material m in cell (i, j, k); or a dict name -> array (nz, ny, nx) / (ny, nx).
  Fractions lie in [0, 1] and sum to 1 per cell (deviations up to 1e-6 are renormalized).
spacing, origin: the uniform grid's cell size and lowest corner, world units: one number or one
  per axis (x, y[, z]); defaults 1 and 0 (voxel units), as for .npy files.
names: material names (default material_0, material_1, ...); not with a dict.
nodes: a rectilinear grid's node coordinates per axis (x, y[, z]), strictly increasing, one more
  than the cells along the axis; not with spacing or origin.
Raises ValueError (vamir.InputError) naming the cell and the rule it breaks, as the CLI prints it.
)doc")
      .def(py::init(&make_problem), py::arg("fractions"), py::kw_only(),
           py::arg("spacing") = py::none(), py::arg("origin") = py::none(),
           py::arg("names") = py::none(), py::arg("nodes") = py::none())
      .def_property_readonly(
          "dimension", [](const Problem& p) { return p.grid.dimension; }, "2 or 3.")
      .def_property_readonly(
          "shape", [](const Problem& p) { return py::tuple(py::cast(grid_shape(p.grid))); },
          "Cells per axis as (nz, ny, nx) (3D) or (ny, nx) (2D).")
      .def_property_readonly(
          "material_names", [](const Problem& p) { return p.materials; },
          "The materials' names; a material's id indexes this list.")
      .def_property_readonly("fractions", &dense_fractions,
                             "The fractions as a new float64 array (materials, [nz,] ny, nx) "
                             "(vamir stores them sparsely, so this is a copy).")
      .def_property_readonly("nodes", &node_arrays,
                             "Node coordinates per axis (x, y[, z]), world units.")
      .def("cell_volumes", &cell_volumes,
           "Each cell's volume (area in 2D), world units, shaped like the grid.")
      .def(
          "write",
          [](const Problem& p, const std::string& path) {
            py::gil_scoped_release release;
            write_problem(p, path);
          },
          py::arg("path"),
          "Writes the problem by the path's extension (.npy, .vdb, .vtk, .vti, .vtr), "
          "atomically. Raises ValueError on a format that cannot hold it.")
      .def("__repr__", &problem_repr);

  m.def("read", &read, py::arg("path"), py::kw_only(), py::arg("spacing") = py::none(),
        py::arg("origin") = py::none(), py::arg("max_memory") = py::none(), R"doc(
Reads and validates a fraction file by its extension: .npy, .vdb, or VTK (.vtk, .vti, .vtr).
spacing and origin (one value or one per axis) apply to .npy files, which carry no grid.
max_memory: bytes reading may plan to hold, as the CLI's --max-memory; None: 80% of the
available memory. A file whose declared sizes exceed it is refused before they are allocated.
Raises ValueError (vamir.InputError) naming the file, and the cell and rule where a fraction is
wrong, or the estimate and the limit, with the message the CLI prints.)doc");

  m.def(
      "generate",
      [](const std::string& name, int res, int materials, std::uint64_t seed,
         std::optional<std::int64_t> max_memory) {
        return std::make_shared<Problem>(generate_case(name, {.resolution = res,
                                                              .materials = materials,
                                                              .random_seed = seed,
                                                              .memory = memory_limit(max_memory)}));
      },
      py::arg("case"), py::kw_only(), py::arg("res") = CaseOptions{}.resolution,
      py::arg("materials") = CaseOptions{}.materials, py::arg("seed") = CaseOptions{}.random_seed,
      py::arg("max_memory") = py::none(), R"doc(
One of the paper's analytic cases (section 6) with exact fractions, as `vamir generate`.
res: cells per axis (0: the case's default); materials: voronoi's region count (0: 8);
seed: voronoi's random sites; max_memory: as vamir.read, checked before generating.
Raises ValueError on an unknown case, listing the known ones, or when the case's estimated
memory exceeds max_memory.)doc");

  m.def("cases", &case_names, "The names of the generated cases, in a fixed order.");
  m.def("case_description", &case_description, py::arg("case"),
        "One line describing a generated case.");
}

}  // namespace vamir::python
