# The classic baselines: PLIC after Youngs, an isosurface after Meredith, the discrete method of
# Anderson et al. 2008.
add_library(vamir_baselines STATIC
  discrete.cpp
  isosurface.cpp
  plic.cpp
)
target_link_libraries(vamir_baselines PUBLIC vamir_strategy PRIVATE vamir_geometry vamir_topology)
vamir_library(vamir_baselines)
