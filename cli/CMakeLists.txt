add_executable(vamir
  main.cpp
  compare_command.cpp
  compare_table.cpp
  convert_command.cpp
  evolution_options.cpp
  generate_command.cpp
  info_command.cpp
  input.cpp
  interrupt.cpp
  limit_options.cpp
  output_paths.cpp
  plot_command.cpp
  reconstruct_command.cpp
  render_command.cpp
  report.cpp
  score_command.cpp
  seed_command.cpp
  series.cpp
  stats_command.cpp
  truth_options.cpp
)
target_link_libraries(vamir PRIVATE vamir::vamir
  CLI11::CLI11 nlohmann_json::nlohmann_json)
vamir_warnings(vamir)
