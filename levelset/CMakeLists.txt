# The multi-region OpenVDB level-set strategy, its mesh extraction, and .vdb fraction files
# (docs/ARCHITECTURE.md, "Folders"). OpenVDB stays private: the public headers use plain types.
find_package(OpenVDB REQUIRED)

add_library(vamir_levelset STATIC
  vamir/levelset/cell_block.cpp
  vamir/levelset/fields.cpp
  vamir/levelset/level_set_evolution.cpp
  vamir/levelset/levelset_options.cpp
  vamir/levelset/levelset_strategy.cpp
  vamir/levelset/partition_mesh.cpp
  vamir/levelset/partition_volumes.cpp
  vamir/levelset/vdb_fractions.cpp
  vamir/levelset/vdb_structure.cpp
  vamir/levelset/voxel_lattice.cpp
)
target_include_directories(vamir_levelset PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vamir_levelset PUBLIC vamir_strategy vamir_topology
  PRIVATE vamir_geometry vamir_metric vamir_analysis OpenVDB::openvdb)
vamir_library(vamir_levelset)
