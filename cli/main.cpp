// The `vamir` command. Exit codes: 0 success, 1 bad input data or files, 2 bad usage, 130
// interrupted (Ctrl-C, SIGTERM, SIGHUP: interrupt.h).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "interrupt.h"
#include "vamir/error.h"

int main(int argc, char** argv) {
  vamir::cli::watch_interrupts();
  CLI::App app{
      "vamir: smooth, volume-accurate multi-material interface reconstruction from cell volume "
      "fractions"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "vamir 0.1.0");
  vamir::cli::add_generate_command(app);
  vamir::cli::add_info_command(app);
  vamir::cli::add_score_command(app);
  vamir::cli::add_seed_command(app);
  vamir::cli::add_reconstruct_command(app);
  vamir::cli::add_stats_command(app);
  vamir::cli::add_render_command(app);
  vamir::cli::add_plot_command(app);
  vamir::cli::add_compare_command(app);
  vamir::cli::add_convert_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "vamir: error: " << e.what() << " (see vamir --help)\n";
    return 2;
  } catch (const vamir::Cancelled&) {
    vamir::cli::print_interrupted("no output written");
    return 130;
  } catch (const vamir::UsageError& e) {
    std::cerr << "vamir: error: " << e.what() << "\n";
    return 2;
  } catch (const vamir::InputError& e) {
    std::cerr << "vamir: error: " << e.what() << "\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // A file operation not wrapped by the writers: the path and the system's reason, one line.
    std::cerr << "vamir: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vamir: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
