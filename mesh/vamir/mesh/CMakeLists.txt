# The explicit strategy: the volume-adaptive active interface (paper section 5) on the interface
# mesh.
add_library(vamir_mesh STATIC
  active_interface.cpp
  active_interface_coarsening.cpp
  active_interface_move_checks.cpp
  active_interface_state.cpp
  active_interface_sweep.cpp
  explicit_strategy.cpp
  interface_mesh.cpp
  intersection.cpp
  spatial_hash.cpp
  subdivision.cpp
  flat_patch_coarsening.cpp
)
target_include_directories(vamir_mesh PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/mesh> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vamir_mesh PUBLIC vamir_strategy vamir_topology PRIVATE vamir_geometry)
vamir_library(vamir_mesh)
