#pragma once
// Each `vamir` subcommand registers itself on the application; the command files are thin: they
// bind CLI11 options to the library's option structs and call the library.
#include <CLI/CLI.hpp>

namespace vamir::cli {

void add_generate_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_score_command(CLI::App& app);
void add_seed_command(CLI::App& app);
void add_reconstruct_command(CLI::App& app);
void add_stats_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_convert_command(CLI::App& app);

}  // namespace vamir::cli
