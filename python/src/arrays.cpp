#include "arrays.h"

#include <pybind11/stl.h>

#include <array>
#include <cstdint>

#include "vamir/error.h"
#include "vamir/validate.h"

namespace vamir::python {
namespace {

// Problems made from arrays are named so in messages, as a reader names its file.
const std::string source = "fractions";

using Dense = py::array_t<double, py::array::forcecast>;

// One material's fractions: its data and byte strides along k, j, i (k unused in 2D).
struct Plane {
  const char* data = nullptr;
  std::array<py::ssize_t, 3> strides{};
};

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) text += (d ? ", " : "") + std::to_string(a.shape(d));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

Dense as_dense(const py::handle& value, const std::string& what) {
  Dense a = Dense::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw InputError(source + ": " + what + " is not an array of numbers");
  }
  return a;
}

// Planes of an array (materials, [nz,] ny, nx); `cells` gets (nx, ny, nz).
std::vector<Plane> planes_of_array(const Dense& a, int& dimension, CellCoord& cells) {
  if (a.ndim() != 3 && a.ndim() != 4)
    throw InputError(source + ": an array of shape " + shape_text(a) +
                     " is neither (materials, ny, nx) (2D) nor (materials, nz, ny, nx) (3D)");
  dimension = int(a.ndim()) - 1;
  const int last = int(a.ndim()) - 1;
  cells = {int(a.shape(last)), int(a.shape(last - 1)), dimension == 3 ? int(a.shape(1)) : 1};
  std::vector<Plane> planes;
  const auto* base = reinterpret_cast<const char*>(a.data());
  for (py::ssize_t m = 0; m < a.shape(0); ++m)
    planes.push_back({base + m * a.strides(0),
                      {dimension == 3 ? a.strides(1) : 0, a.strides(last - 1), a.strides(last)}});
  return planes;
}

// Planes of a dict name -> array ([nz,] ny, nx), all of one shape; `kept` holds the arrays.
std::vector<Plane> planes_of_dict(const py::dict& d, std::vector<Dense>& kept,
                                  std::vector<std::string>& names, int& dimension,
                                  CellCoord& cells) {
  if (d.empty()) throw InputError(source + ": no materials");
  std::vector<Plane> planes;
  for (const auto& [key, value] : d) {
    const std::string name = py::str(key);
    Dense a = as_dense(value, "material '" + name + "'");
    if (a.ndim() != 2 && a.ndim() != 3)
      throw InputError(source + ": material '" + name + "' has shape " + shape_text(a) +
                       ", neither (ny, nx) (2D) nor (nz, ny, nx) (3D)");
    if (!kept.empty() && (a.ndim() != kept[0].ndim() ||
                          !std::equal(a.shape(), a.shape() + a.ndim(), kept[0].shape())))
      throw InputError(source + ": material '" + name + "' has shape " + shape_text(a) +
                       ", material '" + names[0] + "' " + shape_text(kept[0]));
    dimension = int(a.ndim());
    const int last = int(a.ndim()) - 1;
    cells = {int(a.shape(last)), int(a.shape(last - 1)), dimension == 3 ? int(a.shape(0)) : 1};
    planes.push_back({reinterpret_cast<const char*>(a.data()),
                      {dimension == 3 ? a.strides(0) : 0, a.strides(last - 1), a.strides(last)}});
    names.push_back(name);
    kept.push_back(std::move(a));
  }
  return planes;
}

// A number for every axis, or one number for all; `fallback` when None.
Vec3 per_axis(const py::object& value, int dimension, double fallback, const char* name) {
  Vec3 v{fallback, fallback, fallback};
  if (value.is_none()) return v;
  if (py::isinstance<py::str>(value) || !PySequence_Check(value.ptr())) {
    const double x = value.cast<double>();
    return {x, x, x};
  }
  const auto items = value.cast<std::vector<double>>();
  if (int(items.size()) != dimension)
    throw UsageError(std::string(name) + ": " + std::to_string(items.size()) + " values for a " +
                     std::to_string(dimension) + "D grid (one per axis x, y" +
                     (dimension == 3 ? ", z)" : ")"));
  for (int a = 0; a < dimension; ++a) v[a] = items[a];
  return v;
}

Grid rectilinear_grid(const ProblemArguments& args, int dimension, const CellCoord& cells) {
  if (!args.spacing.is_none() || !args.origin.is_none())
    throw UsageError("nodes give the grid's coordinates; leave spacing and origin unset");
  const auto axes = args.nodes.cast<std::vector<py::object>>();
  if (int(axes.size()) != dimension)
    throw InputError("nodes: " + std::to_string(axes.size()) + " axes for a " +
                     std::to_string(dimension) + "D grid (x, y" + (dimension == 3 ? ", z)" : ")"));
  std::array<std::vector<double>, 3> nodes;
  for (int a = 0; a < dimension; ++a) {
    nodes[a] = axes[a].cast<std::vector<double>>();
    if (int(nodes[a].size()) != cells[a] + 1)
      throw InputError("nodes: " + std::to_string(nodes[a].size()) + " coordinates along " +
                       std::string(1, char('x' + a)) + " for " + std::to_string(cells[a]) +
                       " cells; the rule is one more coordinate than cells");
  }
  return make_grid(dimension, std::move(nodes), "nodes");
}

std::vector<std::string> material_names(const py::object& names, std::size_t count) {
  std::vector<std::string> result;
  if (names.is_none()) {
    for (std::size_t m = 0; m < count; ++m) result.push_back("material_" + std::to_string(m));
    return result;
  }
  result = names.cast<std::vector<std::string>>();
  if (result.size() != count)
    throw InputError(source + ": " + std::to_string(result.size()) + " names for " +
                     std::to_string(count) + " materials");
  return result;
}

}  // namespace

Problem problem_from_arrays(const py::object& fractions, const ProblemArguments& args) {
  int dimension = 3;
  CellCoord cells{};
  std::vector<Dense> kept;
  std::vector<std::string> names;
  std::vector<Plane> planes;
  if (py::isinstance<py::dict>(fractions)) {
    if (!args.names.is_none()) throw UsageError("a dict of fractions names its materials itself");
    planes = planes_of_dict(fractions.cast<py::dict>(), kept, names, dimension, cells);
  } else {
    kept.push_back(as_dense(fractions, "the fractions"));
    planes = planes_of_array(kept[0], dimension, cells);
    names = material_names(args.names, planes.size());
  }
  Problem problem;
  problem.grid =
      args.nodes.is_none()
          ? make_uniform_grid(dimension, cells, per_axis(args.origin, dimension, 0, "origin"),
                              per_axis(args.spacing, dimension, 1, "spacing"))
          : rectilinear_grid(args, dimension, cells);
  problem.materials = std::move(names);
  const CellIndex nx = cells[0], ny = cells[1];
  problem.fractions =
      Fractions::from_dense(problem.grid.cell_count(), int(planes.size()), [&](CellIndex c, int m) {
        const Plane& p = planes[m];
        const CellIndex i = c % nx, j = (c / nx) % ny, k = c / (nx * ny);
        return *reinterpret_cast<const double*>(p.data + k * p.strides[0] + j * p.strides[1] +
                                                i * p.strides[2]);
      });
  validate(problem, source);
  return problem;
}

std::vector<py::ssize_t> grid_shape(const Grid& grid) {
  const CellCoord n = grid.cells();
  if (grid.dimension == 3) return {n[2], n[1], n[0]};
  return {n[1], n[0]};
}

py::array_t<double> dense_fractions(const Problem& problem) {
  std::vector<py::ssize_t> shape = grid_shape(problem.grid);
  shape.insert(shape.begin(), problem.material_count());
  py::array_t<double> out(shape);
  double* data = out.mutable_data();
  const CellIndex cells = problem.grid.cell_count();
  std::fill(data, data + cells * problem.material_count(), 0.0);
  for (CellIndex c = 0; c < cells; ++c)
    for (const MaterialFraction& f : problem.fractions.cell(c))
      data[f.material * cells + c] = f.fraction;
  return out;
}

py::array_t<double> grid_array(const Grid& grid, const std::vector<double>& values) {
  py::array_t<double> out(grid_shape(grid));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

namespace {

py::array read_only(py::array a) {
  a.attr("flags").attr("writeable") = false;
  return a;
}

static_assert(sizeof(Vec3) == 3 * sizeof(double), "points are viewed as (N, 3) doubles");

}  // namespace

py::array points_view(const Reconstruction& mesh, py::handle owner) {
  const auto n = py::ssize_t(mesh.points.size());
  return read_only(py::array(py::dtype::of<double>(), {n, py::ssize_t(3)},
                             {py::ssize_t(sizeof(Vec3)), py::ssize_t(sizeof(double))},
                             n ? &mesh.points[0].x : nullptr, owner));
}

py::array faces_view(const Reconstruction& mesh, py::handle owner) {
  const auto n = py::ssize_t(mesh.faces.size());
  const py::ssize_t corners = mesh.dimension == 3 ? 3 : 2;
  return read_only(py::array(py::dtype::of<std::uint32_t>(), {n, corners},
                             {py::ssize_t(sizeof(Face)), py::ssize_t(sizeof(std::uint32_t))},
                             n ? mesh.faces[0].vertex.data() : nullptr, owner));
}

py::array front_view(const Reconstruction& mesh, py::handle owner) {
  const auto n = py::ssize_t(mesh.faces.size());
  return read_only(py::array(py::dtype::of<MaterialId>(), {n}, {py::ssize_t(sizeof(Face))},
                             n ? &mesh.faces[0].front : nullptr, owner));
}

py::array back_view(const Reconstruction& mesh, py::handle owner) {
  const auto n = py::ssize_t(mesh.faces.size());
  return read_only(py::array(py::dtype::of<MaterialId>(), {n}, {py::ssize_t(sizeof(Face))},
                             n ? &mesh.faces[0].back : nullptr, owner));
}

Reconstruction reconstruction_from_arrays(const py::object& points, const py::object& faces,
                                          const py::object& front, const py::object& back,
                                          std::vector<std::string> names) {
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  using Ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
  const Doubles p = Doubles::ensure(points);
  const Ints f = Ints::ensure(faces), fr = Ints::ensure(front), bk = Ints::ensure(back);
  if (!p || !f || !fr || !bk) {
    PyErr_Clear();
    throw UsageError("Reconstruction: points, faces, front and back must be numeric arrays");
  }
  if (p.ndim() != 2 || (p.shape(1) != 2 && p.shape(1) != 3))
    throw UsageError("Reconstruction: points must have shape (N, 3) or (N, 2), not " +
                     shape_text(p));
  if (f.ndim() != 2 || (f.shape(1) != 2 && f.shape(1) != 3))
    throw UsageError(
        "Reconstruction: faces must have shape (F, 3) (triangles) or (F, 2) "
        "(segments), not " +
        shape_text(f));
  const py::ssize_t n = f.shape(0);
  if (fr.ndim() != 1 || bk.ndim() != 1 || fr.shape(0) != n || bk.shape(0) != n)
    throw UsageError("Reconstruction: front and back must have shape (" + std::to_string(n) +
                     ",), one material per face");
  Reconstruction r;
  r.dimension = f.shape(1) == 3 ? 3 : 2;
  r.materials = std::move(names);
  const auto pa = p.unchecked<2>();
  for (py::ssize_t i = 0; i < p.shape(0); ++i)
    r.points.push_back({pa(i, 0), pa(i, 1), p.shape(1) == 3 ? pa(i, 2) : 0.0});
  const auto fa = f.unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    Face face;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t v = fa(i, std::min<py::ssize_t>(k, f.shape(1) - 1));
      if (v < 0 || v >= py::ssize_t(r.points.size()))
        throw UsageError("Reconstruction: face " + std::to_string(i) + " names point " +
                         std::to_string(v) + " of " + std::to_string(r.points.size()));
      face.vertex[k] = std::uint32_t(v);
    }
    face.front = MaterialId(fr.at(i));
    face.back = MaterialId(bk.at(i));
    r.faces.push_back(face);
  }
  return r;
}

}  // namespace vamir::python
