// vamir's exceptions as Python's: the message is the one the command line prints.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "vamir/error.h"

namespace vamir::python {

void bind_errors(py::module_& m) {
  // Bad input data (a malformed or truncated file, fractions breaking a rule): the CLI's exit 1.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  // A bad parameter value or unknown name: the CLI's exit 2.
  py::register_exception<UsageError>(m, "UsageError", PyExc_ValueError);
  // A run stopped by its cancellation flag outside an interruptible call: as Ctrl-C.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace vamir::python
