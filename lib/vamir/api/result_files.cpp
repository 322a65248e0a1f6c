#include "vamir/api/result_files.h"

#include <iomanip>

#include "vamir/api/problem_files.h"
#include "vamir/atomic_file.h"
#include "vamir/error.h"
#include "vamir/meshio/field_interpolation.h"
#include "vamir/meshio/reconstruction_io.h"
#include "vamir/picture/picture.h"
#include "vamir/picture/render3d.h"

namespace vamir::inline api {

void check_result_path(const std::string& path, const ResultFileOptions& options,
                       const Problem* problem) {
  const std::string ext = lower_extension(path);
  if (ext != ".vtk" && ext != ".vtp" && ext != ".ply" && ext != ".obj" && ext != ".png")
    throw UsageError(
        "-o " + path + ": " +
        (ext.empty() ? "no extension to name the format" : "unknown output format '" + ext + "'") +
        " (known: .vtk, .vtp, .ply, .obj, .png)");
  const std::vector<std::string>& fields = options.fields;
  if (!fields.empty() && (ext == ".obj" || ext == ".png"))
    throw UsageError("--fields needs a mesh format that carries point data (.vtk, .vtp, .ply)");
  for (std::size_t i = 0; i < fields.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (fields[i] == fields[j]) throw UsageError("--fields names '" + fields[i] + "' twice");
  if (problem && !fields.empty()) {
    // Unknown field names fail here, before the evolution's minutes are spent.
    Reconstruction empty;
    empty.dimension = problem->grid.dimension;
    interpolate_fields(*problem, empty, fields);
  }
}

void write_result(const Problem& problem, const ReconstructResult& result, const std::string& path,
                  const ResultFileOptions& options) {
  check_result_path(path, options);
  const Reconstruction& mesh = result.reconstruction;
  if (lower_extension(path) == ".png") {
    if (mesh.dimension == 2)
      write_picture_2d(problem, mesh, path);
    else
      write_png(render_3d(mesh), path);
    return;
  }
  MeshWriteOptions mesh_options;
  if (lower_extension(path) != ".obj") {
    mesh_options.face_arrays.push_back(
        {"cell_error", face_cell_values(problem.grid, mesh, result.score.cell_error)});
    mesh_options.point_arrays = interpolate_fields(problem, mesh, options.fields);
  }
  write_reconstruction(mesh, path, mesh_options);
}

void write_trace(const std::vector<TracePoint>& trace, const std::string& path) {
  write_atomically(path, [&](std::ostream& out) {
    out << "sweep,estimated_error\n" << std::setprecision(17);
    for (const TracePoint& t : trace) out << t.sweep << ',' << t.error << '\n';
  });
}

}  // namespace vamir::api
