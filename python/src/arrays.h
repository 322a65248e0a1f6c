#pragma once
// NumPy arrays to and from the model: fractions (materials, [nz,] ny, nx) in vamir's cell order
// (x fastest), per-cell values shaped like the grid, and views of a reconstruction's arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "vamir/problem.h"
#include "vamir/reconstruction.h"

namespace vamir::python {

namespace py = pybind11;

/// What vamir.Problem takes besides the fractions (Python None: not given).
struct ProblemArguments {
  py::object spacing = py::none();  ///< a number or one per axis (x, y[, z]), world units
  py::object origin = py::none();   ///< a number or one per axis
  py::object names = py::none();    ///< a sequence of material names
  py::object nodes = py::none();    ///< rectilinear: node coordinates per axis (x, y[, z])
};

/// The problem of `fractions`: an array (materials, nz, ny, nx) (3D) or (materials, ny, nx)
/// (2D), or a dict name -> array (nz, ny, nx) or (ny, nx), validated as every reader validates
/// (vamir::validate, source "fractions"). The array is read in place when it holds float64.
/// \throw InputError on a shape of another rank, mismatched shapes, names or nodes that do not
/// fit, and as validate and make_grid; UsageError when nodes are given with a spacing or origin.
Problem problem_from_arrays(const py::object& fractions, const ProblemArguments& arguments);

/// The dense fractions of `problem`, shaped (materials, nz, ny, nx) or (materials, ny, nx).
py::array_t<double> dense_fractions(const Problem& problem);

/// The grid's shape for per-cell arrays: (nz, ny, nx) in 3D, (ny, nx) in 2D.
std::vector<py::ssize_t> grid_shape(const Grid& grid);

/// `values` (one per cell, cell-index order) as an array of grid_shape (a copy).
py::array_t<double> grid_array(const Grid& grid, const std::vector<double>& values);

/// Read-only views into `mesh`, kept alive by `owner`: points (N, 3) float64, faces (F, 3) (3D)
/// or (F, 2) (2D) uint32, front and back (F,) int32.
py::array points_view(const Reconstruction& mesh, py::handle owner);
py::array faces_view(const Reconstruction& mesh, py::handle owner);
py::array front_view(const Reconstruction& mesh, py::handle owner);
py::array back_view(const Reconstruction& mesh, py::handle owner);

/// A reconstruction from arrays (copies): points (N, 3) or (N, 2), faces (F, 3) or (F, 2)
/// (which sets the dimension), front and back (F,).
/// \throw UsageError on shapes that do not fit; the indices and materials are checked by the
/// metric and the writers.
Reconstruction reconstruction_from_arrays(const py::object& points, const py::object& faces,
                                          const py::object& front, const py::object& back,
                                          std::vector<std::string> names);

}  // namespace vamir::python
