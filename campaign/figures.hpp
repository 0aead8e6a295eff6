#pragma once
// The study's figures and the comparisons: which campaign group and files each one reads,
// which gnuplot script in figures/ draws it, and the driver that runs gnuplot (PNG, and PDF
// when the pdfcairo terminal exists).
#include <filesystem>
#include <string>
#include <vector>

namespace hscell::campaign {

namespace fs = std::filesystem;

struct FigureDef {
  std::string name;     // "fig07": the script figures/fig07.gp, the outputs fig07.png/.pdf
  std::string group;    // campaign whose folder holds the data ("base", "mu_w", "mu_p", "w")
  std::vector<std::string> needs;  // files, relative to the group folder, that must exist
  std::string family;   // column whose distinct values are the curves (passed as `fam`), or ""
  std::string what;     // one line: what it shows
  // Files drawn when they exist (a fit that did not converge leaves none): the script gets
  // has_<stem> = 1 or 0 for each, and the numbers of those that are JSON.
  std::vector<std::string> optional = {};
  // Drawn from one run's folder only (its fields/, not a campaign's tables): "all" takes it
  // for a run folder, never for a campaign's, whose cases keep no fields.
  bool one_run = false;
  // What a run folder needs for it ("fields/: set output.field_every"), said when it is missing.
  std::string one_run_source = {};
  // One animated GIF (gnuplot's gif terminal), not PNG and PDF.
  bool animated = false;
};

const std::vector<FigureDef>& figure_defs();
const FigureDef* find_figure(const std::string& name);
// The campaign's figures (those a campaign's "all" draws); find_figure knows the one-run ones too.
std::vector<std::string> figure_names();

// The folder with the gnuplot scripts: `explicit_dir` if given, else $HSCELL_FIGURES_DIR,
// $HSCELL_SOURCE_DIR/figures, <exe>/../share/hscell/figures, the source tree it was built from.
fs::path figures_dir(const fs::path& explicit_dir = {});

// The folder of group `group` under `data`: `data` itself when data/campaign.json names it,
// else data/<group>.
fs::path group_dir(const fs::path& data, const std::string& group);

struct PlotOptions {
  fs::path data;
  fs::path out;       // default data/figures
  fs::path scripts;   // default figures_dir()
  std::string gnuplot = "gnuplot";
  bool pdf = true;
  bool svg = false;  // also an SVG: vector and text, for the web and for tests that read the labels
};

struct PlotReport {
  std::vector<std::string> drawn;    // names
  std::vector<std::string> skipped;  // "name: reason"
  std::vector<std::string> failed;   // "name: reason"
  std::vector<std::string> notes;
};

// Draws the named figures ("all" for every one); a figure whose data is missing is skipped with
// a reason, one whose script fails is reported as failed with gnuplot's log in out/logs/.
PlotReport plot_figures(const std::vector<std::string>& names, const PlotOptions& opts);

// True when the file starts with the PNG signature and has more than the signature.
bool is_png(const fs::path& p);

}  // namespace hscell::campaign
