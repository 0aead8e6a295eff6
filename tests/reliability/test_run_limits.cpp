// Inputs that once hung, crashed or exhausted memory (issue 19): each is refused up front with
// exit code 2, a message naming the key and the limit, and no output folder; each test is
// bounded by `timeout` so that a regression fails instead of hanging the suite.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "private_folder.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

class RunLimits : public PrivateFolderTest {
 protected:
  // hscell ARGS under `timeout 10`: a hang ends as exit 124, a crash as 128 + signal.
  static CommandResult bounded(const std::string& args) {
    std::string cmd = "timeout -s KILL 10 '" + std::string(HSCELL_BINARY) + "' " + args + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    const int status = ::pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
  }

  void expect_refused(const std::string& args, const std::vector<std::string>& expect, const fs::path& out) {
    auto r = bounded(args);
    EXPECT_EQ(r.exit_code, 2) << "hscell " << args.substr(0, 300) << "\n" << r.output.substr(0, 2000);
    for (const std::string& e : expect)
      EXPECT_NE(r.output.find(e), std::string::npos) << "message lacks '" << e << "':\n" << r.output.substr(0, 2000);
    EXPECT_FALSE(fs::exists(out)) << out << " was created";
  }

};

std::string deep_key(std::size_t parts) {
  std::string k = "a";
  k.reserve(2 * parts);
  for (std::size_t i = 1; i < parts; ++i) k += ".a";
  return k;
}

}  // namespace

// `a.a.a....a = 1` fifty thousand deep crashed inside toml++ (exit 139) in run and campaign.
TEST_F(RunLimits, DeeplyNestedKeysAreRefusedBeforeParsing) {
  const fs::path out = dir_ / "out";
  const fs::path scene = write("deep.toml", deep_key(50000) + " = 1\n");
  expect_refused("run " + q(scene) + " --out " + q(out) + " --quiet", {"deep.toml:1", "tables nested"}, out);
  const fs::path camp = write("camp.toml", "name = \"c\"\n" + deep_key(50000) + " = 1\n");
  expect_refused("campaign " + q(camp) + " --out " + q(out) + " --quiet", {"camp.toml:2", "tables nested"}, out);
  expect_refused("run --set 'cell.w=" + std::string(200, '[') + "' --out " + q(out) + " --quiet", {"--set", "tables nested"}, out);
}

// `model --from-run` reads the run folder's scene.toml through the same bound.
TEST_F(RunLimits, ADeeplyNestedSceneOfARunFolderIsRefusedByModel) {
  const fs::path run = dir_ / "run";
  fs::copy(fs::path(HSCELL_SOURCE_DIR) / "tests/continuum/data/pour_w6", run, fs::copy_options::recursive);
  std::ofstream(run / "scene.toml", std::ios::trunc) << deep_key(50000) << " = 1\n";
  const fs::path out = dir_ / "heap.csv";
  expect_refused("model heap --from-run " + q(run) + " --out " + q(out), {"scene.toml:1", "tables nested"}, out);
}

// Each of these hung or ended in std::bad_alloc after tens of seconds, leaving scene.toml.
TEST_F(RunLimits, AbsurdSizesAreRefusedUpFront) {
  const fs::path out = dir_ / "out";
  struct Case {
    std::string set;
    std::vector<std::string> expect;
  };
  for (const Case& c : std::vector<Case>{
           // (in a flat cell long enough for the heap, so that the scene check's capacity test passes)
           {"pour.grains=1000000000000 --set cell.length=1e6 --set pour.rough_bottom=false",
            {"pour.grains", "1e+12 particles", "more than the 2e+09 hscell can index"}},
           {"pour.grains=3000000 --set cell.length=2000 --set pour.rough_bottom=false",
            {"pour.grains", "3e+06 particles", "more than the 2e+06 a run may have", "--force"}},
           {"pour.batch=100000000", {"pour.batch", "1e+08 grains in one batch", "--force"}},
           {"run.dt=1e-300", {"run.dt", "steps", "more than the 1e+15"}},
           {"cell.w=1e308", {"cell.length, cell.w", "rough bottom", "more than the 2e+09"}},
           {"cell.length=1e7", {"cell.length, cell.w", "GB, more than this machine's"}},
       }) {
    expect_refused("run --set " + c.set + " --out " + q(out) + " --quiet", c.expect, out);
    // The hard limits hold with --force too; the soft ones say --force lifts them.
  }
  expect_refused("run --set cell.length=1e7 --force --out " + q(out) + " --quiet", {"cell.length, cell.w", "GB"}, out);
  const fs::path free = write("free.toml", "protocol = \"free\"\n[run]\nduration = 1e7\n[[particle]]\nx = [0.0, 0.0, 5.0]\n");
  expect_refused("run " + q(free) + " --out " + q(out) + " --quiet", {"run.duration, run.dt", "5e+09 steps", "--force"}, out);
}

// --force lifts a soft limit: the same long free run starts, and stops on SIGINT with exit 130.
TEST_F(RunLimits, ForceRunsPastASoftLimit) {
  const fs::path free = write("free.toml", "protocol = \"free\"\n[run]\nduration = 1e7\n[[particle]]\nx = [0.0, 0.0, 5.0]\n");
  const fs::path out = dir_ / "out";
  const int status = run_and_signal_once("run " + q(free) + " --force --out " + q(out) + " --quiet",
                                         out / "scene.toml", SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
}

// The watchdog's kinetic-energy bound is what the scene can give: a grain falling with no floor
// below it gains without end, and one falling from high onto a floor gains what the floor
// allows, not what its own starting height does (both were once stopped as "unstable", the
// first as soon as it fell faster than 1.4: the signal test above lost that race once free
// runs got faster).
TEST_F(RunLimits, AFreeFallIsNotAnInstability) {
  const fs::path no_floor = write("fall.toml", "protocol = \"free\"\n[run]\nduration = 4.0\n[[particle]]\nx = [0.0, 0.0, 5.0]\n");
  auto r = bounded("run " + q(no_floor) + " --out " + q(dir_ / "a") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const fs::path floor = write("floor.toml",
                               "protocol = \"free\"\n[run]\nduration = 12.0\n[[particle]]\nx = [0.0, 0.0, 50.0]\n"
                               "[[plane]]\nname = \"floor\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n");
  r = bounded("run " + q(floor) + " --out " + q(dir_ / "b") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(RunLimits, ModelPointsAreBounded) {
  const fs::path out = dir_ / "profile.csv";
  expect_refused("model slab --points 100000000 --out " + q(out), {"--points", "100000000"}, out);
  expect_refused("model heap --theta 25 --n-max 40000 --points 100000000 --out " + q(out), {"--points", "100000000"}, out);
}

// A closed terminal (SIGHUP) stops a run as Ctrl-C does: exit 130, with a checkpoint to resume.
TEST_F(RunLimits, HangupStopsARunWithACheckpoint) {
  const fs::path out = dir_ / "out";
  const std::string args = "run --set pour.grains=120 --set pour.batch=30 --set cell.length=20 --set cell.height=15 "
                           "--set pour.min_settle_time=0.5 --checkpoint-every 0.05 --quiet --out " + q(out);
  const int status = run_and_signal_once(args, out / "checkpoint.bin", SIGHUP);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  const auto r = run_hscell("run --resume " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}
