# `import vamir`: the facade (lib/vamir/api) as a Python extension module on NumPy arrays, built
# with pybind11 for Debian's interpreter. Without pybind11 the rest of the build is unchanged.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter, whose numpy, pybind11 and pytest packages the module and its tests use.
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "vamir: pybind11 or Python 3 not found; the Python module is not built")
  return()
endif()

pybind11_add_module(vamir_python MODULE
  src/module.cpp
  src/arrays.cpp
  src/errors.cpp
  src/interrupt.cpp
  src/problem_bindings.cpp
  src/reconstruction_bindings.cpp
  src/reconstruct_bindings.cpp
  src/score_bindings.cpp
  src/evolution_bindings.cpp
  src/truth_bindings.cpp
)
target_link_libraries(vamir_python PRIVATE vamir::vamir)
vamir_warnings(vamir_python)
# The module is `vamir`; its stub sits next to it so that type checkers find it in the build tree.
set_target_properties(vamir_python PROPERTIES OUTPUT_NAME vamir
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
configure_file(vamir.pyi ${CMAKE_CURRENT_BINARY_DIR}/vamir.pyi COPYONLY)

# Into the interpreter's site-packages under the install prefix: its platlib relative to its base
# (Debian's scheme for /usr/local adds a local/ that the default prefix already holds), so the
# default prefix /usr/local gives Debian's /usr/local/lib/python3.X/dist-packages, on sys.path.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '@', 'base': '@'}); p = p[2:]; print(p[6:] if p.startswith('local/') else p)"
  OUTPUT_VARIABLE vamir_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(VAMIR_PYTHON_INSTALL_DIR "${vamir_platlib}" CACHE PATH
  "Where cmake --install puts the Python module (relative: under CMAKE_INSTALL_PREFIX)")
install(TARGETS vamir_python LIBRARY DESTINATION ${VAMIR_PYTHON_INSTALL_DIR})
install(FILES vamir.pyi DESTINATION ${VAMIR_PYTHON_INSTALL_DIR})
