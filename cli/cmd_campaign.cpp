#include "cli/commands.hpp"

namespace hscell::cli {

void add_campaign_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("campaign", "(not built yet)");
  sub->allow_extras();
  sub->callback([&exit_code] { exit_code = not_built_yet("campaign"); });
}

}  // namespace hscell::cli
