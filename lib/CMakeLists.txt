# The core, depending on TBB only (DESIGN: "Folders"). It is built as a few internal libraries,
# one per concern, joined into the one target vamir::core.

# Grid, fractions, problem, validation, atomic output.
add_library(vamir_model STATIC
  vamir/atomic_file.cpp
  vamir/fractions.cpp
  vamir/grid.cpp
  vamir/problem.cpp
  vamir/validate.cpp
)
target_include_directories(vamir_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vamir_model PUBLIC TBB::tbb)
vamir_warnings(vamir_model)

# Exact clipping and the metric.
add_library(vamir_geometry STATIC
  vamir/clip.cpp
  vamir/score.cpp
)
target_link_libraries(vamir_geometry PUBLIC vamir_model)
vamir_warnings(vamir_geometry)

# Fraction files and reconstruction files.
add_library(vamir_io STATIC
  vamir/base64.cpp
  vamir/field_interpolation.cpp
  vamir/fraction_io.cpp
  vamir/mesh_scanner.cpp
  vamir/npy_io.cpp
  vamir/polydata_ply.cpp
  vamir/polydata_surface.cpp
  vamir/polydata_vtk.cpp
  vamir/polydata_vtp.cpp
  vamir/reconstruction_io.cpp
  vamir/vtk_dataset.cpp
  vamir/vtk_legacy.cpp
  vamir/vtk_xml.cpp
  vamir/xml.cpp
)
target_link_libraries(vamir_io PUBLIC vamir_model PRIVATE ZLIB::ZLIB)
vamir_warnings(vamir_io)

# The paper's analytic cases.
add_library(vamir_cases STATIC
  vamir/cases.cpp
  vamir/cases_common.cpp
  vamir/cases_heightfield.cpp
  vamir/cases_junction.cpp
  vamir/cases_letter.cpp
  vamir/cases_measure.cpp
  vamir/cases_polytope.cpp
  vamir/cases_spheres.cpp
  vamir/cases_swirler.cpp
  vamir/cases_voronoi.cpp
)
target_link_libraries(vamir_cases PUBLIC vamir_model vamir_geometry PRIVATE Freetype::Freetype)
vamir_warnings(vamir_cases)

# The topology pipeline and the Seed.
add_library(vamir_topology STATIC
  vamir/case_table.cpp
  vamir/discrete_boundary.cpp
  vamir/marching.cpp
  vamir/seed.cpp
  vamir/subcell_placement.cpp
  vamir/vertex_labels.cpp
)
target_link_libraries(vamir_topology PUBLIC vamir_model)
vamir_warnings(vamir_topology)

# The strategy interface and its registry.
add_library(vamir_strategy STATIC
  vamir/strategy.cpp
)
target_link_libraries(vamir_strategy PUBLIC vamir_model vamir_geometry vamir_topology)
vamir_warnings(vamir_strategy)

# The classic baselines (PLIC after Youngs, an isosurface after Meredith) and the comparison of
# every strategy by the one metric.
add_library(vamir_baselines STATIC
  vamir/baseline_isosurface.cpp
  vamir/baseline_plic.cpp
  vamir/compare.cpp
  vamir/polyhedral_complex.cpp
)
target_link_libraries(vamir_baselines PUBLIC vamir_strategy vamir_geometry vamir_model)
vamir_warnings(vamir_baselines)

add_library(vamir_core INTERFACE)
target_link_libraries(vamir_core INTERFACE vamir_model vamir_geometry vamir_io vamir_cases vamir_topology vamir_strategy vamir_baselines)
add_library(vamir::core ALIAS vamir_core)
