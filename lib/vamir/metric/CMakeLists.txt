# The metric: exact per-cell, per-material volumes of a reconstruction and the errors against the
# fractions.
add_library(vamir_metric STATIC
  interface_mismatch.cpp
  mean_normal_angle.cpp
  open_boundary.cpp
  reconstruction_check.cpp
  region_volumes.cpp
  score.cpp
)
target_link_libraries(vamir_metric PUBLIC vamir_model PRIVATE vamir_geometry)
vamir_library(vamir_metric)
