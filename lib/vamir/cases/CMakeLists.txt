# The paper's analytic cases, with exact fractions, and the exact fractions of closed meshes.
add_library(vamir_cases STATIC
  cases.cpp
  common.cpp
  heightfield.cpp
  junction.cpp
  letter.cpp
  measure.cpp
  polytope.cpp
  spheres.cpp
  surface_fractions.cpp
  surface_fractions_nesting.cpp
  swirler.cpp
  voronoi.cpp
)
target_link_libraries(vamir_cases PUBLIC vamir_model PRIVATE vamir_geometry vamir_metric Freetype::Freetype)
vamir_library(vamir_cases)
