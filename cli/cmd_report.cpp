// hscell report: one static HTML page for a campaign's output folder (campaign/report.hpp).
#include <cstdio>
#include <memory>

#include "campaign/report.hpp"
#include "cli/commands.hpp"

namespace hscell::cli {

void add_report_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<campaign::ReportOptions>();
  auto no_plot = std::make_shared<bool>(false);
  auto data = std::make_shared<std::string>(), out = std::make_shared<std::string>(), scripts = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("report", "Write one HTML page of a campaign's results, fits, figures and cases");
  sub->add_option("--data", *data, "campaign output folder (the study's, or one group's)")->required();
  sub->add_option("--out", *out, "the page (default DATA/report.html)");
  sub->add_option("--scripts", *scripts, "folder of the gnuplot scripts, if the figures are to be drawn");
  sub->add_flag("--no-plot", *no_plot, "do not draw the figures when DATA/figures has none");
  sub->callback([=, &exit_code] {
    a->data = *data;
    a->out = *out;
    a->scripts = *scripts;
    a->draw = !*no_plot;
    const campaign::ReportResult r = campaign::write_report(*a);
    for (const auto& n : r.notes) std::fprintf(stderr, "hscell report: %s\n", n.c_str());
    std::printf("wrote %s: %zu groups, %zu figures, %zu cases\n", r.file.c_str(), r.groups, r.figures, r.cases);
    exit_code = 0;
  });
}

}  // namespace hscell::cli
