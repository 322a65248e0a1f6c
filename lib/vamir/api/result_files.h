#pragma once
// A reconstruction's output file, by the path's extension: a mesh (.vtk, .vtp, .ply with each
// face's cell error and the requested cell fields on the points; .obj geometry only) or a .png
// picture (2D as the paper's Fig. 6, 3D as a headless view coloured by material).
#include <string>
#include <vector>

#include "vamir/api/reconstruct.h"
#include "vamir/problem.h"

namespace vamir::inline api {

struct ResultFileOptions {
  /// Cell fields of the problem interpolated onto the mesh's points (meshio/field_interpolation.h).
  std::vector<std::string> fields;
};

/// Fails fast, before any run, on an output that write_result would refuse: an unknown
/// extension, fields for a format without point data, a field named twice, or a field the
/// problem does not have (when `problem` is given).
/// \throw UsageError, InputError for an unknown field name.
void check_result_path(const std::string& path, const ResultFileOptions& options = {},
                       const Problem* problem = nullptr);

/// Writes `result`'s mesh to `path` atomically (a failure leaves no file and an existing one
/// intact). \throw as check_result_path, InputError when the file cannot be written.
void write_result(const Problem& problem, const ReconstructResult& result, const std::string& path,
                  const ResultFileOptions& options = {});

/// Writes the strategy's convergence trace as CSV (`sweep,estimated_error`, full precision),
/// atomically. \throw InputError when the file cannot be written.
void write_trace(const std::vector<TracePoint>& trace, const std::string& path);

}  // namespace vamir::api
