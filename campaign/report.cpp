#include "campaign/report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "campaign/figures.hpp"
#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "common/input_error.hpp"
#include "common/xml_escape.hpp"

namespace hscell::campaign {
namespace {

// A number as a table shows it: 4 significant digits, "-" for none.
std::string num(double v) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string with_err(double v, double e) { return std::isfinite(e) && e > 0 ? num(v) + " &plusmn; " + num(e) : num(v); }

// A relative link, each segment percent-escaped where HTML or a URL would misread it.
std::string href(const fs::path& rel) {
  std::string out;
  for (unsigned char c : rel.generic_string()) {
    if (std::isalnum(c) || std::string("/._-~").find(static_cast<char>(c)) != std::string::npos) out += static_cast<char>(c);
    else {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", c);
      out += b;
    }
  }
  return out;
}

// A JSON object of this campaign's, or InputError naming the file.
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object()) throw_input_error(p.string(), "is not a JSON object (damaged, or not written by hscell)");
  return j;
}

// A number of a JSON object; NaN where it is absent or null (a NaN or infinity is written null).
double number_of(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object()) return NAN;
  auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

std::string text_of(const nlohmann::json& j, const std::string& key, const std::string& otherwise = "") {
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : otherwise;
}

// What the study says for each group, in its own words where it has numbers.
std::string study_claim(const std::string& group) {
  if (group == "base") return "&kappa; = 0.51 &plusmn; 0.01 for w = 6 d, &mu;<sub>p</sub> = &mu;<sub>w</sub> = 0.5 at N = 40 000; the stresses saturate with N (Janssen).";
  if (group == "mu_w") return "&kappa; grows with the wall friction &mu;<sub>w</sub>; &sigma;<sub>b</sub> saturates lower for larger &mu;<sub>w</sub>.";
  if (group == "mu_p") return "&kappa; rises with the grain friction &mu;<sub>p</sub> to a plateau.";
  if (group == "w") return "&kappa; depends on w below about 8 d; the angle of repose &theta; decreases with w (Courrech du Pont's law).";
  return "";
}

// This campaign's answer: kappa (and theta) at each end of its innermost swept key, for each
// value of the outer ones (keys in the sweep's order, as results.csv has its columns).
std::string found(const CsvTable& t, const std::vector<std::string>& keys) {
  if (t.rows() == 0) return "no point finished";
  auto at = [&](std::size_t r, const std::string& c) { return t.has_column(c) ? t.at(r, t.column_index(c)) : NAN; };
  std::ostringstream s;
  if (t.rows() == 1 || keys.empty()) {
    s << "&kappa; = " << with_err(at(0, "kappa"), at(0, "kappa_err")) << " (&kappa;<sub>fit</sub> "
      << with_err(at(0, "kappa_fit"), at(0, "kappa_fit_err")) << "), &theta; = " << with_err(at(0, "theta_deg"), at(0, "theta_deg_err"))
      << "&deg; at N = " << num(at(0, "N"));
    return s.str();
  }
  const std::string& inner = keys.back();
  std::vector<std::vector<std::size_t>> runs;  // rows of one outer combination, in table order
  for (std::size_t r = 0; r < t.rows(); ++r) {
    bool same = !runs.empty();
    for (std::size_t k = 0; same && k + 1 < keys.size(); ++k) same = at(r, keys[k]) == at(runs.back().front(), keys[k]);
    if (same) runs.back().push_back(r);
    else runs.push_back({r});
  }
  for (std::size_t g = 0; g < runs.size(); ++g) {
    const std::size_t a = runs[g].front(), b = runs[g].back();
    if (g) s << "; ";
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) s << xml_escape(keys[k]) << " = " << num(at(a, keys[k])) << ": ";
    s << "along " << xml_escape(inner) << " from " << num(at(a, inner)) << " to " << num(at(b, inner)) << ", &kappa; "
      << with_err(at(a, "kappa"), at(a, "kappa_err")) << " &rarr; " << with_err(at(b, "kappa"), at(b, "kappa_err"))
      << ", &theta; " << num(at(a, "theta_deg")) << "&deg; &rarr; " << num(at(b, "theta_deg")) << "&deg;";
  }
  s << " (N = " << num(at(t.rows() - 1, "N")) << ")";
  return s.str();
}

const char* kShown[] = {"seeds", "N", "kappa", "kappa_fit", "theta_deg", "sigma_b", "sigma_v", "sigma_s", "L", "H", "grains_lost"};

std::string results_table(const CsvTable& t, const std::vector<std::string>& keys) {
  std::ostringstream s;
  s << "<table><tr>";
  for (const auto& k : keys) s << "<th>" << xml_escape(k) << "</th>";
  for (const char* c : kShown)
    if (t.has_column(c)) s << "<th>" << c << "</th>";
  s << "</tr>\n";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    s << "<tr>";
    for (const auto& k : keys) s << "<td>" << (t.has_column(k) ? num(t.at(r, t.column_index(k))) : "-") << "</td>";
    for (const char* c : kShown) {
      if (!t.has_column(c)) continue;
      const std::string e = std::string(c) + "_err";
      s << "<td>" << with_err(t.at(r, t.column_index(c)), t.has_column(e) ? t.at(r, t.column_index(e)) : 0.0) << "</td>";
    }
    s << "</tr>\n";
  }
  s << "</table>\n";
  return s.str();
}

template <class Rel>
std::string fits_section(const fs::path& gdir, const Rel& rel) {
  std::ostringstream s;
  std::error_code ec;
  if (!fs::is_directory(gdir / "fits", ec)) return {};
  std::vector<fs::path> logs;
  for (const auto& e : fs::directory_iterator(gdir / "fits"))
    if (e.path().extension() == ".log") logs.push_back(e.path());
  std::sort(logs.begin(), logs.end());
  if (logs.empty()) return {};
  s << "<h3>Fits</h3>\n<table><tr><th>fit</th><th>law</th><th>parameters (&plusmn; 1 s.e.)</th><th>quality</th></tr>\n";
  for (const auto& log : logs) {
    const std::string stem = log.stem().string();
    const fs::path json = log.parent_path() / (stem + ".json");
    s << "<tr><td>" << xml_escape(stem) << "</td>";
    const nlohmann::json j = fs::exists(json) ? read_json(json) : nlohmann::json();
    const bool converged = j.is_object() && j.contains("converged") && j["converged"].is_boolean() && j["converged"].get<bool>();
    if (!converged) {
      s << "<td colspan=\"3\">did not converge (<a href=\"" << rel(log) << "\">log</a>)</td></tr>\n";
      continue;
    }
    s << "<td>" << xml_escape(text_of(j, "formula", text_of(j, "model"))) << "</td><td>";
    const nlohmann::json none = nlohmann::json::object();
    const nlohmann::json& params = j.contains("params") && j["params"].is_object() ? j["params"] : none;
    const nlohmann::json& errs = j.contains("stderr") && j["stderr"].is_object() ? j["stderr"] : none;
    if (j.contains("param_names") && j["param_names"].is_array())
      for (const auto& n : j["param_names"])
        if (n.is_string()) s << xml_escape(n.get<std::string>()) << " = " << with_err(number_of(params, n), number_of(errs, n)) << "<br>";
    const double dof = number_of(j, "dof");
    s << "</td><td>";
    if (j.contains("errors_scaled") && j["errors_scaled"].is_boolean() && j["errors_scaled"].get<bool>())
      s << "errors from the scatter (no &chi;&sup2; test)";
    else if (dof > 0) s << "&chi;&sup2;/dof = " << num(number_of(j, "chi2") / dof);
    s << "; AIC = " << num(number_of(j, "aic")) << "</td></tr>\n";
  }
  s << "</table>\n";
  return s.str();
}

struct Group {
  std::string name;
  fs::path dir;
};

std::vector<Group> groups_of(const fs::path& data) {
  std::vector<Group> out;
  if (fs::exists(data / "campaign.json")) {
    out.push_back({text_of(read_json(data / "campaign.json"), "name", "campaign"), data});
    return out;
  }
  for (const char* g : {"base", "mu_w", "mu_p", "w"})
    if (fs::exists(data / g / "campaign.json")) out.push_back({g, data / g});
  return out;
}

bool has_png(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") return true;
  return false;
}

const char* kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
    "th{background:#f2f2f2}.claim{background:#f7f7e8;padding:0.5em 1em;border-left:4px solid #c9c060}"
    "figure{display:inline-block;margin:0.5em;width:520px;vertical-align:top}figure img{width:100%}"
    "figcaption{font-size:0.85em;color:#555}#image-check{font-weight:bold}";

// Counts the figures that loaded; says so on the page and on <body> for a test.
const char* kImageCheck =
    "<script>window.addEventListener('load',function(){var im=document.images,ok=0;"
    "for(var i=0;i<im.length;i++)if(im[i].complete&&im[i].naturalWidth>0)ok++;"
    "document.body.setAttribute('data-images',im.length);document.body.setAttribute('data-images-loaded',ok);"
    "var p=document.getElementById('image-check');p.textContent=ok==im.length?'All '+ok+' figures loaded.':"
    "(im.length-ok)+' of '+im.length+' figures did not load.';});</script>";

// Links from the page to the files of the folder, relative to where the page is.
struct PageLinks {
  fs::path base;
  std::string operator()(const fs::path& p) const { return href(fs::relative(fs::absolute(p), base)); }
};

// A folder without figures (a campaign run with --no-plot) gets them first: the page shows them.
void draw_missing_figures(const ReportOptions& opts, const fs::path& figs, std::vector<std::string>& notes) {
  if (!opts.draw || has_png(figs)) return;
  PlotOptions po;
  po.data = opts.data;
  po.pdf = false;
  po.scripts = opts.scripts;
  const PlotReport pr = plot_figures({"all"}, po);
  notes.push_back("drew " + std::to_string(pr.drawn.size()) + " figures into " + figs.string());
  for (const auto& f : pr.failed) notes.push_back("figure failed: " + f);
}

// The page's head and opening paragraphs: the folder and the code its first group was run with.
std::string page_head(const fs::path& data, const nlohmann::json& first) {
  std::ostringstream h;
  h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>hscell report: " << xml_escape(data.string())
    << "</title><style>" << kStyle << "</style></head>\n<body>\n";
  h << "<h1>Campaign report: " << xml_escape(data.filename().string()) << "</h1>\n";
  h << "<p>Folder <code>" << xml_escape(fs::absolute(data).string()) << "</code>; hscell " << xml_escape(text_of(first, "hscell_version", "?"))
    << ", commit <code>" << xml_escape(text_of(first, "git_commit", "unknown")) << "</code>. Units: lengths in d, forces in m g, stresses "
       "in m g/d&sup2;; &plusmn; is one standard error over seeds. The study: <i>Janssen effect and the stability of quasi 2-D "
       "sandpiles</i>.</p>\n<p id=\"image-check\">(figures not checked: the page's script did not run)</p>\n";
  return h.str();
}

// The swept keys in the sweep's order: results.csv's, which campaign.json's (sorted) params are not.
std::vector<std::string> swept_keys(const nlohmann::json& cases, const CsvTable& t) {
  std::set<std::string> swept;
  for (const auto& c : cases)
    if (c.is_object() && c.contains("params") && c["params"].is_object())
      for (const auto& [k, v] : c["params"].items()) swept.insert(k);
  std::vector<std::string> keys;
  for (const auto& c : t.columns())
    if (swept.count(c)) keys.push_back(c);
  return keys;
}

// A study's page shows each group's own figures under it; one group's page shows every figure.
std::string figures_section(const Group& g, std::size_t n_groups, const fs::path& figs, const PageLinks& rel,
                            std::size_t& shown) {
  std::ostringstream h;
  h << "<h3>Figures</h3>\n";
  for (const auto& f : figure_defs()) {
    if (f.group != g.name && n_groups > 1) continue;
    const fs::path png = figs / (f.name + ".png");
    if (!fs::exists(png)) continue;
    ++shown;
    h << "<figure><a href=\"" << rel(png) << "\"><img src=\"" << rel(png) << "\" alt=\"" << xml_escape(f.name) << "\"></a><figcaption>"
      << xml_escape(f.name) << ": " << xml_escape(f.what) << "</figcaption></figure>\n";
  }
  return h.str();
}

std::string cases_section(const Group& g, const nlohmann::json& cases, const PageLinks& rel, std::size_t& listed) {
  std::ostringstream h;
  h << "<h3>Cases</h3>\n<ul>\n";
  for (const auto& c : cases) {
    const std::string folder = c.is_object() ? text_of(c, "folder") : "";
    if (folder.empty()) continue;
    const fs::path dir = g.dir / folder;
    ++listed;
    h << "<li><a href=\"" << rel(dir) << "/\">" << xml_escape(folder) << "</a>"
      << (fs::exists(dir / "summary.json") ? " (<a href=\"" + rel(dir / "summary.json") + "\">summary.json</a>, <a href=\"" +
                                                 rel(dir / "batches.csv") + "\">batches.csv</a>)"
                                           : std::string(" (not run)"))
      << "</li>\n";
  }
  h << "</ul>\n";
  return h.str();
}

std::string group_section(const Group& g, std::size_t n_groups, const fs::path& figs, const PageLinks& rel,
                          ReportResult& res) {
  const nlohmann::json cj = read_json(g.dir / "campaign.json");
  // A group still running has no results.csv yet: its cases are listed all the same.
  const CsvTable t = fs::exists(g.dir / "results.csv") ? CsvTable::read(g.dir / "results.csv") : CsvTable({"point"});
  const nlohmann::json cases = cj.contains("cases") && cj["cases"].is_array() ? cj["cases"] : nlohmann::json::array();
  const std::vector<std::string> keys = swept_keys(cases, t);
  ++res.groups;
  std::ostringstream h;
  h << "<h2 id=\"" << xml_escape(g.name) << "\">" << xml_escape(g.name) << "</h2>\n<p>Campaign file <code>" << xml_escape(text_of(cj, "file"))
    << "</code>, scale " << xml_escape(text_of(cj, "scale")) << ", " << cases.size()
    << " cases, results in <a href=\"" << rel(g.dir / "results.csv") << "\">results.csv</a>.</p>\n";
  if (const std::string claim = study_claim(g.name); !claim.empty())
    h << "<p class=\"claim\"><b>The study:</b> " << claim << "<br><b>Here:</b> " << found(t, keys) << ".</p>\n";
  h << results_table(t, keys) << fits_section(g.dir, rel);
  h << figures_section(g, n_groups, figs, rel, res.figures);
  h << cases_section(g, cases, rel, res.cases);
  return h.str();
}

}  // namespace

ReportResult write_report(const ReportOptions& opts) {
  if (!fs::is_directory(opts.data)) throw_input_error("--data " + opts.data.string(), "not a folder");
  const std::vector<Group> groups = groups_of(opts.data);
  if (groups.empty())
    throw_input_error("--data " + opts.data.string(),
                      "not a campaign's output folder (no campaign.json in it or in base/, mu_w/, mu_p/, w/)");
  ReportResult res;
  res.file = opts.out.empty() ? opts.data / "report.html" : opts.out;
  const fs::path figs = opts.data / "figures";
  draw_missing_figures(opts, figs, res.notes);
  const PageLinks rel{fs::absolute(res.file).parent_path()};

  std::string page = page_head(opts.data, read_json(groups.front().dir / "campaign.json"));
  for (const Group& g : groups) page += group_section(g, groups.size(), figs, rel, res);
  page += std::string(kImageCheck) + "\n</body></html>\n";
  write_file_atomic(res.file, page);
  return res;
}

}  // namespace hscell::campaign
