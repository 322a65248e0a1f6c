# Closed per-material region surfaces (on OpenMesh), the files of split regions, and interface
# statistics (area, components, curvature, quality).
find_package(OpenMesh REQUIRED)
add_library(vamir_analysis STATIC
  interface_stats.cpp
  region_surfaces.cpp
  split_regions.cpp
)
target_include_directories(vamir_analysis PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/mesh> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# region_surfaces.h hands out OpenMesh meshes, so OpenMesh is part of the interface.
target_link_libraries(vamir_analysis PUBLIC vamir_model OpenMeshCore PRIVATE vamir_meshio OpenMeshTools)
target_compile_definitions(vamir_analysis PRIVATE _USE_MATH_DEFINES)
vamir_library(vamir_analysis)
