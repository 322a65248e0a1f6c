add_executable(vamir
  main.cpp
  compare_command.cpp
  generate_command.cpp
  info_command.cpp
  reconstruct_command.cpp
  report.cpp
  score_command.cpp
  seed_command.cpp
  strategies.cpp
)
target_link_libraries(vamir PRIVATE vamir::core vamir::mesh CLI11::CLI11 nlohmann_json::nlohmann_json)
vamir_warnings(vamir)
