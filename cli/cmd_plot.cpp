// hscell plot: the study's figures and the comparisons from a campaign's tables (figures/*.gp).
#include <cstdio>
#include <memory>

#include "campaign/figures.hpp"
#include "cli/commands.hpp"

namespace hscell::cli {
namespace {

struct PlotArgs {
  std::string figure;
  std::string data, out, scripts;
  bool no_pdf = false, svg = false, list = false;
};

int plot(const PlotArgs& a) {
  if (a.list || a.figure.empty()) {
    for (const auto& f : campaign::figure_defs()) {
      std::string needs;
      for (const auto& n : f.needs) needs += (needs.empty() ? "" : ", ") + n;
      std::printf("%-12s %-5s %s  [%s]\n", f.name.c_str(), f.group.c_str(), f.what.c_str(), needs.c_str());
    }
    return 0;
  }
  campaign::PlotOptions po;
  po.data = a.data;
  po.out = a.out;
  po.scripts = a.scripts;
  po.pdf = !a.no_pdf;
  po.svg = a.svg;
  campaign::PlotReport r = campaign::plot_figures({a.figure}, po);
  const std::string out = (po.out.empty() ? po.data / "figures" : po.out).string();
  for (const auto& n : r.notes) std::fprintf(stderr, "hscell plot: %s\n", n.c_str());
  for (const auto& d : r.drawn) std::printf("drew %s/%s.png%s\n", out.c_str(), d.c_str(), po.pdf ? " (and .pdf)" : "");
  for (const auto& s : r.skipped) std::printf("skipped %s\n", s.c_str());
  for (const auto& f : r.failed) std::fprintf(stderr, "hscell plot: failed %s\n", f.c_str());
  std::printf("%zu drawn, %zu skipped, %zu failed\n", r.drawn.size(), r.skipped.size(), r.failed.size());
  if (!r.failed.empty()) return 1;
  // Nothing drawn is no success: the folder holds none of the data asked for.
  if (r.drawn.empty()) {
    std::fprintf(stderr, "hscell plot: error: nothing drawn from %s (the skipped figures above say which files are missing)\n",
                 po.data.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<PlotArgs>();
  auto* sub = app.add_subcommand("plot", "Draw a figure of the study (or all) from campaign tables (gnuplot)");
  sub->add_option("figure", a->figure, "figure name (fig01 ... fig17, cmp_janssen, cmp_theta_w, cmp_kappa_w, cmp_profile; fields, side, movie from one run folder) or all");
  sub->add_option("--data", a->data, "campaign output folder (holding base/, mu_w/, mu_p/, w/ or one of them)");
  sub->add_option("--out", a->out, "where the PNG and PDF go (default DATA/figures)");
  sub->add_option("--scripts", a->scripts, "folder of the gnuplot scripts (default: figures/)");
  sub->add_flag("--no-pdf", a->no_pdf, "PNG only");
  sub->add_flag("--svg", a->svg, "also an SVG of each figure (vector graphics with searchable text)");
  sub->add_flag("--list", a->list, "list the figures and the files each one reads");
  sub->callback([a, &exit_code, sub] {
    if (!a->list && !a->figure.empty() && a->data.empty()) throw CLI::RequiredError("--data");
    (void)sub;
    exit_code = plot(*a);
  });
}

}  // namespace hscell::cli
