# The facade (docs/ARCHITECTURE.md, "The facade"): reading and writing problems in every format,
# the registry of every strategy, and the whole pipeline behind one call. Exported as
# vamir::vamir, which brings every module along.
add_library(vamir_api STATIC
  evolution.cpp
  problem_files.cpp
  result_files.cpp
  memory_estimate.cpp
  reconstruct.cpp
  series_inputs.cpp
  truth_files.cpp
  registry.cpp
)
target_link_libraries(vamir_api PUBLIC
  vamir_model vamir_geometry vamir_metric vamir_io vamir_meshio vamir_cases vamir_truth vamir_topology
  vamir_strategy vamir_baselines vamir_picture vamir_openfoam vamir_mesh vamir_analysis vamir_levelset)
vamir_warnings(vamir_api)
add_library(vamir::vamir ALIAS vamir_api)
set_target_properties(vamir_api PROPERTIES EXPORT_NAME vamir)
set_property(GLOBAL APPEND PROPERTY VAMIR_LIBRARIES vamir_api)
