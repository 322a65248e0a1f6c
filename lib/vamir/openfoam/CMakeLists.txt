# OpenFOAM case directories as vamir problems: a module of its own, so the rest of the library
# does not depend on it.
add_library(vamir_openfoam STATIC
  case_layout.cpp
  case_reader.cpp
  cleanup.cpp
  fields.cpp
  foam_file.cpp
  foam_lists.cpp
  foam_scanner.cpp
  lattice.cpp
  phases.cpp
  poly_mesh.cpp
)
target_link_libraries(vamir_openfoam PUBLIC vamir_model PRIVATE ZLIB::ZLIB)
vamir_library(vamir_openfoam)
