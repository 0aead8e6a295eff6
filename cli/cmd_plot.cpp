#include "cli/commands.hpp"

namespace hscell::cli {

void add_plot_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("plot", "(not built yet)");
  sub->allow_extras();
  sub->callback([&exit_code] { exit_code = not_built_yet("plot"); });
}

}  // namespace hscell::cli
