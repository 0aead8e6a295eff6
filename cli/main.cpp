#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "common/input_error.hpp"

#ifndef HSCELL_VERSION
#define HSCELL_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{"hscell: pour granular piles into a Hele-Shaw cell (DEM), fit and model them"};
  app.set_version_flag("--version", "hscell " HSCELL_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  hscell::cli::add_run_command(app, exit_code);
  hscell::cli::add_campaign_command(app, exit_code);
  hscell::cli::add_fit_command(app, exit_code);
  hscell::cli::add_model_command(app, exit_code);
  hscell::cli::add_plot_command(app, exit_code);
  hscell::cli::add_report_command(app, exit_code);
  hscell::cli::add_export_lammps_command(app, exit_code);
  hscell::cli::add_keys_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const hscell::InputError& e) {
    std::cerr << "hscell: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hscell: failed: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
