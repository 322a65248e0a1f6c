# Pictures (PNG): 2D reconstructions as the paper's Fig. 6, fraction slices, headless 3D views,
# convergence plots and the comparison's bar chart.
add_library(vamir_picture STATIC
  chart.cpp
  fraction_picture.cpp
  mesh_picture.cpp
  picture.cpp
  plot.cpp
  render3d.cpp
)
target_link_libraries(vamir_picture PUBLIC vamir_model PRIVATE PNG::PNG Freetype::Freetype)
vamir_library(vamir_picture)
