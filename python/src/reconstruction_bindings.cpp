// vamir.Reconstruction and vamir.read_reconstruction: interface meshes as NumPy views, their
// files, and meshio meshes.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "memory_limit.h"
#include "mesh_object.h"
#include "vamir/api/result_files.h"

namespace vamir::python {
namespace {

py::dict data_arrays(const std::vector<DataArray>& arrays) {
  py::dict d;
  for (const DataArray& a : arrays)
    d[py::str(a.name)] = py::array_t<double>(py::ssize_t(a.values.size()), a.values.data());
  return d;
}

std::shared_ptr<MeshObject> read_mesh(const std::string& path,
                                      std::optional<std::int64_t> max_memory) {
  const MemoryLimit memory = memory_limit(max_memory);
  auto object = std::make_shared<MeshObject>();
  {
    py::gil_scoped_release release;
    ReconstructionFile file = read_reconstruction_file(path, memory);
    object->result.reconstruction = std::move(file.reconstruction);
    object->face_arrays = std::move(file.face_arrays);
    object->point_arrays = std::move(file.point_arrays);
  }
  return object;
}

std::shared_ptr<MeshObject> mesh_from_arrays(const py::object& points, const py::object& faces,
                                             const py::object& front, const py::object& back,
                                             std::vector<std::string> names) {
  auto object = std::make_shared<MeshObject>();
  object->result.reconstruction =
      reconstruction_from_arrays(points, faces, front, back, std::move(names));
  return object;
}

void write_mesh(const MeshObject& o, const std::string& path,
                const std::vector<std::string>& fields) {
  py::gil_scoped_release release;
  if (o.problem) {
    write_result(*o.problem, o.result, path, {.fields = fields});
    return;
  }
  if (!fields.empty())
    throw UsageError(
        "fields are interpolated from a problem: only a mesh from "
        "vamir.reconstruct carries one");
  write_reconstruction(o.mesh(), path,
                       {.face_arrays = o.face_arrays, .point_arrays = o.point_arrays});
}

// meshio's Mesh: triangles (3D) or lines (2D), the materials as cell data.
py::object to_meshio(py::object self) {
  const MeshObject& o = self.cast<const MeshObject&>();
  const py::module_ meshio = py::module_::import("meshio");
  const py::module_ np = py::module_::import("numpy");
  const py::object faces = np.attr("array")(faces_view(o.mesh(), self), "int64");
  py::list cells;
  cells.append(py::make_tuple(o.mesh().dimension == 3 ? "triangle" : "line", faces));
  py::dict cell_data;
  // One list per cell block; meshio converts its items in place.
  const auto block = [](py::object values) {
    py::list list;
    list.append(values);
    return list;
  };
  cell_data["front_material"] = block(np.attr("array")(front_view(o.mesh(), self)));
  cell_data["back_material"] = block(np.attr("array")(back_view(o.mesh(), self)));
  for (const auto& [name, values] : data_arrays(o.face_arrays))
    cell_data[name] = block(py::reinterpret_borrow<py::object>(values));
  return meshio.attr("Mesh")(np.attr("array")(points_view(o.mesh(), self)), cells,
                             py::arg("point_data") = data_arrays(o.point_arrays),
                             py::arg("cell_data") = cell_data);
}

std::string mesh_repr(const MeshObject& o) {
  return "<vamir.Reconstruction " + std::to_string(o.mesh().dimension) + "D, " +
         std::to_string(o.mesh().points.size()) + " points, " +
         std::to_string(o.mesh().faces.size()) + " faces>";
}

}  // namespace

py::object wrap_mesh(Reconstruction mesh) {
  auto object = std::make_shared<MeshObject>();
  object->result.reconstruction = std::move(mesh);
  return py::cast(object);
}

void bind_reconstruction(py::module_& m) {
  py::class_<MeshObject, std::shared_ptr<MeshObject>>(m, "Reconstruction", R"doc(
A multi-material interface mesh in world units: triangles (3D) or segments (2D), each with the
material on its front (the side its normal points to) and on its back; -1 is the outside.

Reconstruction(points, faces, front, back, material_names=[]) builds one from arrays (copies),
e.g. to score another tool's mesh with vamir.score. The array properties are read-only views.
)doc")
      .def(py::init(&mesh_from_arrays), py::arg("points"), py::arg("faces"), py::arg("front"),
           py::arg("back"), py::arg("material_names") = std::vector<std::string>{})
      .def_property_readonly("dimension", [](const MeshObject& o) { return o.mesh().dimension; })
      .def_property_readonly(
          "points",
          [](py::object self) { return points_view(self.cast<const MeshObject&>().mesh(), self); },
          "(N, 3) float64, world units (z = 0 in 2D); a read-only view.")
      .def_property_readonly(
          "faces",
          [](py::object self) { return faces_view(self.cast<const MeshObject&>().mesh(), self); },
          "(F, 3) (triangles, 3D) or (F, 2) (segments, 2D) uint32 point indices; a view.")
      .def_property_readonly(
          "front",
          [](py::object self) { return front_view(self.cast<const MeshObject&>().mesh(), self); },
          "(F,) int32: each face's material on its normal's side (-1: outside); a view.")
      .def_property_readonly(
          "back",
          [](py::object self) { return back_view(self.cast<const MeshObject&>().mesh(), self); },
          "(F,) int32: each face's material on the other side; a view.")
      .def_property_readonly("material_names",
                             [](const MeshObject& o) { return o.mesh().materials; })
      .def_property_readonly(
          "face_data", [](const MeshObject& o) { return data_arrays(o.face_arrays); },
          "The file's other per-face arrays (name -> array); empty otherwise.")
      .def_property_readonly(
          "point_data", [](const MeshObject& o) { return data_arrays(o.point_arrays); },
          "The file's other per-point arrays (name -> array).")
      .def_property_readonly(
          "report",
          [](const MeshObject& o) -> py::object {
            if (!o.problem) return py::none();
            return reconstruct_report(*o.problem, o.result);
          },
          "From vamir.reconstruct: the report of `vamir reconstruct --report` (every figure "
          "from the metric); None otherwise.")
      .def_property_readonly(
          "trace",
          [](const MeshObject& o) {
            py::list trace;
            for (const TracePoint& t : o.result.trace)
              trace.append(py::make_tuple(t.sweep, t.error));
            return trace;
          },
          "From vamir.reconstruct: (sweep, the strategy's own error estimate) per sweep.")
      .def("write", &write_mesh, py::arg("path"), py::arg("fields") = std::vector<std::string>{},
           R"doc(
Writes the mesh by the path's extension (.vtk, .vtp, .ply, .obj; from vamir.reconstruct also
.png), atomically. A mesh from vamir.reconstruct is written as the CLI writes it (with each
face's cell_error, and `fields`, cell fields of the problem interpolated onto the points).)doc")
      .def("to_meshio", &to_meshio,
           "A meshio.Mesh (triangles or lines; front_material, back_material and the file's "
           "arrays as cell data). Needs the meshio package.")
      .def("__repr__", &mesh_repr);

  m.def("read_reconstruction", &read_mesh, py::arg("path"), py::kw_only(),
        py::arg("max_memory") = py::none(), R"doc(
Reads a reconstruction file (.vtk, .vtp, .ply, .obj with front_material and back_material).
max_memory: as vamir.read; the file's size and declared sizes (counts, and in .vtp each binary
array's decoded or zlib-decompressed size) are checked against it before they are allocated.
Raises ValueError (vamir.InputError) naming the file when it is truncated or malformed, or the
estimate and the limit when reading it would exceed max_memory.)doc");
}

}  // namespace vamir::python
