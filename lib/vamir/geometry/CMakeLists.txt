# Exact geometry: clipping simplices and polyhedra against the grid's cells.
add_library(vamir_geometry STATIC
  clip.cpp
  polyhedral_complex.cpp
)
target_link_libraries(vamir_geometry PUBLIC vamir_model)
vamir_library(vamir_geometry)
