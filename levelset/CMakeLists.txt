# The multi-region OpenVDB level-set strategy and its mesh extraction (DESIGN: "Folders").
# OpenVDB stays private: the public headers use plain types only.
find_package(OpenVDB REQUIRED)

add_library(vamir_levelset STATIC
  vamir/levelset/fields.cpp
  vamir/levelset/level_set_evolution.cpp
  vamir/levelset/levelset_options.cpp
  vamir/levelset/levelset_strategy.cpp
  vamir/levelset/partition_geometry.cpp
  vamir/levelset/vdb_fractions.cpp
  vamir/levelset/voxel_lattice.cpp
)
target_include_directories(vamir_levelset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vamir_levelset PUBLIC vamir::core vamir::mesh PRIVATE OpenVDB::openvdb)
vamir_warnings(vamir_levelset)
add_library(vamir::levelset ALIAS vamir_levelset)
