#include "cli/commands.hpp"

namespace hscell::cli {

void add_fit_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("fit", "(not built yet)");
  sub->allow_extras();
  sub->callback([&exit_code] { exit_code = not_built_yet("fit"); });
}

}  // namespace hscell::cli
