#pragma once
// The parts of the `vamir` Python module, one per concept of the facade; module.cpp calls them
// in this order, so that every type is registered before a later part's signatures name it.
#include <pybind11/pybind11.h>

namespace vamir::python {

namespace py = pybind11;

void bind_errors(py::module_& m);          ///< errors.cpp
void bind_problem(py::module_& m);         ///< problem_bindings.cpp
void bind_reconstruction(py::module_& m);  ///< reconstruction_bindings.cpp
void bind_score(py::module_& m);           ///< score_bindings.cpp
void bind_reconstruct(py::module_& m);     ///< reconstruct_bindings.cpp
void bind_evolution(py::module_& m);       ///< evolution_bindings.cpp
void bind_truth(py::module_& m);           ///< truth_bindings.cpp

}  // namespace vamir::python
