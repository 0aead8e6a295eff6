// Running and resuming campaigns with a fake case runner (a shell command that writes what
// `hscell run` writes), so that these tests take milliseconds: which cases run, which are
// skipped, what a half-written or changed case does, an interrupt, and the results table.
#include <gtest/gtest.h>

#include "common/atomic_file.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "campaign/driver.hpp"
#include "campaign/results.hpp"
#include "common/csv_table.hpp"

using namespace hscell;
using namespace hscell::campaign;

namespace {

struct Fake {
  std::string fail_folder;  // this case exits 3 without output
  double sleep_s = 0.0;
};

double param(const CaseJob& job, const std::string& key) {
  for (const auto& a : job.spec.params)
    if (a.key == key) return std::stod(a.value);
  return 0.0;
}

// kappa = wall.mu + 0.1 seed; batches: N = 30, 60 with kappa / 2 and kappa.
CaseCommand fake_command(std::shared_ptr<Fake> f) {
  return [f](const CaseJob& job, int) {
    const std::string d = job.dir.string();
    const double kappa = param(job, "wall.mu") + 0.1 * static_cast<double>(job.spec.seed);
    std::ostringstream s;
    s.precision(17);
    s << "echo run >> '" << d << "/runs.txt'; ";
    if (f->sleep_s > 0) s << "sleep " << f->sleep_s << "; ";
    if (job.spec.folder == f->fail_folder) s << "exit 3; ";
    s << "cp '" << d << "/input.toml' '" << d << "/scene.toml'; ";
    s << "printf 'batch,N,kappa\\n1,30," << kappa / 2 << "\\n2,60," << kappa << "\\n' > '" << d << "/batches.csv'; ";
    s << "printf '{\"complete\": true, \"N\": 60, \"kappa\": " << kappa << ", \"at_rest\": true}' > '" << d
      << "/summary.json'";
    return std::vector<std::string>{"/bin/sh", "-c", s.str()};
  };
}

int runs_of(const fs::path& case_dir) {
  std::ifstream in(case_dir / "runs.txt");
  int n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

class CampaignRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("hscell_campaign_resume_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_campaign(60);
    fake = std::make_shared<Fake>();
    opts.file = dir / "c.toml";
    opts.scale = "";
    opts.out = dir / "out";
    opts.jobs = 2;
    opts.plot = false;
    opts.quiet = true;
    opts.hscell_exe = HSCELL_BINARY;
    opts.command = fake_command(fake);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir);
  }
  void write_campaign(int grains) {
    std::ofstream(dir / "c.toml") << "name = \"t\"\nseeds = 3\n[set]\n\"pour.grains\" = " << grains
                                  << "\n[[sweep]]\n\"wall.mu\" = [0.1, 0.5]\n";
  }
  fs::path case_dir(const std::string& folder) const { return dir / "out" / "cases" / folder; }
  int run() { return run_campaign(opts, stop); }

  fs::path dir;
  std::shared_ptr<Fake> fake;
  CampaignOptions opts;
  std::atomic<bool> stop{false};
};

const std::vector<std::string> kFolders = {"wall.mu-0.1_seed-1", "wall.mu-0.1_seed-2", "wall.mu-0.1_seed-3",
                                           "wall.mu-0.5_seed-1", "wall.mu-0.5_seed-2", "wall.mu-0.5_seed-3"};

}  // namespace

TEST_F(CampaignRun, ResultsTableHasMeanAndStandardErrorPerPoint) {
  ASSERT_EQ(run(), 0);
  for (const auto& f : kFolders) EXPECT_EQ(runs_of(case_dir(f)), 1) << f;
  CsvTable r = CsvTable::read(dir / "out" / "results.csv");
  ASSERT_EQ(r.rows(), 2u);
  auto mu = r.column("wall.mu"), k = r.column("kappa"), ke = r.column("kappa_err"), n = r.column("seeds");
  // Seeds 1, 2, 3 add 0.1, 0.2, 0.3: mean wall.mu + 0.2, sample sd 0.1, standard error 0.1 / sqrt(3).
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(mu[i], i == 0 ? 0.1 : 0.5);
    EXPECT_NEAR(k[i], mu[i] + 0.2, 1e-14);
    EXPECT_NEAR(ke[i], 0.1 / std::sqrt(3.0), 1e-14);
    EXPECT_EQ(n[i], 3.0);
  }
  EXPECT_EQ(r.column("pour.grains")[0], 60.0);  // descriptive keys from the case's scene
  EXPECT_EQ(r.column("cell.w")[1], 6.0);
  EXPECT_EQ(r.column("at_rest")[0], 1.0);      // booleans as 1/0
  EXPECT_TRUE(std::isnan(r.column("F_b")[0]));  // a quantity no summary has
  CsvTable c = CsvTable::read(dir / "out" / "curves.csv");
  ASSERT_EQ(c.rows(), 4u);
  EXPECT_EQ(c.column("N"), (std::vector<double>{30, 60, 30, 60}));
  EXPECT_NEAR(c.column("kappa")[2], (0.5 + 0.2) / 2, 1e-14);
  EXPECT_NEAR(c.column("kappa_err")[3], 0.1 / std::sqrt(3.0), 1e-14);
}

TEST_F(CampaignRun, RerunRunsOnlyTheMissingCases) {
  fake->fail_folder = "wall.mu-0.5_seed-2";
  EXPECT_EQ(run(), 1);  // one case failed
  EXPECT_FALSE(fs::exists(case_dir("wall.mu-0.5_seed-2") / "summary.json"));
  EXPECT_TRUE(fs::exists(case_dir("wall.mu-0.5_seed-2") / "input.toml"));
  CsvTable r = CsvTable::read(dir / "out" / "results.csv");
  EXPECT_EQ(r.column("seeds"), (std::vector<double>{3, 2}));  // the failed seed left out of the mean
  // A half-written case: summary without "complete": true (a crash mid-run).
  std::ofstream(case_dir("wall.mu-0.1_seed-3") / "summary.json") << "{\"complete\": false, \"N\": 30}";
  // And a summary cut off in the middle.
  std::ofstream(case_dir("wall.mu-0.1_seed-1") / "summary.json") << "{\"complete\": tr";
  fake->fail_folder.clear();
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(runs_of(case_dir("wall.mu-0.1_seed-1")), 2);
  EXPECT_EQ(runs_of(case_dir("wall.mu-0.1_seed-2")), 1);
  EXPECT_EQ(runs_of(case_dir("wall.mu-0.1_seed-3")), 2);
  EXPECT_EQ(runs_of(case_dir("wall.mu-0.5_seed-1")), 1);
  EXPECT_EQ(runs_of(case_dir("wall.mu-0.5_seed-2")), 2);
  EXPECT_EQ(runs_of(case_dir("wall.mu-0.5_seed-3")), 1);
  // Everything done: a third run runs nothing.
  EXPECT_EQ(run(), 0);
  EXPECT_EQ(runs_of(case_dir("wall.mu-0.5_seed-3")), 1);
  r = CsvTable::read(dir / "out" / "results.csv");
  EXPECT_EQ(r.column("seeds"), (std::vector<double>{3, 3}));
}

TEST_F(CampaignRun, ChangedSceneRerunsEveryCase) {
  ASSERT_EQ(run(), 0);
  write_campaign(90);  // a changed [set] value: every scene.toml is now stale
  ASSERT_EQ(run(), 0);
  for (const auto& f : kFolders) EXPECT_EQ(runs_of(case_dir(f)), 2) << f;
  std::ifstream scene(case_dir(kFolders[0]) / "scene.toml");
  std::stringstream ss;
  ss << scene.rdbuf();
  EXPECT_NE(ss.str().find("grains = 90"), std::string::npos);
}

// A folder from an hscell that did not know a key yet (its scene.toml lacks the line) is the
// same run when the key's default is what the campaign asks now; a different value is not.
TEST_F(CampaignRun, FolderWrittenBeforeAKeyExistedIsStillDone) {
  ASSERT_EQ(run(), 0);
  const fs::path scene = case_dir(kFolders[0]) / "scene.toml";
  std::stringstream ss;
  ss << std::ifstream(scene).rdbuf();
  std::string text = ss.str();
  const auto at = text.find("sort_every = 0\n");
  ASSERT_NE(at, std::string::npos);
  write_file_atomic(scene, text.substr(0, at) + text.substr(at + 15));
  ASSERT_EQ(run(), 0);
  EXPECT_EQ(runs_of(case_dir(kFolders[0])), 1) << "rerun although only a defaulted key's line was missing";
  write_file_atomic(scene, text.substr(0, at) + "sort_every = 7\n" + text.substr(at + 15));
  ASSERT_EQ(run(), 0);
  EXPECT_EQ(runs_of(case_dir(kFolders[0])), 2) << "a different value of the key must rerun the case";
}

TEST_F(CampaignRun, InterruptedCampaignResumesWhereItStopped) {
  fake->sleep_s = 0.2;
  opts.jobs = 1;
  // Interrupt once the first case is done, as Ctrl-C would.
  std::thread watcher([&] {
    for (int i = 0; i < 500 && !stop; ++i) {
      if (fs::exists(case_dir(kFolders[0]) / "summary.json")) stop = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  const int code = run();
  watcher.join();
  EXPECT_EQ(code, 130);
  int started = 0;
  for (const auto& f : kFolders) started += runs_of(case_dir(f));
  EXPECT_GE(started, 1);
  EXPECT_LE(started, 2);  // nothing new starts after the interrupt
  stop = false;
  ASSERT_EQ(run(), 0);
  EXPECT_EQ(runs_of(case_dir(kFolders[0])), 1);  // finished before the interrupt: not run again
  for (std::size_t i = 1; i < kFolders.size(); ++i) EXPECT_GE(runs_of(case_dir(kFolders[i])), 1);
  int total = 0;
  for (const auto& f : kFolders) total += runs_of(case_dir(f));
  EXPECT_LE(total, 7);  // at most the one interrupted case ran twice
}

TEST_F(CampaignRun, JobsRunSideBySide) {
  fake->sleep_s = 0.5;
  opts.jobs = 6;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(), 0);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 6 * 0.5 * 0.6) << "six 0.5 s cases with --jobs 6 took " << s << " s";
}
