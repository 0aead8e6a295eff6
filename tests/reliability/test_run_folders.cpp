// A run folder holds one run (issue 19): a lock for the life of the run refuses a second live
// process, a folder of another run is refused unless --overwrite (which clears it first), a
// finished pour resumed changes nothing, a killed run's temporary files are cleaned up, and a
// campaign's cases die with the campaign.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "private_folder.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

const std::string kTinyPour =
    " --set pour.grains=30 --set pour.batch=30 --set cell.length=20 --set cell.height=15 --set pour.min_settle_time=0.5 --quiet";
const std::string kFreeScene =
    "protocol = \"free\"\n[run]\nduration = 0.2\n[output]\ntrajectory_every = 10\nwalls_every = 10\n"
    "[[plane]]\nname = \"floor\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n[[particle]]\nx = [0.0, 0.0, 2.0]\n";

// A grain resting on a floor for a long time: a run that lasts until it is stopped.
const std::string kSlowScene =
    "protocol = \"free\"\n[run]\nduration = 100000.0\n[[plane]]\nname = \"floor\"\npoint = [0.0, 0.0, 0.0]\n"
    "normal = [0.0, 0.0, 1.0]\n[[particle]]\nx = [0.0, 0.0, 0.5]\n";

// Whether this process could take the folder's lock now (no live run holds it).
bool lock_is_free(const fs::path& folder) {
  const int fd = ::open((folder / ".hscell.lock").c_str(), O_RDWR);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

bool wait_for(const std::function<bool()>& condition, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

class RunFolders : public PrivateFolderTest {
 protected:
  // Starts a campaign of one endless case in camp_out/; returns its pid and, once the case's
  // folder holds `marker` (its scene.toml, or its own lock; empty after 10 s without), that folder.
  std::pair<pid_t, fs::path> slow_campaign(const std::string& marker) {
    write("slow.toml", kSlowScene);
    const fs::path camp = write("camp.toml", "name = \"c\"\nbase = \"slow.toml\"\n");
    const fs::path out = dir_ / "camp_out";
    const pid_t campaign = start_hscell("campaign " + q(camp) + " --out " + q(out) + " --jobs 1 --quiet");
    fs::path case_dir;
    wait_for(
        [&] {
          std::error_code ec;
          for (const auto& e : fs::recursive_directory_iterator(out, ec))
            if (e.path().filename() == marker && e.path().parent_path() != out) return case_dir = e.path().parent_path(), true;
          return false;
        },
        10);
    return {campaign, case_dir};
  }
};

}  // namespace

// A free run's trajectory.csv and walls.csv once stayed beside a later pour's batches.csv.
TEST_F(RunFolders, AFolderOfAnotherRunIsRefusedUnlessOverwrite) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_hscell("run " + q(write("free.toml", kFreeScene)) + " --out " + q(out) + " --quiet").exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "trajectory.csv"));
  const std::string free_scene = read_text(out / "scene.toml");

  auto r = run_hscell("run --out " + q(out) + kTinyPour);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds the files of another run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(out / "scene.toml"), free_scene);
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(out / "batches.csv"));

  r = run_hscell("run --out " + q(out) + " --overwrite" + kTinyPour);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "batches.csv"));
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(out / "walls.csv"));
}

// The same scene again in its own folder is a rerun, not another run.
TEST_F(RunFolders, TheSameSceneRunsAgainInItsFolder) {
  const fs::path out = dir_ / "out", scene = write("free.toml", kFreeScene);
  ASSERT_EQ(run_hscell("run " + q(scene) + " --out " + q(out) + " --quiet").exit_code, 0);
  const auto r = run_hscell("run " + q(scene) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Two processes on one --out both exited 0, leaving run B's scene.toml with run A's batches.csv.
TEST_F(RunFolders, ASecondLiveProcessIsRefusedAndAKilledOneReleasesTheFolder) {
  const fs::path out = dir_ / "out";
  const fs::path slow = write("slow.toml", kSlowScene);
  const pid_t first = start_hscell("run " + q(slow) + " --out " + q(out) + " --quiet");
  ASSERT_TRUE(wait_for([&] { return fs::exists(out / "scene.toml"); }, 10));
  const auto r = run_hscell("run " + q(slow) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another hscell process (pid " + std::to_string(first) + ") is running in this folder"),
            std::string::npos)
      << r.output;
  const auto again = run_hscell("run --resume " + q(out) + " --quiet");
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_FALSE(lock_is_free(out));
  signal_and_wait(first, SIGKILL);
  EXPECT_TRUE(lock_is_free(out)) << "kill -9 must not leave the folder locked";
}

// --resume of a finished pour once rewrote summary.json with "walls": null.
TEST_F(RunFolders, ResumingAFinishedPourChangesNothing) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_hscell("run --out " + q(out) + kTinyPour).exit_code, 0);
  const std::string summary = read_text(out / "summary.json"), batches = read_text(out / "batches.csv");
  const auto when = fs::last_write_time(out / "summary.json");
  const auto r = run_hscell("run --resume " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("complete pour"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(out / "summary.json"), summary);
  EXPECT_EQ(read_text(out / "batches.csv"), batches);
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), when);
}

// A kill between writing "checkpoint.bin.tmp.PID" and renaming it left the file for good.
TEST_F(RunFolders, OrphanTemporariesAreRemovedAtTheNextStart) {
  const fs::path out = dir_ / "out", scene = write("free.toml", kFreeScene);
  ASSERT_EQ(run_hscell("run " + q(scene) + " --out " + q(out) + " --quiet").exit_code, 0);
  write("out/checkpoint.bin.tmp.999999", "half a checkpoint");
  write("out/batches.csv.tmp.4242", "half a table");
  write("out/notes.tmp.txt", "not ours");
  ASSERT_EQ(run_hscell("run " + q(scene) + " --out " + q(out) + " --quiet").exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin.tmp.999999"));
  EXPECT_FALSE(fs::exists(out / "batches.csv.tmp.4242"));
  EXPECT_TRUE(fs::exists(out / "notes.tmp.txt"));
}

// A campaign killed with kill -9 left its cases running; a rerun wrote into the same folders.
TEST_F(RunFolders, CampaignCasesDieWithTheirCampaignAndASecondCampaignIsRefused) {
  const auto [campaign, case_dir] = slow_campaign("scene.toml");
  ASSERT_FALSE(case_dir.empty());
  const fs::path out = dir_ / "camp_out", camp = dir_ / "camp.toml";
  ASSERT_TRUE(wait_for([&] { return fs::exists(case_dir / ".hscell.lock") && !lock_is_free(case_dir); }, 10));
  const auto second = run_hscell("campaign " + q(camp) + " --out " + q(out) + " --jobs 1 --quiet");
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("another hscell process"), std::string::npos) << second.output;
  const auto into_case = run_hscell("run " + q(dir_ / "slow.toml") + " --out " + q(case_dir) + " --overwrite --quiet");
  EXPECT_EQ(into_case.exit_code, 2) << into_case.output;

  signal_and_wait(campaign, SIGKILL);
  EXPECT_TRUE(wait_for([&] { return lock_is_free(case_dir); }, 8)) << "the case still runs after its campaign was killed";
}

// A batches.csv row edited by hand (same row count) was kept by a resumed run as if measured.
TEST_F(RunFolders, ResumeRefusesBatchRowsEditedAfterTheCheckpoint) {
  const fs::path out = dir_ / "out";
  const std::string pour = "run --out " + q(out) +
                           " --set pour.grains=300 --set pour.batch=30 --set cell.length=20 --set cell.height=15 "
                           "--set pour.min_settle_time=0.5 --quiet";
  const pid_t pid = start_hscell(pour);
  ASSERT_TRUE(wait_for([&] { return fs::exists(out / "batches.csv") && fs::exists(out / "checkpoint.bin"); }, 60));
  const int status = signal_and_wait(pid, SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130) << "the pour ended before it could be interrupted";
  // The time of the first batch, 1 larger: a row still parses, with the same count.
  std::string text = read_text(out / "batches.csv");
  const auto row = text.find('\n') + 1;
  const auto t_at = text.find(',', text.find(',', row) + 1) + 1;
  text.insert(t_at, "1");
  std::ofstream(out / "batches.csv", std::ios::binary | std::ios::trunc) << text;
  const auto r = run_hscell("run --resume " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("batches.csv: its first"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(edited?)"), std::string::npos) << r.output;
}

// A closed terminal stops a campaign as Ctrl-C does: its cases checkpoint, it exits 130.
TEST_F(RunFolders, HangupStopsACampaignAndItsCases) {
  const auto [campaign, case_dir] = slow_campaign(".hscell.lock");
  ASSERT_FALSE(case_dir.empty());
  const fs::path out = dir_ / "camp_out", camp = dir_ / "camp.toml";
  ASSERT_TRUE(wait_for([&] { return !lock_is_free(case_dir); }, 10));
  const int status = signal_and_wait(campaign, SIGHUP);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(lock_is_free(case_dir));
  EXPECT_TRUE(fs::exists(case_dir / "checkpoint.bin"));
}
