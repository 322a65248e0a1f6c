#pragma once
// What vamir.Reconstruction holds: a mesh and, when it came from vamir.reconstruct, the whole
// result (its score, trace and parameters) and the problem, so that it writes the files the CLI
// writes (api/result_files.h); when it came from a file, that file's other data arrays.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <vector>

#include "vamir/api/reconstruct.h"
#include "vamir/meshio/reconstruction_io.h"

namespace vamir::python {

namespace py = pybind11;

struct MeshObject {
  ReconstructResult result;  ///< result.reconstruction is the mesh; the rest only when `problem`
  std::shared_ptr<const Problem> problem;  ///< set when the mesh came from vamir.reconstruct
  std::vector<DataArray> face_arrays;      ///< from a file
  std::vector<DataArray> point_arrays;

  const Reconstruction& mesh() const { return result.reconstruction; }
};

/// A Python vamir.Reconstruction holding `mesh` alone.
py::object wrap_mesh(Reconstruction mesh);

/// The report of `vamir reconstruct --report` (cli/report.cpp): the score's keys, strategy,
/// iterations, the mean normal angles, seed, parameters and seconds.
py::dict reconstruct_report(const Problem& problem, const ReconstructResult& result);

/// The metric's figures under the keys of the CLI's score report (cli/report.cpp, score_json).
py::dict score_dict(const Problem& problem, const Score& score);

}  // namespace vamir::python
