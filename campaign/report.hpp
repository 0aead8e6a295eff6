#pragma once
// One static HTML page for a campaign's output folder (the study's, with base/ mu_w/ mu_p/ w/,
// or one group's): per group its campaign, the results table, the fits with their errors, the
// study's claim beside what this campaign found, every figure, and links to each case folder.
// No server and no framework: the page is report.html in the folder, with relative links, and
// a few lines of script that say on the page how many of its figures failed to load.
#include <filesystem>
#include <string>
#include <vector>

namespace hscell::campaign {

namespace fs = std::filesystem;

struct ReportOptions {
  fs::path data;
  fs::path out;          // default data/report.html
  bool draw = true;      // draw the figures first when the folder has none
  fs::path scripts;      // as PlotOptions
};

struct ReportResult {
  fs::path file;
  std::size_t groups = 0, figures = 0, cases = 0;
  std::vector<std::string> notes;
};

ReportResult write_report(const ReportOptions& opts);

}  // namespace hscell::campaign
