#include "campaign/driver.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "campaign/figures.hpp"
#include "campaign/mpi_runner.hpp"
#include "campaign/results.hpp"
#include "common/build_info.hpp"
#include "common/atomic_file.hpp"
#include "common/folder_lock.hpp"
#include "common/input_error.hpp"

namespace hscell::campaign {
namespace {

// A results table with the code it came from as its first line, a comment that hscell's CSV
// reader and gnuplot skip (each case's summary.json has the scene's hash).
void write_traced_table(const CsvTable& t, const fs::path& path) {
  write_file_atomic(path, "# hscell " + std::string(hscell_version()) + ", commit " + std::string(git_commit()) + "\n" +
                              t.to_string());
}

using clock_type = std::chrono::steady_clock;

struct Part {
  const CampaignSpec* spec;
  fs::path dir;
  std::vector<std::size_t> jobs;  // indices into the campaign's job list
};

void say(bool quiet, const std::string& s) {
  if (!quiet) std::fprintf(stderr, "%s\n", s.c_str());
}

void write_campaign_json(const Part& p, const std::vector<CaseJob>& jobs, const CampaignOptions& o) {
  nlohmann::json j;
  j["name"] = p.spec->name;
  j["scale"] = p.spec->scale;
  j["file"] = fs::absolute(p.spec->file).string();
  j["base"] = p.spec->base.empty() ? "" : fs::absolute(p.spec->base).string();
  j["seeds"] = p.spec->seeds;
  nlohmann::json cases = nlohmann::json::array();
  for (std::size_t i : p.jobs) {
    const CaseJob& c = jobs[i];
    nlohmann::json cj;
    cj["index"] = c.spec.index;
    cj["point"] = c.spec.point;
    cj["seed"] = c.spec.seed;
    cj["folder"] = fs::relative(c.dir, p.dir).string();
    nlohmann::json params = nlohmann::json::object();
    for (const auto& a : c.spec.params) params[a.key] = a.value;
    cj["params"] = params;
    cases.push_back(cj);
  }
  j["cases"] = cases;
  // The code the tables and figures of this folder come from (each case's summary.json has its
  // own, with its scene's hash).
  j["hscell_version"] = std::string(hscell_version());
  j["git_commit"] = std::string(git_commit());
  (void)o;
  fs::create_directories(p.dir);
  write_file_atomic(p.dir / "campaign.json", j.dump(2) + "\n");
}

// The column is usable as --yerr: present, finite and positive everywhere.
bool usable_yerr(const fs::path& table, const std::string& col) {
  try {
    CsvTable t = CsvTable::read(table);
    if (!t.has_column(col) || t.rows() == 0) return false;
    for (double v : t.column(col))
      if (!(std::isfinite(v) && v > 0)) return false;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// Fits and models of one part, each a child `hscell fit` / `hscell model`; logs beside them.
std::vector<std::string> post_process(const Part& p, const std::vector<CaseJob>& jobs, const fs::path& exe,
                                      bool quiet) {
  std::vector<std::string> problems;
  const CampaignSpec& s = *p.spec;
  if (!s.fits.empty()) fs::create_directories(p.dir / "fits");
  for (const FitSpec& f : s.fits) {
    const fs::path table = p.dir / (f.table + ".csv");
    const fs::path json = p.dir / "fits" / (f.name + ".json"), curve = p.dir / "fits" / (f.name + ".csv");
    const fs::path log = p.dir / "fits" / (f.name + ".log");
    std::error_code ec;
    for (const auto& old : {json, curve, log}) fs::remove(old, ec);
    std::vector<std::string> argv = {exe.string(), "fit", f.model, "--data", table.string(), "--x", f.x, "--y", f.y,
                                     "--out", json.string(), "--curve", curve.string()};
    std::string note;
    if (!f.yerr.empty()) {
      if (usable_yerr(table, f.yerr)) {
        argv.push_back("--yerr");
        argv.push_back(f.yerr);
      } else {
        note = " (without --yerr: '" + f.yerr + "' is not positive everywhere, e.g. one seed)";
      }
    }
    int code = wait_child(spawn(argv, log));
    if (code != 0) {
      fs::remove(json, ec);
      fs::remove(curve, ec);
      problems.push_back(s.name + ": fit " + f.name + " failed (exit " + std::to_string(code) + ", see " + log.string() + ")");
    } else {
      say(quiet, "  fit " + f.name + ": " + f.model + " of " + f.y + " against " + f.x + note + " -> " + json.string());
    }
  }
  if (!s.models.empty()) fs::create_directories(p.dir / "models");
  for (const ModelSpec& m : s.models) {
    const fs::path csv = p.dir / "models" / (m.name + ".csv"), log = p.dir / "models" / (m.name + ".log");
    std::error_code ec;
    fs::remove(csv, ec);
    fs::remove(log, ec);
    if (m.case_index >= p.jobs.size()) continue;
    const CaseJob& c = jobs[p.jobs[m.case_index]];
    if (case_state(c.dir, c.scene_text) != CaseState::done) {
      problems.push_back(s.name + ": model " + m.name + " skipped (case " + c.spec.folder + " is not done)");
      continue;
    }
    std::vector<std::string> argv = {exe.string(), "model", m.model, "--from-run", c.dir.string(), "--out", csv.string()};
    argv.insert(argv.end(), m.args.begin(), m.args.end());
    int code = wait_child(spawn(argv, log));
    if (code != 0) {
      fs::remove(csv, ec);
      problems.push_back(s.name + ": model " + m.name + " failed (exit " + std::to_string(code) + ", see " + log.string() + ")");
    } else {
      say(quiet, "  model " + m.name + ": " + m.model + " --from-run " + c.spec.folder + " -> " + csv.string());
    }
  }
  return problems;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void emit_slurm(const CampaignOptions& o, const fs::path& out, const std::vector<CaseJob>& jobs,
                const std::vector<std::size_t>& todo, const fs::path& exe) {
  const fs::path dir = fs::absolute(out / "slurm");
  fs::create_directories(dir / "logs");
  std::string list;
  for (std::size_t i : todo) {
    prepare_case(jobs[i]);
    list += fs::absolute(jobs[i].dir).string() + "\n";
  }
  write_file_atomic(dir / "cases.txt", list);
  const std::string n = std::to_string(todo.size());
  std::ostringstream a;
  a << "#!/bin/bash\n"
    << "# Written by `hscell campaign " << o.file.string() << " --scale " << o.scale << " --emit-slurm`:\n"
    << "# one array task per case not yet done (" << n << " of " << jobs.size() << "), each `hscell run` in its folder.\n"
    << "# Submit with scripts/slurm-campaign.sh (this array, then gather.sbatch after it), or by hand:\n"
    << "#   sbatch " << (dir / "cases.sbatch").string() << "\n"
    << "# Set --time from the measured cost of a full-scale case (campaigns/README.md, \"Cost of full\")\n"
    << "# with room to spare, and the partition/account lines to your cluster; options given to\n"
    << "# sbatch on its command line (e.g. --cpus-per-task=4, used as the case's threads) override these.\n"
    << "#SBATCH --job-name=hscell-" << o.file.stem().string() << "\n"
    << "#SBATCH --array=1-" << n << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --time=48:00:00\n"
    << "#SBATCH --output=" << (dir / "logs" / "case-%A_%a.out").string() << "\n"
    << "set -euo pipefail\n"
    << "CASE_DIR=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << shell_quote((dir / "cases.txt").string()) << ")\n"
    << "# A task killed at the time limit and submitted again continues from its checkpoint.\n"
    << "if [ -f \"$CASE_DIR/checkpoint.bin\" ] && cmp -s \"$CASE_DIR/input.toml\" \"$CASE_DIR/scene.toml\"; then\n"
    << "  exec " << shell_quote(exe.string()) << " run --resume \"$CASE_DIR\" --or-restart --quiet --threads \"${SLURM_CPUS_PER_TASK:-1}\"\n"
    << "fi\n"
    << "exec " << shell_quote(exe.string()) << " run \"$CASE_DIR/input.toml\" --out \"$CASE_DIR\" --overwrite --quiet --threads "
    << "\"${SLURM_CPUS_PER_TASK:-1}\"\n";
  write_file_atomic(dir / "cases.sbatch", a.str());
  std::ostringstream g;
  g << "#!/bin/bash\n"
    << "# Gathers the tables, runs the fits and models and draws the figures once the array is over\n"
    << "# (cases run nowhere here: --no-run; a failed case shows in the output and is rerun by\n"
    << "# emitting again).\n"
    << "#SBATCH --job-name=hscell-" << o.file.stem().string() << "-gather\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --time=01:00:00\n"
    << "#SBATCH --output=" << (dir / "logs" / "gather-%j.out").string() << "\n"
    << "exec " << shell_quote(exe.string()) << " campaign " << shell_quote(fs::absolute(o.file).string()) << " --scale "
    << shell_quote(o.scale) << " --out " << shell_quote(fs::absolute(out).string()) << " --no-run --quiet\n";
  write_file_atomic(dir / "gather.sbatch", g.str());
  fs::permissions(dir / "cases.sbatch", fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  fs::permissions(dir / "gather.sbatch", fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
}

fs::path output_folder(const CampaignSpec& spec, const CampaignOptions& o) {
  return o.out.empty() ? fs::path("runs") / (spec.name + (o.scale.empty() ? "" : "-" + o.scale)) : o.out;
}

fs::path hscell_executable(const CampaignOptions& o) {
  std::error_code ec;
  fs::path exe = o.hscell_exe.empty() ? fs::read_symlink("/proc/self/exe", ec) : o.hscell_exe;
  if (exe.empty()) throw std::runtime_error("cannot find the hscell executable (/proc/self/exe)");
  return exe;
}

// The parts (a campaign of campaigns runs each in out/<name>) and the one list of jobs.
struct CaseList {
  std::vector<Part> parts;
  std::vector<CaseJob> jobs;
};

CaseList list_cases(const CampaignSpec& spec, const fs::path& out) {
  CaseList l;
  if (spec.parts.empty()) l.parts.push_back({&spec, out, {}});
  for (const auto& p : spec.parts) l.parts.push_back({&p, out / p.name, {}});
  for (Part& p : l.parts)
    for (const CaseSpec& c : expand(*p.spec)) {
      p.jobs.push_back(l.jobs.size());
      l.jobs.push_back({c, p.dir / "cases" / c.folder, case_scene_text(*p.spec, c)});
    }
  return l;
}

struct FolderState {
  std::vector<std::size_t> todo;  // the jobs not done
  std::map<CaseState, int> count;
  int of(CaseState s) const {
    auto it = count.find(s);
    return it == count.end() ? 0 : it->second;
  }
};

FolderState judge_cases(const std::vector<CaseJob>& jobs) {
  FolderState f;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    CaseState st = case_state(jobs[i].dir, jobs[i].scene_text);
    f.count[st]++;
    if (st != CaseState::done) f.todo.push_back(i);
  }
  return f;
}

std::string state_summary(const CampaignSpec& spec, const CampaignOptions& o, const CaseList& cases,
                          const FolderState& f, const fs::path& out) {
  std::ostringstream m;
  m << "campaign " << spec.name << (o.scale.empty() ? "" : " (scale " + o.scale + ")") << ": " << cases.jobs.size()
    << " cases in " << cases.parts.size() << (cases.parts.size() == 1 ? " group" : " groups") << ", "
    << f.of(CaseState::done) << " done";
  if (f.of(CaseState::partial)) m << ", " << f.of(CaseState::partial) << " half-written (rerun)";
  if (f.of(CaseState::stale)) m << ", " << f.of(CaseState::stale) << " with another scene (rerun)";
  m << "; " << f.todo.size() << " to run -> " << out.string();
  return m.str();
}

void print_case_states(const std::vector<CaseJob>& jobs) {
  for (std::size_t i = 0; i < jobs.size(); ++i)
    std::printf("%-8s %s\n", state_name(case_state(jobs[i].dir, jobs[i].scene_text)), jobs[i].dir.c_str());
}

// The cases to run as a list of their own; the report's indices are turned back into the campaign's.
RunReport run_todo_locally(const CampaignOptions& o, const std::vector<CaseJob>& jobs,
                           const std::vector<std::size_t>& todo, const CaseCommand& command,
                           const CaseFinished& on_finished, std::atomic<bool>& stop) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<CaseJob> list;
  for (std::size_t i : todo) list.push_back(jobs[i]);
  LocalOptions lo;
  lo.jobs = o.jobs > 0 ? o.jobs : cores;
  lo.jobs = std::min<int>(lo.jobs, static_cast<int>(list.size()));
  lo.threads = o.threads > 0 ? o.threads : (lo.jobs > 1 ? 1 : cores);
  auto local_finished = [&](std::size_t j, int code, bool done) { on_finished(todo[j], code, done); };
  RunReport report = run_local(list, lo, command, local_finished, stop);
  for (auto& r : report.ran) r = todo[r];
  for (auto& r : report.failed) r = todo[r];
  return report;
}

// Every rank takes part over MPI, with cases to run or none; locally only when some are left.
RunReport run_cases(const CampaignOptions& o, const MpiSession* mpi, const std::vector<CaseJob>& jobs,
                    const std::vector<std::size_t>& todo, const fs::path& exe, bool quiet, std::atomic<bool>& stop) {
  const CaseCommand command = o.command ? o.command : hscell_run_command(exe);
  CampaignProgress progress(Progress::detect(quiet), jobs.size(), jobs.size() - todo.size());
  std::map<std::size_t, clock_type::time_point> started;
  auto on_finished = [&](std::size_t j, int code, bool done) {
    if (code == -1) {
      started[j] = clock_type::now();
      progress.started(jobs[j]);
      return;
    }
    double secs = started.count(j) ? std::chrono::duration<double>(clock_type::now() - started[j]).count() : 0.0;
    progress.finished(jobs[j], code, done, secs);
  };
  if (mpi) {
    const int threads = o.threads > 0 ? o.threads : 1;
    RunReport report = run_mpi(*mpi, jobs, todo, threads, command, on_finished, stop);
    mpi->barrier();
    return report;
  }
  if (todo.empty()) return {};
  return run_todo_locally(o, jobs, todo, command, on_finished, stop);
}

void say_run_time(const RunReport& report, clock_type::time_point t0, bool quiet) {
  const double run_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  char buf[160];
  std::snprintf(buf, sizeof buf, "ran %zu cases in %.1f s (%zu failed)%s", report.ran.size(), run_s,
                report.failed.size(), report.interrupted ? ", interrupted" : "");
  say(quiet, buf);
}

void write_part_tables(const Part& p, const std::vector<CaseJob>& jobs, bool quiet) {
  std::vector<CaseJob> list;
  for (std::size_t i : p.jobs) list.push_back(jobs[i]);
  Tables t = gather_tables(*p.spec, list);
  write_traced_table(t.results, p.dir / "results.csv");
  write_traced_table(t.curves, p.dir / "curves.csv");
  if (t.profiles.rows() > 0) {
    write_traced_table(t.profiles, p.dir / "profiles.csv");
  } else {
    std::error_code ec;
    fs::remove(p.dir / "profiles.csv", ec);  // not an earlier gather's, for cases since rerun
  }
  say(quiet, p.spec->name + ": " + std::to_string(t.results.rows()) + " points in " + (p.dir / "results.csv").string() +
                 ", " + std::to_string(t.curves.rows()) + " rows in curves.csv" +
                 (t.points_without_data.empty() ? "" : " (" + std::to_string(t.points_without_data.size()) + " points without a complete case)"));
}

// An interrupted campaign still gathers what it has, but fits and models wait for the missing cases.
std::vector<std::string> gather_and_post_process(const CaseList& cases, const fs::path& exe, bool quiet,
                                                 bool interrupted) {
  std::vector<std::string> problems;
  for (const Part& p : cases.parts) {
    write_part_tables(p, cases.jobs, quiet);
    if (interrupted) continue;
    auto pp = post_process(p, cases.jobs, exe, quiet);
    problems.insert(problems.end(), pp.begin(), pp.end());
  }
  return problems;
}

// The figures the campaign and its parts ask for; the ones that failed are returned as problems.
std::vector<std::string> plot_campaign(const CampaignSpec& spec, const fs::path& out, const fs::path& scripts,
                                       bool quiet) {
  std::vector<std::string> problems;
  std::vector<std::string> figs = spec.figures;
  for (const auto& p : spec.parts) figs.insert(figs.end(), p.figures.begin(), p.figures.end());
  if (figs.empty()) return problems;
  PlotOptions po;
  po.data = out;
  po.scripts = scripts;
  PlotReport pr = plot_figures(figs, po);
  for (const auto& n : pr.notes) say(quiet, "plot: " + n);
  for (const auto& s : pr.skipped) say(quiet, "plot: skipped " + s);
  for (const auto& f : pr.failed) problems.push_back("plot: " + f);
  say(quiet, "plot: " + std::to_string(pr.drawn.size()) + " figures drawn in " + (out / "figures").string());
  return problems;
}

int warn_and_exit_code(const std::vector<std::string>& problems, const RunReport& report) {
  for (const auto& pr : problems) std::fprintf(stderr, "hscell campaign: warning: %s\n", pr.c_str());
  if (report.interrupted) {
    std::fprintf(stderr, "hscell campaign: interrupted; run the same command again to finish the missing cases\n");
    return 130;
  }
  return report.failed.empty() ? 0 : 1;
}

}  // namespace

int run_campaign(const CampaignOptions& o, std::atomic<bool>& stop) {
  std::unique_ptr<MpiSession> mpi;
  if (o.mpi) mpi = std::make_unique<MpiSession>();
  const bool root = !mpi || mpi->rank() == 0;
  const bool quiet = o.quiet || !root;

  const CampaignSpec spec = load_campaign(o.file, o.scale);
  const fs::path out = output_folder(spec, o);
  const fs::path exe = hscell_executable(o);
  const CaseList cases = list_cases(spec, out);

  // Rank 0 judges the folder; the other ranks get their cases from it (mpi_runner.hpp).
  std::vector<std::size_t> todo;
  // One campaign at a time in a folder (its cases have their own locks, common/folder_lock.hpp).
  std::optional<FolderLock> lock;
  if (root) {
    // A dry run only looks: it writes nothing, not even campaign.json.
    if (!o.dry_run) {
      fs::create_directories(out);
      lock.emplace(out, "--out");
      for (const Part& p : cases.parts) write_campaign_json(p, cases.jobs, o);
    }
    FolderState f = judge_cases(cases.jobs);
    say(quiet, state_summary(spec, o, cases, f, out));
    todo = std::move(f.todo);
  }

  if (o.dry_run) {
    if (root) print_case_states(cases.jobs);
    return 0;
  }
  if (o.emit_slurm) {
    if (!root) return 0;
    emit_slurm(o, out, cases.jobs, todo, exe);
    std::printf("wrote %s/slurm/cases.sbatch (%zu array tasks) and gather.sbatch; submit with scripts/slurm-campaign.sh %s\n",
                fs::absolute(out).c_str(), todo.size(), fs::absolute(out).c_str());
    return 0;
  }

  const auto t0 = clock_type::now();
  const RunReport report = o.run ? run_cases(o, mpi.get(), cases.jobs, todo, exe, quiet, stop) : RunReport{};
  if (!root) return 0;
  if (o.run && !todo.empty()) say_run_time(report, t0, quiet);

  std::vector<std::string> problems = gather_and_post_process(cases, exe, quiet, report.interrupted);
  if (!report.interrupted && o.plot) {
    const std::vector<std::string> failed = plot_campaign(spec, out, o.figures, quiet);
    problems.insert(problems.end(), failed.begin(), failed.end());
  }
  return warn_and_exit_code(problems, report);
}

}  // namespace hscell::campaign
