#pragma once
// Each subcommand lives in its own file and registers itself on the app. Its callback runs the
// command and stores the exit code in `exit_code`; InputError escaping a callback means exit 2.
#include <CLI/CLI.hpp>

namespace hscell::cli {

void add_run_command(CLI::App& app, int& exit_code);
void add_campaign_command(CLI::App& app, int& exit_code);
void add_fit_command(CLI::App& app, int& exit_code);
void add_model_command(CLI::App& app, int& exit_code);
void add_plot_command(CLI::App& app, int& exit_code);
void add_export_lammps_command(CLI::App& app, int& exit_code);
void add_keys_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);

}  // namespace hscell::cli
