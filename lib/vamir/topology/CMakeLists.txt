# The topology pipeline (paper sections 3-4): subcell labels of the Seed and its blocky mesh.
add_library(vamir_topology STATIC
  case_table.cpp
  discrete_boundary.cpp
  island_bridges.cpp
  marching.cpp
  noise_floor.cpp
  seed.cpp
  seed_mesh.cpp
  subcell_placement.cpp
  vertex_labels.cpp
)
target_link_libraries(vamir_topology PUBLIC vamir_model)
vamir_library(vamir_topology)
