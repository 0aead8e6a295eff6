// The `hscell campaign` and `hscell plot` binaries on a tiny study (60-90 grain pours, all four
// figure groups): results, resume after Ctrl-C, MPI equal to the local run, Slurm scripts,
// every figure a valid PNG, missing data skipped with a message.
#include <gtest/gtest.h>

#include <algorithm>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "campaign/figures.hpp"
#include "common/csv_table.hpp"

using namespace hscell;
namespace fs = std::filesystem;

namespace {

// One folder for every test process (ctest runs them one at a time and empties it first, see
// CMakeLists.txt): the tiny study runs in the first and is resumed, with nothing left to run, by
// the others.
const fs::path kRoot = std::getenv("HSCELL_CAMPAIGN_TEST_DIR")
                           ? fs::path(std::getenv("HSCELL_CAMPAIGN_TEST_DIR"))
                           : fs::temp_directory_path() / ("hscell_campaign_cli_" + std::to_string(::getpid()));
const std::string kBin = HSCELL_BINARY;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command line, output to `log`; returns the exit code.
int sh(const std::string& cmd, const fs::path& log) {
  int st = std::system((cmd + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

const char* kTiny = R"(
[scale.tiny]
set = {"pour.grains" = 90, "pour.batch" = 30, "pour.min_settle_time" = 0.5, "cell.length" = 30.0, "cell.height" = 20.0}
)";

void write_study(const fs::path& d) {
  fs::create_directories(d);
  std::ofstream(d / "base.toml") << "name = \"base\"\nseeds = 2\n"
                                 << "[[fit]]\nname = \"janssen_sigma_b\"\nmodel = \"janssen-sqrt\"\ntable = \"curves\"\n"
                                 << "x = \"N\"\ny = \"sigma_b\"\nyerr = \"sigma_b_err\"\n"
                                 << "[[model]]\nname = \"heap\"\n[[model]]\nname = \"slab\"\nmodel = \"slab\"\n" << kTiny;
  std::ofstream(d / "mu_w.toml") << "name = \"mu_w\"\n[[sweep]]\n\"wall.mu\" = [0.1, 0.5]\n" << kTiny;
  std::ofstream(d / "mu_p.toml") << "name = \"mu_p\"\n[[sweep]]\n\"wall.mu\" = [0.5, 1.0]\n[[sweep]]\n"
                                 << "\"contact.mu\" = [0.1, 0.5]\n" << kTiny;
  std::ofstream(d / "w.toml") << "name = \"w\"\n[[sweep]]\n\"cell.w\" = [4.0, 6.0, 8.0, 10.0]\n"
                              << "[[fit]]\nname = \"theta_courrech\"\nmodel = \"courrech\"\nx = \"cell.w\"\ny = \"theta_deg\"\n"
                              << "[[fit]]\nname = \"theta_exponential\"\nmodel = \"exponential\"\nx = \"cell.w\"\ny = \"theta_deg\"\n"
                              << kTiny;
  std::ofstream(d / "study.toml") << "name = \"study\"\ninclude = [\"base.toml\", \"mu_w.toml\", \"mu_p.toml\", \"w.toml\"]\n"
                                  << "figures = \"all\"\n";
}

// Two tables equal in every value (NaN equal to NaN) but the timing columns, which differ
// from run to run.
void expect_same_untimed(const fs::path& a, const fs::path& b) {
  CsvTable ta = CsvTable::read(a), tb = CsvTable::read(b);
  ASSERT_EQ(ta.columns(), tb.columns());
  ASSERT_EQ(ta.rows(), tb.rows());
  for (const auto& c : ta.columns()) {
    if (c.rfind("wall_time_s", 0) == 0 || c.rfind("ns_per_particle_step", 0) == 0) continue;
    auto x = ta.column(c), y = tb.column(c);
    for (std::size_t i = 0; i < x.size(); ++i)
      EXPECT_TRUE(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i]))) << a << " " << c << " row " << i << ": " << x[i] << " vs " << y[i];
  }
}

class TinyStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    write_study(kRoot / "campaigns");
    // Each test is a process of its own, in an order ctest picks from earlier runs' times: the
    // first runs the study, the others resume it. The first's log is kept apart, as the one that
    // shows each case started.
    log_ = kRoot / (fs::exists(kRoot / "local") ? "resumed.log" : "first.log");
    const auto t0 = std::chrono::steady_clock::now();
    code_ = sh(kBin + " campaign " + (kRoot / "campaigns" / "study.toml").string() + " --scale tiny --out " +
                   (kRoot / "local").string() + " --jobs 2 --no-plot",
               log_);
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  static inline int code_ = -1;
  static inline double seconds_ = 0;
  static inline fs::path log_;
};

}  // namespace

TEST_F(TinyStudy, RunsEveryGroupAndWritesTables) {
  ASSERT_EQ(code_, 0) << slurp(log_);
  EXPECT_LT(seconds_, 60.0);
  struct G {
    const char* name;
    std::size_t points, cases;
  };
  for (G g : {G{"base", 1, 2}, G{"mu_w", 2, 2}, G{"mu_p", 4, 4}, G{"w", 4, 4}}) {
    const fs::path d = kRoot / "local" / g.name;
    CsvTable r = CsvTable::read(d / "results.csv");
    EXPECT_EQ(r.rows(), g.points) << g.name;
    std::size_t cases = 0;
    for (auto& e : fs::directory_iterator(d / "cases")) {
      cases += fs::exists(e.path() / "summary.json");
      // A case's progress can be followed in its log: a line per batch of its run.
      EXPECT_NE(slurp(e.path() / "log.txt").find("batch 3: N = 90"), std::string::npos) << e.path();
      EXPECT_NE(slurp(kRoot / "first.log").find(e.path().filename().string() + " started, its progress in "),
                std::string::npos);
    }
    EXPECT_EQ(cases, g.cases) << g.name;
    for (double n : r.column("N")) EXPECT_EQ(n, 90.0) << g.name;
    CsvTable c = CsvTable::read(d / "curves.csv");
    EXPECT_EQ(c.rows(), 3 * g.points) << g.name;  // three batches of 30
    // Each table says which hscell made it (issue 17), in a comment the readers skip; the
    // cases' summaries name the same commit.
    for (const char* table : {"results.csv", "curves.csv"}) {
      const std::string text = slurp(d / table);
      EXPECT_EQ(text.rfind("# hscell ", 0), 0u) << g.name << " " << table;
      const std::string first_line = text.substr(0, text.find('\n'));
      for (auto& e : fs::directory_iterator(d / "cases")) {
        if (!fs::exists(e.path() / "summary.json")) continue;
        auto j = nlohmann::json::parse(slurp(e.path() / "summary.json"));
        EXPECT_NE(first_line.find("commit " + j["git_commit"].get<std::string>()), std::string::npos) << first_line;
      }
    }
  }
  CsvTable base = CsvTable::read(kRoot / "local" / "base" / "results.csv");
  EXPECT_EQ(base.column("seeds")[0], 2.0);
  EXPECT_GT(base.column("kappa_err")[0], 0.0);  // two seeds give an error estimate
  // Every column of a case's batches.csv (the fitted line's kappa_fit, H_fit, ... too: a stale
  // build once dropped them) is in results.csv as the mean of the seeds' summaries.
  {
    const CsvTable b1 = CsvTable::read(kRoot / "local" / "base" / "cases" / "seed-1" / "batches.csv");
    const auto j1 = nlohmann::json::parse(slurp(kRoot / "local" / "base" / "cases" / "seed-1" / "summary.json"));
    const auto j2 = nlohmann::json::parse(slurp(kRoot / "local" / "base" / "cases" / "seed-2" / "summary.json"));
    for (const std::string& col : b1.columns()) {
      if (col == "batch") continue;
      ASSERT_TRUE(base.has_column(col)) << col;
      ASSERT_TRUE(base.has_column(col + "_err")) << col;
    }
    // (a pile too small for a line has none: null in the summary, nan in the table)
    for (const char* q : {"kappa", "kappa_fit", "H_fit", "L_fit", "sigma_v_fit"}) {
      std::vector<double> v;
      for (const auto* j : {&j1, &j2})
        if ((*j)[q].is_number()) v.push_back((*j)[q].get<double>());
      const double got = base.column(q)[0];
      if (v.empty()) EXPECT_TRUE(std::isnan(got)) << q;
      else EXPECT_NEAR(got, v.size() == 2 ? 0.5 * (v[0] + v[1]) : v[0], 1e-9) << q;
    }
  }
  EXPECT_TRUE(fs::exists(kRoot / "local" / "base" / "models" / "heap.csv"));
  EXPECT_TRUE(fs::exists(kRoot / "local" / "base" / "models" / "slab.csv"));
  // profiles.csv: each seed's profile.csv averaged row by row from the surface down.
  CsvTable prof = CsvTable::read(kRoot / "local" / "base" / "profiles.csv");
  CsvTable s1 = CsvTable::read(kRoot / "local" / "base" / "cases" / "seed-1" / "profile.csv");
  CsvTable s2 = CsvTable::read(kRoot / "local" / "base" / "cases" / "seed-2" / "profile.csv");
  ASSERT_GT(std::min(s1.rows(), s2.rows()), 4u);
  ASSERT_EQ(prof.rows(), std::max(s1.rows(), s2.rows()));
  for (std::size_t r = 0; r < std::min(s1.rows(), s2.rows()); ++r) {
    EXPECT_EQ(prof.column("seeds")[r], 2.0);
    const double a = s1.column("sigma_zz")[r], b = s2.column("sigma_zz")[r];
    EXPECT_NEAR(prof.column("sigma_zz")[r], 0.5 * (a + b), 1e-12 * (1.0 + std::abs(a + b))) << "row " << r;
    EXPECT_NEAR(prof.column("sigma_zz_err")[r], 0.5 * std::abs(a - b), 1e-12 * (1.0 + std::abs(a - b))) << "row " << r;
  }
  CsvTable mu_p = CsvTable::read(kRoot / "local" / "mu_p" / "results.csv");
  EXPECT_EQ(mu_p.column("wall.mu"), (std::vector<double>{0.5, 0.5, 1.0, 1.0}));
  EXPECT_EQ(mu_p.column("contact.mu"), (std::vector<double>{0.1, 0.5, 0.1, 0.5}));
}

TEST_F(TinyStudy, SecondRunRunsNothing) {
  ASSERT_EQ(code_, 0);
  const fs::path s = kRoot / "local" / "w" / "cases" / "cell.w-4.0_seed-1" / "summary.json";
  const auto before = fs::last_write_time(s);
  ASSERT_EQ(sh(kBin + " campaign " + (kRoot / "campaigns" / "study.toml").string() + " --scale tiny --out " +
                   (kRoot / "local").string() + " --no-plot",
               kRoot / "again.log"),
            0);
  EXPECT_NE(slurp(kRoot / "again.log").find("12 done; 0 to run"), std::string::npos) << slurp(kRoot / "again.log");
  EXPECT_EQ(fs::last_write_time(s), before);
}

TEST_F(TinyStudy, EveryFigureIsAValidPng) {
  ASSERT_EQ(code_, 0);
  const fs::path figs = kRoot / "local" / "figures";
  fs::remove_all(figs);
  // The campaign's own plot step (the study file says figures = "all").
  ASSERT_EQ(sh(kBin + " campaign " + (kRoot / "campaigns" / "study.toml").string() + " --scale tiny --out " +
                   (kRoot / "local").string(),
               kRoot / "plotted.log"),
            0)
      << slurp(kRoot / "plotted.log");
  EXPECT_NE(slurp(kRoot / "plotted.log").find("plot: 21 figures drawn"), std::string::npos) << slurp(kRoot / "plotted.log");
  for (const auto& name : campaign::figure_names()) {
    EXPECT_TRUE(campaign::is_png(figs / (name + ".png"))) << name << ": " << slurp(figs / "logs" / (name + ".log"));
    EXPECT_GT(fs::exists(figs / (name + ".pdf")) ? fs::file_size(figs / (name + ".pdf")) : 0u, 1000u) << name;
  }
  // hscell plot draws them again from the tables alone.
  ASSERT_EQ(sh(kBin + " plot all --data " + (kRoot / "local").string() + " --out " + (kRoot / "replot").string() +
                   " --no-pdf",
               kRoot / "plot.log"),
            0)
      << slurp(kRoot / "plot.log");
  EXPECT_NE(slurp(kRoot / "plot.log").find("21 drawn, 0 skipped, 0 failed"), std::string::npos) << slurp(kRoot / "plot.log");
  // No figure drew with a gnuplot warning (a warning is a failure: issue 17's cmp_kappa_w
  // datablock, read as no points, drew the study's reference as a key entry with no point).
  for (const auto& name : campaign::figure_names())
    EXPECT_EQ(slurp(kRoot / "replot" / "logs" / (name + ".log")).find("warning"), std::string::npos) << name;
  EXPECT_TRUE(campaign::is_png(kRoot / "replot" / "fig17.png"));
}

// hscell report: one HTML page of the whole study, rendered by a real headless browser
// (Debian's chromium, installed by scripts/setup): every figure it shows loads, each group and
// the study's claim are there, and every case link points at a folder that exists.
TEST_F(TinyStudy, ReportRendersInAHeadlessBrowserWithEveryFigure) {
  ASSERT_EQ(code_, 0);
  const fs::path data = kRoot / "local";
  fs::remove(data / "report.html");
  ASSERT_EQ(sh(kBin + " report --data " + data.string(), kRoot / "report.log"), 0) << slurp(kRoot / "report.log");
  EXPECT_NE(slurp(kRoot / "report.log").find("4 groups, 21 figures, 12 cases"), std::string::npos) << slurp(kRoot / "report.log");
  const std::string html = slurp(data / "report.html");
  for (const char* g : {"id=\"base\"", "id=\"mu_w\"", "id=\"mu_p\"", "id=\"w\"", "0.51 &plusmn; 0.01", "did not converge"})
    EXPECT_NE(html.find(g), std::string::npos) << g;
  // Every case link is a folder of this campaign.
  std::size_t links = 0;
  for (std::size_t at = html.find("<li><a href=\""); at != std::string::npos; at = html.find("<li><a href=\"", at + 1)) {
    const std::size_t b = at + 13, e = html.find('"', b);
    EXPECT_TRUE(fs::is_directory(data / html.substr(b, e - b))) << html.substr(b, e - b);
    ++links;
  }
  EXPECT_EQ(links, 12u);
  ASSERT_EQ(std::system("command -v chromium > /dev/null 2>&1"), 0) << "chromium is not installed (scripts/setup installs it)";
  const fs::path dom = kRoot / "report.dom";
  ASSERT_EQ(sh("chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --virtual-time-budget=10000 --dump-dom 'file://" +
                   fs::absolute(data / "report.html").string() + "' 2> " + (kRoot / "chromium.err").string(),
               dom),
            0)
      << slurp(kRoot / "chromium.err");
  const std::string d = slurp(dom);
  EXPECT_NE(d.find("data-images=\"21\" data-images-loaded=\"21\""), std::string::npos) << d.substr(0, 600);
  EXPECT_NE(d.find("All 21 figures loaded."), std::string::npos);
  // A figure that is not there shows as not loaded: the check can fail.
  fs::rename(data / "figures" / "fig07.png", data / "figures" / "fig07.png.away");
  ASSERT_EQ(sh("chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --virtual-time-budget=10000 --dump-dom 'file://" +
                   fs::absolute(data / "report.html").string() + "' 2> " + (kRoot / "chromium.err").string(),
               dom),
            0);
  fs::rename(data / "figures" / "fig07.png.away", data / "figures" / "fig07.png");
  EXPECT_NE(slurp(dom).find("1 of 21 figures did not load."), std::string::npos) << slurp(dom).substr(0, 600);
  // One group's folder: its own page, whose links resolve from where it is; a two-key sweep is
  // summed up along its inner key (contact.mu) for each outer value (wall.mu).
  ASSERT_EQ(sh(kBin + " report --no-plot --data " + (data / "mu_p").string(), kRoot / "report_mu_p.log"), 0)
      << slurp(kRoot / "report_mu_p.log");
  const std::string mu_p = slurp(data / "mu_p" / "report.html");
  EXPECT_NE(mu_p.find("wall.mu = 0.5: along contact.mu from 0.1 to 0.5"), std::string::npos) << mu_p;
  ASSERT_EQ(sh(kBin + " report --no-plot --data " + (data / "base").string(), kRoot / "report_base.log"), 0);
  const std::string base = slurp(data / "base" / "report.html");
  const std::size_t log_at = base.find("did not converge (<a href=\"");
  ASSERT_NE(log_at, std::string::npos);
  const std::size_t b = log_at + 27;
  EXPECT_TRUE(fs::exists(data / "base" / base.substr(b, base.find('"', b) - b))) << base.substr(b, 80);
  // A damaged campaign.json: exit 2, naming the file.
  fs::create_directories(kRoot / "damaged");
  std::ofstream(kRoot / "damaged" / "campaign.json") << "{\"name\": ";
  EXPECT_EQ(sh(kBin + " report --no-plot --data " + (kRoot / "damaged").string(), kRoot / "report_damaged.log"), 2);
  EXPECT_NE(slurp(kRoot / "report_damaged.log").find("campaign.json: is not a JSON object"), std::string::npos)
      << slurp(kRoot / "report_damaged.log");
  // Not a campaign's folder: exit 2, naming it.
  fs::create_directories(kRoot / "not_a_campaign");
  EXPECT_EQ(sh(kBin + " report --data " + (kRoot / "not_a_campaign").string(), kRoot / "report_bad.log"), 2);
  EXPECT_NE(slurp(kRoot / "report_bad.log").find("not a campaign's output folder"), std::string::npos) << slurp(kRoot / "report_bad.log");
}

TEST_F(TinyStudy, MissingDataIsSkippedWithAMessage) {
  ASSERT_EQ(code_, 0);
  // Only one group's folder: its figures are drawn, the others skipped, naming the file.
  ASSERT_EQ(sh(kBin + " plot all --data " + (kRoot / "local" / "mu_w").string() + " --out " +
                   (kRoot / "only_mu_w").string() + " --no-pdf",
               kRoot / "partial.log"),
            0)
      << slurp(kRoot / "partial.log");
  const std::string log = slurp(kRoot / "partial.log");
  EXPECT_NE(log.find("5 drawn, 16 skipped, 0 failed"), std::string::npos) << log;
  EXPECT_NE(log.find("skipped fig03: no data"), std::string::npos) << log;
  EXPECT_NE(log.find("curves.csv"), std::string::npos) << log;
  EXPECT_TRUE(campaign::is_png(kRoot / "only_mu_w" / "fig07.png"));
  EXPECT_FALSE(fs::exists(kRoot / "only_mu_w" / "fig03.png"));
  // An empty folder: everything skipped, which is a failure (issue 17: it said "0 drawn", exit 0).
  fs::create_directories(kRoot / "empty");
  ASSERT_EQ(sh(kBin + " plot fig14 --data " + (kRoot / "empty").string(), kRoot / "empty.log"), 1);
  EXPECT_NE(slurp(kRoot / "empty.log").find("skipped fig14: no data"), std::string::npos);
  EXPECT_NE(slurp(kRoot / "empty.log").find("hscell plot: error: nothing drawn from"), std::string::npos)
      << slurp(kRoot / "empty.log");
  // A group whose cases all failed: results.csv has its header only, which is no data either.
  fs::create_directories(kRoot / "header_only");
  std::ofstream(kRoot / "header_only" / "campaign.json") << "{\"name\": \"w\"}";
  std::ofstream(kRoot / "header_only" / "results.csv") << "point,cell.w,kappa,kappa_err\n";
  ASSERT_EQ(sh(kBin + " plot fig17 --data " + (kRoot / "header_only").string(), kRoot / "header.log"), 1)
      << slurp(kRoot / "header.log");
  EXPECT_NE(slurp(kRoot / "header.log").find("skipped fig17: no data"), std::string::npos) << slurp(kRoot / "header.log");
  // A figure that does not exist is bad input.
  EXPECT_EQ(sh(kBin + " plot fig7 --data " + (kRoot / "empty").string(), kRoot / "bad.log"), 2);
  EXPECT_NE(slurp(kRoot / "bad.log").find("did you mean"), std::string::npos) << slurp(kRoot / "bad.log");
}

TEST_F(TinyStudy, MpiRunEqualsLocalRun) {
  ASSERT_EQ(code_, 0);
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 ";
  const fs::path out = kRoot / "mpi";
  fs::remove_all(out);
  ASSERT_EQ(sh(env + "mpirun -np 2 " + kBin + " campaign " + (kRoot / "campaigns" / "mu_p.toml").string() +
                   " --scale tiny --out " + out.string() + " --mpi",
               kRoot / "mpi.log"),
            0)
      << slurp(kRoot / "mpi.log");
  expect_same_untimed(out / "results.csv", kRoot / "local" / "mu_p" / "results.csv");
  expect_same_untimed(out / "curves.csv", kRoot / "local" / "mu_p" / "curves.csv");
  // Both ranks ran cases (dynamic distribution): every case has a log, 4 complete summaries.
  int complete = 0;
  for (auto& e : fs::directory_iterator(out / "cases"))
    complete += slurp(e.path() / "summary.json").find("\"complete\": true") != std::string::npos;
  EXPECT_EQ(complete, 4);
}

TEST_F(TinyStudy, EmitsASlurmJobArray) {
  ASSERT_EQ(code_, 0);
  const fs::path out = kRoot / "slurm_out";
  fs::remove_all(out);
  ASSERT_EQ(sh(kBin + " campaign " + (kRoot / "campaigns" / "w.toml").string() + " --scale tiny --out " + out.string() +
                   " --emit-slurm",
               kRoot / "slurm.log"),
            0)
      << slurp(kRoot / "slurm.log");
  const std::string array = slurp(out / "slurm" / "cases.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=1-4\n"), std::string::npos) << array;
  EXPECT_NE(array.find(" run \"$CASE_DIR/input.toml\" --out \"$CASE_DIR\""), std::string::npos);
  // The cost of a full case is one measured number in one place (issue 17: this comment said
  // "2-3 core-hours" where the README measured 6.3 hours): the comment points there.
  EXPECT_EQ(array.find("core-hour"), std::string::npos) << array;
  EXPECT_NE(array.find("campaigns/README.md, \"Cost of full\""), std::string::npos) << array;
  const std::string readme = slurp(fs::path(HSCELL_SOURCE_DIR) / "campaigns" / "README.md");
  EXPECT_NE(readme.find("**Cost of `full`.**"), std::string::npos);
  EXPECT_NE(readme.find("took 22 828 s, 6.3 hours"), std::string::npos);
  std::istringstream list(slurp(out / "slurm" / "cases.txt"));
  std::string line;
  int n = 0;
  while (std::getline(list, line)) {
    ++n;
    EXPECT_TRUE(fs::exists(fs::path(line) / "input.toml")) << line;
  }
  EXPECT_EQ(n, 4);
  EXPECT_NE(slurp(out / "slurm" / "gather.sbatch").find("--no-run"), std::string::npos);
  EXPECT_EQ(sh("bash -n " + (out / "slurm" / "cases.sbatch").string() + " && bash -n " +
                   (out / "slurm" / "gather.sbatch").string(),
               kRoot / "bashn.log"),
            0);
  // An array task runs one case exactly as the campaign would: afterwards the campaign sees it done.
  ASSERT_EQ(sh("SLURM_ARRAY_TASK_ID=2 bash " + (out / "slurm" / "cases.sbatch").string(), kRoot / "task.log"), 0)
      << slurp(kRoot / "task.log");
  ASSERT_EQ(sh(kBin + " campaign " + (kRoot / "campaigns" / "w.toml").string() + " --scale tiny --out " + out.string() +
                   " --dry-run",
               kRoot / "dry.log"),
            0);
  EXPECT_NE(slurp(kRoot / "dry.log").find("1 done; 3 to run"), std::string::npos) << slurp(kRoot / "dry.log");
}

TEST(CampaignCli, CtrlCThenRerunFinishesOnlyTheMissingCases) {
  const fs::path d = kRoot / "interrupt";
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "c.toml") << "name = \"i\"\nseeds = 4\n"
                              << "[set]\n\"pour.grains\" = 240\n\"pour.batch\" = 30\n\"pour.min_settle_time\" = 0.5\n"
                              << "\"cell.length\" = 30.0\n\"cell.height\" = 20.0\n";
  const std::string out = (d / "out").string();
  pid_t pid = fork();
  if (pid == 0) {
    execl(kBin.c_str(), kBin.c_str(), "campaign", (d / "c.toml").c_str(), "--scale", "", "--out", out.c_str(), "--jobs",
          "1", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path first = d / "out" / "cases" / "seed-1" / "summary.json";
  for (int i = 0; i < 3000 && slurp(first).find("\"complete\": true") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // The next case has measured its first batch and written its checkpoint: stopped now, it
  // has one to resume from (eight batches: it is far from done).
  const fs::path second = d / "out" / "cases" / "seed-2" / "checkpoint.bin";
  for (int i = 0; i < 3000 && !fs::exists(second); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGINT);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  int done = 0;
  for (int s = 1; s <= 4; ++s)
    done += slurp(d / "out" / "cases" / ("seed-" + std::to_string(s)) / "summary.json").find("\"complete\": true") !=
            std::string::npos;
  ASSERT_GE(done, 1);
  ASSERT_LT(done, 4) << "the interrupt came too late to test anything";
  const auto t1 = fs::last_write_time(first);
  ASSERT_EQ(sh(kBin + " campaign " + (d / "c.toml").string() + " --scale '' --out " + out + " --jobs 1", d / "rerun.log"), 0);
  EXPECT_NE(slurp(d / "rerun.log").find(std::to_string(done) + " done"), std::string::npos) << slurp(d / "rerun.log");
  EXPECT_NE(slurp(d / "rerun.log").find(std::to_string(4 - done) + " to run"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(first), t1);
  EXPECT_EQ(CsvTable::read(d / "out" / "results.csv").column("seeds")[0], 4.0);
  // The case Ctrl-C stopped had saved a checkpoint, and continued from it: its log says so, and
  // it ends as the same case run in one go does.
  int resumed = 0;
  for (int s = 2; s <= 4; ++s) {
    const fs::path c = d / "out" / "cases" / ("seed-" + std::to_string(s));
    if (slurp(c / "log.txt").find("hscell: resuming") == std::string::npos) continue;
    ++resumed;
    const fs::path again = d / ("again-" + std::to_string(s));
    ASSERT_EQ(sh(kBin + " run '" + (c / "input.toml").string() + "' --quiet --out '" + again.string() + "'", d / "again.log"), 0)
        << slurp(d / "again.log");
    EXPECT_EQ(slurp(c / "batches.csv"), slurp(again / "batches.csv")) << c;
  }
  EXPECT_EQ(resumed, 1) << "the one case running at Ctrl-C resumes; those never started run";
}
