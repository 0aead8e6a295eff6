#include "cli/commands.hpp"

namespace hscell::cli {

void add_run_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("run", "(not built yet)");
  sub->allow_extras();
  sub->callback([&exit_code] { exit_code = not_built_yet("run"); });
}

}  // namespace hscell::cli
