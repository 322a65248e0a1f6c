# The interface mesh on OpenMesh, mesh files that need it, and the explicit active-interface
# strategy (DESIGN: "Folders").
find_package(OpenMesh REQUIRED)

# The seed interface mesh built from the Seed's subcell labels.
add_library(vamir_mesh STATIC
  vamir/mesh/region_surfaces.cpp
  vamir/mesh/seed_mesh.cpp
)
target_include_directories(vamir_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vamir_mesh PUBLIC vamir::core OpenMeshCore PRIVATE OpenMeshTools)
target_compile_definitions(vamir_mesh PRIVATE _USE_MATH_DEFINES)
vamir_warnings(vamir_mesh)

# The explicit strategy: the volume-adaptive active interface (paper section 5).
add_library(vamir_explicit STATIC
  vamir/mesh/active_interface.cpp
  vamir/mesh/explicit_strategy.cpp
  vamir/mesh/interface_mesh.cpp
  vamir/mesh/intersection.cpp
  vamir/mesh/spatial_hash.cpp
  vamir/mesh/subdivision.cpp
)
target_link_libraries(vamir_explicit PUBLIC vamir_mesh vamir::core)
vamir_warnings(vamir_explicit)

# 2D pictures of reconstructions (PNG), in the manner of the paper's Fig. 6; pictures of fractions,
# headless 3D pictures and convergence plots.
add_library(vamir_picture STATIC
  vamir/mesh/fraction_picture.cpp
  vamir/mesh/picture.cpp
  vamir/mesh/plot.cpp
  vamir/mesh/render3d.cpp
)
target_include_directories(vamir_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vamir_picture PUBLIC vamir::core PRIVATE PNG::PNG Freetype::Freetype)
vamir_warnings(vamir_picture)

# Interface statistics (area, curvature, quality) and per-material surface files.
add_library(vamir_analysis STATIC
  vamir/mesh/interface_stats.cpp
  vamir/mesh/split_regions.cpp
)
target_link_libraries(vamir_analysis PUBLIC vamir_mesh vamir::core)
vamir_warnings(vamir_analysis)

# The discrete method of Anderson et al. 2008, a baseline: the blocky seed mesh of an
# all-discrete Seed; and the comparison's bar chart and picture strips.
add_library(vamir_discrete STATIC
  vamir/mesh/baseline_discrete.cpp
)
target_link_libraries(vamir_discrete PUBLIC vamir_mesh vamir::core)
vamir_warnings(vamir_discrete)

add_library(vamir_chart STATIC
  vamir/mesh/chart.cpp
)
target_link_libraries(vamir_chart PUBLIC vamir_picture PRIVATE Freetype::Freetype)
vamir_warnings(vamir_chart)

add_library(vamir_meshlib INTERFACE)
target_link_libraries(vamir_meshlib INTERFACE vamir_mesh vamir_explicit vamir_picture vamir_analysis vamir_discrete vamir_chart)
add_library(vamir::mesh ALIAS vamir_meshlib)
