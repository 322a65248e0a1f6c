# OpenFOAM case directories as vamir problems (issue #14, item 1): its own target, so a build
# without it is the same library. Needs vamir_model (grid, problem, fractions, validate) and zlib.
if(NOT TARGET ZLIB::ZLIB)
  find_package(ZLIB REQUIRED)
endif()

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
# The top level's helpers when it has them: vamir_library adds the warnings and the alias
# vamir::openfoam; a project that has neither builds the target plainly.
if(COMMAND vamir_library)
  vamir_library(vamir_openfoam)
elseif(COMMAND vamir_warnings)
  vamir_warnings(vamir_openfoam)
endif()
