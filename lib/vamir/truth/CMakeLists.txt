# Ground truth: the true surfaces of closed meshes and of the analytic cases, and the distance
# from a reconstruction's interfaces to them and back.
add_library(vamir_truth STATIC
  case_truth.cpp
  face_tree.cpp
  interface_distance.cpp
  model_truths.cpp
  sphere_distance.cpp
  surface_samples.cpp
  tessellation.cpp
)
target_link_libraries(vamir_truth PUBLIC vamir_model PRIVATE vamir_cases)
vamir_library(vamir_truth)
