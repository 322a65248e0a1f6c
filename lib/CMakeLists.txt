# The core library (docs/ARCHITECTURE.md, "Folders"): one folder, one target, one namespace.
# lib/vamir itself holds the model every module shares; each subfolder is a module whose namespace
# is an inline namespace of vamir (vamir::io::read_fractions is also vamir::read_fractions).

# Grid, fractions, problem, validation, the plain Reconstruction, atomic output.
add_library(vamir_model STATIC
  vamir/atomic_file.cpp
  vamir/budget.cpp
  vamir/output_transaction.cpp
  vamir/box_lattice.cpp
  vamir/fractions.cpp
  vamir/grid.cpp
  vamir/problem.cpp
  vamir/regular_file.cpp
  vamir/utf8.cpp
  vamir/validate.cpp
)
target_include_directories(vamir_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vamir_model PUBLIC TBB::tbb)
vamir_library(vamir_model)

# In the order of their dependencies.
add_subdirectory(vamir/geometry)
add_subdirectory(vamir/metric)
add_subdirectory(vamir/io)
add_subdirectory(vamir/meshio)
add_subdirectory(vamir/cases)
add_subdirectory(vamir/truth)
add_subdirectory(vamir/topology)
add_subdirectory(vamir/strategy)
add_subdirectory(vamir/baselines)
add_subdirectory(vamir/picture)
add_subdirectory(vamir/openfoam)
