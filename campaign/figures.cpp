#include "campaign/figures.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "campaign/gnuplot_text.hpp"
#include "campaign/run_folder_view.hpp"
#include "campaign/runner.hpp"
#include "campaign/side_view.hpp"
#include "common/csv_table.hpp"
#include "common/did_you_mean.hpp"
#include "common/input_error.hpp"

#ifndef HSCELL_FIGURES_SOURCE_DIR
#define HSCELL_FIGURES_SOURCE_DIR ""
#endif

namespace hscell::campaign {
namespace {

bool readable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}


std::string gp_ident(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

std::string gp_number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// Numeric scalars of a fit or model JSON as gnuplot variables <stem>__<key>, params and
// stderr as <stem>__p_<name> and <stem>__e_<name>.
void json_vars(const fs::path& file, std::vector<std::string>& defs) {
  nlohmann::json j = nlohmann::json::parse(read_all(file), nullptr, false);
  if (!j.is_object()) return;
  const std::string stem = gp_ident(file.stem().string());
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it->is_number()) defs.push_back(stem + "__" + gp_ident(it.key()) + " = " + gp_number(it->get<double>()));
    if (it->is_boolean()) defs.push_back(stem + "__" + gp_ident(it.key()) + " = " + (it->get<bool>() ? "1" : "0"));
  }
  for (const auto& [obj, prefix] : {std::pair{"params", "p_"}, std::pair{"stderr", "e_"}}) {
    auto o = j.find(obj);
    if (o == j.end() || !o->is_object()) continue;
    for (auto it = o->begin(); it != o->end(); ++it)
      if (it->is_number())
        defs.push_back(stem + "__" + prefix + gp_ident(it.key()) + " = " + gp_number(it->get<double>()));
  }
}

// Distinct values of `column` in order of appearance, as "0.1 0.3 0.5".
std::string family_values(const fs::path& csv, const std::string& column) {
  CsvTable t = CsvTable::read(csv);
  std::vector<double> seen;
  std::string out;
  for (double v : t.column(column)) {
    bool dup = false;
    for (double s : seen) dup = dup || std::abs(s - v) <= 1e-9 * std::max(1.0, std::abs(v));
    if (dup || !std::isfinite(v)) continue;
    seen.push_back(v);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    out += (out.empty() ? "" : " ") + std::string(buf);
  }
  return out;
}

// Output of a short command (stdout and stderr), "" when it cannot run.
std::string capture(const std::vector<std::string>& argv, const fs::path& tmp, int& code) {
  std::error_code ec;
  fs::remove(tmp, ec);
  try {
    code = wait_child(spawn(argv, tmp));
  } catch (const std::exception&) {
    code = 127;
    return {};
  }
  std::string out = read_all(tmp);
  fs::remove(tmp, ec);
  return out;
}

// Whether every point of the figure's tables comes from one seed (the "seeds" column is 1).
bool one_seed(const fs::path& gdir, const std::vector<std::string>& needs) {
  for (const auto& need : needs) {
    if (fs::path(need).extension() != ".csv") continue;
    try {
      CsvTable t = CsvTable::read(gdir / need);
      if (!t.has_column("seeds")) continue;
      for (double n : t.column("seeds"))
        if (n > 1) return false;
      return true;
    } catch (const std::exception&) {
    }
  }
  return false;
}

// The first line of a gnuplot log that says "warning", or "".
std::string first_warning(const fs::path& log) {
  std::istringstream in(read_all(log));
  for (std::string line; std::getline(in, line);)
    if (line.find("warning:") != std::string::npos) return line;
  return {};
}

}  // namespace

const std::vector<FigureDef>& figure_defs() {
  static const std::vector<FigureDef> defs = {
      {"fig01", "base", {"results.csv"}, "", "schematic of the simulation box (the base case's cell)"},
      {"fig02", "base", {"results.csv"}, "", "geometry of the pile (L, H, theta) and the wall normal stresses"},
      {"fig03", "base", {"curves.csv"}, "", "L and H against sqrt(N), w = 6"},
      {"fig04", "base", {"curves.csv"}, "", "F_v, F_b, F_s against N, w = 6"},
      {"fig05", "base", {"curves.csv"}, "", "sigma_v, sigma_b, sigma_s against N, w = 6"},
      {"fig06", "base", {"curves.csv"}, "", "kappa = sigma_v / sigma_b against N, w = 6, mu_p = mu_w = 0.5"},
      {"fig07", "mu_w", {"curves.csv"}, "wall.mu", "sigma_b against N for each mu_w"},
      {"fig08", "mu_w", {"curves.csv"}, "wall.mu", "sigma_v against N for each mu_w"},
      {"fig09", "mu_w", {"results.csv"}, "", "sigma_b against mu_w at the largest N"},
      {"fig10", "mu_w", {"results.csv"}, "", "sigma_v against mu_w at the largest N"},
      {"fig11", "mu_w", {"results.csv"}, "", "kappa against mu_w"},
      {"fig12", "mu_p", {"curves.csv"}, "contact.mu", "sigma_b against N for each mu_p (mu_w = 0.5)"},
      {"fig13", "mu_p", {"curves.csv"}, "contact.mu", "sigma_v against N for each mu_p (mu_w = 0.5)"},
      {"fig14", "mu_p", {"results.csv"}, "wall.mu", "kappa against mu_p for each mu_w"},
      {"fig15", "w", {"curves.csv"}, "cell.w", "sigma_b against N for each w"},
      {"fig16", "w", {"curves.csv"}, "cell.w", "sigma_v against N for each w"},
      {"fig17", "w", {"results.csv"}, "", "kappa and theta against w"},
      {"cmp_janssen", "base", {"curves.csv"}, "", "DEM sigma_b(N) with the Janssen fit and the continuum heap model",
       {"fits/janssen_sigma_b.json", "fits/janssen_sigma_b.csv", "models/heap.csv"}},
      {"cmp_theta_w", "w", {"results.csv"}, "",
       "theta(w) with Courrech's and the exponential law fitted, and their AIC",
       {"fits/theta_courrech.json", "fits/theta_courrech.csv", "fits/theta_exponential.json",
        "fits/theta_exponential.csv"}},
      {"cmp_kappa_w", "w", {"results.csv"}, "", "kappa(w) against the study's claim (w dependence below ~8 d)"},
      {"cmp_profile", "base", {"results.csv", "profiles.csv"}, "",
       "DEM sigma_zz against depth (coarse-grained) with the Janssen slab model and the hydrostatic line",
       {"models/slab.csv"}},
      {"fields", "base", {"fields.dat", "fields.json"}, "",
       "maps over x-z of the last batch's coarse-grained sigma_zz, sigma_xx/sigma_zz, sigma_yy/sigma_zz (one run's fields/)",
       {}, true, "fields/: set output.field_every"},
      {"side", "base", {"side/frames.gp"}, "",
       "side view of the pile at each snapshot batch: grains coloured by pressure, the strong force network (side_NNNNN.png; "
       "the PDF has a page per batch)",
       {}, true, "snapshots/: set output.snapshot_every"},
      {"movie", "base", {"side/frames.gp"}, "", "the side views of every snapshot batch as one animated GIF",
       {}, true, "snapshots/: set output.snapshot_every", true},
  };
  return defs;
}

const FigureDef* find_figure(const std::string& name) {
  for (const auto& f : figure_defs())
    if (f.name == name) return &f;
  return nullptr;
}

std::vector<std::string> figure_names() {
  std::vector<std::string> out;
  for (const auto& f : figure_defs())
    if (!f.one_run) out.push_back(f.name);
  return out;
}

fs::path figures_dir(const fs::path& explicit_dir) {
  auto has_scripts = [](const fs::path& d) { return !d.empty() && fs::exists(d / "common.gp"); };
  if (!explicit_dir.empty()) {
    if (!has_scripts(explicit_dir)) throw_input_error("--scripts " + explicit_dir.string(), "no figures/common.gp there");
    return explicit_dir;
  }
  if (const char* e = std::getenv("HSCELL_FIGURES_DIR"); e && has_scripts(e)) return e;
  if (const char* e = std::getenv("HSCELL_SOURCE_DIR"); e && has_scripts(fs::path(e) / "figures"))
    return fs::path(e) / "figures";
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path share = exe.parent_path().parent_path() / "share" / "hscell" / "figures";
    if (has_scripts(share)) return share;
  }
  if (has_scripts(HSCELL_FIGURES_SOURCE_DIR)) return HSCELL_FIGURES_SOURCE_DIR;
  throw InputError("cannot find the figure scripts (figures/common.gp); set HSCELL_FIGURES_DIR or use --scripts");
}

fs::path group_dir(const fs::path& data, const std::string& group) {
  if (fs::exists(data / "campaign.json")) {
    nlohmann::json j = nlohmann::json::parse(read_all(data / "campaign.json"), nullptr, false);
    if (j.is_object() && j.value("name", std::string()) == group) return data;
  }
  return data / group;
}

bool is_png(const fs::path& p) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::ifstream in(p, std::ios::binary);
  unsigned char buf[8] = {};
  if (!in.read(reinterpret_cast<char*>(buf), 8)) return false;
  for (int i = 0; i < 8; ++i)
    if (buf[i] != sig[i]) return false;
  char more;
  return static_cast<bool>(in.read(&more, 1));
}

namespace {

// The figures asked for, in order, each once: "all" is every figure the data can have.
std::vector<std::string> resolve_names(const std::vector<std::string>& names_in, bool from_one_run) {
  std::vector<std::string> names, every;
  auto add = [&names](const std::string& n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const auto& f : figure_defs()) every.push_back(f.name);
  for (const auto& n : names_in) {
    if (n == "all") {
      for (const auto& f : figure_defs())
        if (!f.one_run || from_one_run) add(f.name);
    } else if (!find_figure(n)) {
      throw_input_error("figure '" + n + "'", "no such figure" + did_you_mean(n, every) +
                                                  " (hscell plot --list shows them)");
    } else {
      add(n);
    }
  }
  return names;
}

// The terminals each figure is drawn with, as this gnuplot has them: (gnuplot terminal, extension).
struct Formats {
  bool gnuplot_found = true;
  std::vector<std::pair<std::string, std::string>> list;
  bool gif = false;  // the animated figures' terminal
};

Formats find_formats(const PlotOptions& opts, const fs::path& out, PlotReport& rep) {
  Formats f;
  int code = 0;
  const std::string terms = capture({opts.gnuplot, "-e", "set terminal"}, out / "logs" / ".terminals", code);
  if (terms.empty() && code != 0) {
    f.gnuplot_found = false;
    return f;
  }
  std::string png_term = "pngcairo";
  if (terms.find("pngcairo") == std::string::npos) {
    png_term = "png";
    rep.notes.push_back("gnuplot has no pngcairo terminal; using 'png' (libgd)");
  }
  f.list.push_back({png_term, "png"});
  if (opts.pdf && terms.find("pdfcairo") == std::string::npos)
    rep.notes.push_back("gnuplot has no pdfcairo terminal; PDFs not drawn (PNG only)");
  else if (opts.pdf)
    f.list.push_back({"pdfcairo", "pdf"});
  if (opts.svg && terms.find(" svg ") == std::string::npos)
    rep.notes.push_back("gnuplot has no svg terminal; SVGs not drawn");
  else if (opts.svg)
    f.list.push_back({"svg", "svg"});
  f.gif = terms.find(" gif ") != std::string::npos;
  return f;
}

// Why a figure cannot be drawn from this folder ("" when its tables are there).
std::string missing_data(const FigureDef& f, const fs::path& gdir, const fs::path& data, bool one_run, bool run_incomplete) {
  std::string missing;
  for (const auto& need : f.needs) {
    bool ok = readable(gdir / need);
    if (ok && fs::path(need).extension() == ".csv") {  // a table with its header only is no data
      try {
        ok = CsvTable::read(gdir / need).rows() > 0;
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok) missing += (missing.empty() ? "" : ", ") + (gdir / need).string();
  }
  if (missing.empty()) return {};
  if (one_run && f.group != "base")
    return "no data (one run's folder has the base figures only; " + f.name + " needs the " + f.group + " campaign's tables)";
  if (f.one_run)
    return "no data (" + (one_run ? "the run in " + data.string() + " wrote no " + f.one_run_source
                                  : std::string("it is drawn from one run's folder, --data runs/x")) + ")";
  if (run_incomplete)
    return "no data (the run in " + data.string() + " is not complete: its summary.json does not say \"complete\": true)";
  return "no data (" + missing + ")";
}

// The gnuplot variables a figure's script reads (common.gp lists them).
std::vector<std::string> figure_variables(const FigureDef& f, const fs::path& gdir, const fs::path& scripts) {
  std::vector<std::string> defs = {"datadir = " + gp_string(gdir.string()), "figdir = " + gp_string(scripts.string())};
  // One seed per point: the error bars are zero, and the figure says so (common.gp).
  defs.push_back(std::string("single_seed = ") + (one_seed(gdir, f.needs) ? "1" : "0"));
  if (!f.family.empty()) {
    std::string fam;
    for (const auto& need : f.needs)
      if (need.size() > 4 && need.substr(need.size() - 4) == ".csv") {
        CsvTable t = CsvTable::read(gdir / need);
        if (t.has_column(f.family)) {
          fam = family_values(gdir / need, f.family);
          break;
        }
      }
    defs.push_back("fam = " + gp_string(fam));
  }
  for (const auto& need : f.needs)
    if (need.size() > 5 && need.substr(need.size() - 5) == ".json") json_vars(gdir / need, defs);
  std::set<std::string> flagged;
  for (const auto& opt : f.optional) {
    const fs::path p = gdir / opt;
    const std::string id = "has_" + gp_ident(p.stem().string());
    if (flagged.insert(id).second) {
      bool all = true;  // has_<stem>: every optional file with that stem exists
      for (const auto& o2 : f.optional)
        if (fs::path(o2).stem() == p.stem()) all = all && readable(gdir / o2);
      defs.push_back(id + " = " + (all ? "1" : "0"));
    }
    if (readable(p) && p.extension() == ".json") json_vars(p, defs);
  }
  return defs;
}

// Runs the script once per format; "" when every file was drawn without a warning, else why not.
std::string draw_figure(const std::string& name, const std::vector<std::string>& defs, const Formats& formats,
                        const fs::path& scripts, const fs::path& out, const std::string& gnuplot) {
  const fs::path log = out / "logs" / (name + ".log");
  std::error_code ec;
  fs::remove(log, ec);
  std::string why;
  const auto list = find_figure(name)->animated ? std::vector<std::pair<std::string, std::string>>{{"gif", "gif"}} : formats.list;
  for (const auto& [term, ext] : list) {
    const fs::path file = out / (name + "." + ext);
    fs::remove(file, ec);
    std::string e;
    for (const auto& d : defs) e += d + "; ";
    e += "term = " + gp_string(term) + "; outfile = " + gp_string(file.string());
    int rc = 0;
    try {
      rc = wait_child(spawn({gnuplot, "-e", e, (scripts / (name + ".gp")).string()}, log));
    } catch (const std::exception& ex) {
      rc = 127;
      why = ex.what();
    }
    const bool good = rc == 0 && readable(file) && (ext != "png" || is_png(file));
    if (!good) {
      if (why.empty()) why = "gnuplot exit " + std::to_string(rc) + " for " + ext + ", see " + log.string();
    } else if (const std::string w = first_warning(log); !w.empty() && why.empty()) {
      // A warning is a figure that lies: "Skipping data file with no valid points" drew a
      // key entry for a curve that is not there.
      why = "gnuplot warned: " + w + " (" + log.string() + ")";
    }
  }
  return why;
}

}  // namespace

PlotReport plot_figures(const std::vector<std::string>& names_in, const PlotOptions& opts) {
  PlotReport rep;
  const std::vector<std::string> names = resolve_names(names_in, is_run_folder(opts.data));
  if (!fs::is_directory(opts.data)) throw_input_error("--data " + opts.data.string(), "not a folder");
  const fs::path scripts = figures_dir(opts.scripts);
  const fs::path out = opts.out.empty() ? opts.data / "figures" : opts.out;
  fs::create_directories(out / "logs");
  // One run's folder: its base-group figures, from tables made of its own files.
  fs::path data = opts.data;
  const bool one_run = is_run_folder(data);
  bool run_incomplete = false;
  std::string side_problem;  // why the side views cannot be drawn from this run
  if (one_run) {
    data = run_folder_view(opts.data, out / "logs" / "run_tables");
    // The side views read every snapshot: only when asked for, and a snapshot they cannot use
    // skips them (with its reason), not the figures that do not need it.
    if (std::find(names.begin(), names.end(), "side") != names.end() || std::find(names.begin(), names.end(), "movie") != names.end()) {
      try {
        write_side_view(opts.data, data);
      } catch (const InputError& e) {
        side_problem = e.what();
      }
    }
    run_incomplete = CsvTable::read(data / "results.csv").rows() == 0;
    rep.notes.push_back("one run's folder: the base figures from its batches.csv, summary.json and profile.csv");
  }
  const Formats formats = find_formats(opts, out, rep);
  if (!formats.gnuplot_found) {
    for (const auto& n : names) rep.skipped.push_back(n + ": gnuplot not found ('" + opts.gnuplot + "')");
    return rep;
  }
  for (const auto& name : names) {
    const FigureDef& f = *find_figure(name);
    const fs::path gdir = group_dir(data, f.group);
    if (!side_problem.empty() && (name == "side" || name == "movie")) {
      rep.skipped.push_back(name + ": " + side_problem);
      continue;
    }
    if (const std::string why = missing_data(f, gdir, opts.data, one_run, run_incomplete); !why.empty()) {
      rep.skipped.push_back(name + ": " + why);
      continue;
    }
    if (f.animated && !formats.gif) {
      rep.skipped.push_back(name + ": this gnuplot has no gif terminal");
      continue;
    }
    if (!fs::exists(scripts / (name + ".gp"))) {
      rep.failed.push_back(name + ": no script " + (scripts / (name + ".gp")).string());
      continue;
    }
    std::vector<std::string> defs;
    try {
      defs = figure_variables(f, gdir, scripts);
    } catch (const std::exception& e) {
      rep.failed.push_back(name + ": cannot read its data: " + e.what());
      continue;
    }
    if (const std::string why = draw_figure(name, defs, formats, scripts, out, opts.gnuplot); why.empty())
      rep.drawn.push_back(name);
    else
      rep.failed.push_back(name + ": " + why);
  }
  return rep;
}

}  // namespace hscell::campaign
