// Checkpoint and restart: a pour killed (SIGKILL) at random moments and resumed, as often as
// it takes, ends with the same batches.csv, byte for byte, as a pour never interrupted; a
// folder killed before its first checkpoint starts again; a damaged, truncated, foreign or
// mismatched checkpoint is refused with exit code 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

const std::string kPour =
    " --set pour.grains=120 --set pour.batch=30 --set cell.length=20 --set cell.height=15"
    " --set pour.min_settle_time=0.5 --checkpoint-every 0.05 --quiet";

// Starts hscell in the background and kills it with SIGKILL after `seconds`.
void run_and_kill(const std::string& args, double seconds) {
  pid_t pid = ::fork();
  if (pid == 0) {
    std::string cmd = std::string("exec '") + HSCELL_BINARY + "' " + args + " > /dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

const fs::path& reference() {
  static const fs::path dir = [] {
    fs::path d = fresh_dir("resume_reference");
    auto r = run_hscell("run --out '" + d.string() + "'" + kPour);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

}  // namespace

TEST(Resume, KilledAtRandomMomentsAndResumedEqualsUninterrupted) {
  const std::string want = read_text(reference() / "batches.csv");
  ASSERT_FALSE(want.empty());
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> when(0.05, 0.6);
  int resumed_from_checkpoint = 0;
  for (int trial = 0; trial < 3; ++trial) {
    fs::path d = fresh_dir("resume_" + std::to_string(trial));
    run_and_kill("run --out '" + d.string() + "'" + kPour, when(rng));
    // Resume, killed again now and then, until it completes.
    for (int attempt = 0; attempt < 20; ++attempt) {
      if (fs::exists(d / "checkpoint.bin")) ++resumed_from_checkpoint;
      // Killed before it even wrote its scene: nothing to resume, the run is started again.
      const std::string cmd = fs::exists(d / "scene.toml") ? "run --resume '" + d.string() + "' --quiet"
                                                           : "run --out '" + d.string() + "'" + kPour;
      if (attempt % 2 == 0) {
        run_and_kill(cmd, when(rng));
        continue;
      }
      auto r = run_hscell(cmd);
      ASSERT_EQ(r.exit_code, 0) << r.output;
      break;
    }
    EXPECT_EQ(read_text(d / "batches.csv"), want) << "trial " << trial;
    auto a = nlohmann::json::parse(read_text(reference() / "summary.json"));
    auto b = nlohmann::json::parse(read_text(d / "summary.json"));
    for (const char* k : {"N", "F_b", "F_v", "kappa", "theta_deg", "steps", "t"}) EXPECT_EQ(a[k], b[k]) << k;
    EXPECT_EQ(b["complete"], true);
    fs::remove_all(d);
  }
  EXPECT_GT(resumed_from_checkpoint, 0);  // the test exercised checkpoints, not only restarts
}

TEST(Resume, KilledBeforeTheFirstCheckpointStartsAgain) {
  fs::path d = fresh_dir("resume_early");
  fs::create_directories(d);
  // A folder with only its scene, as a run killed at once leaves it.
  auto r0 = run_hscell("run --out '" + d.string() + "'" + kPour + " --set pour.grains=0");
  ASSERT_EQ(r0.exit_code, 2);  // (pour.grains = 0 is refused: nothing written)
  fs::create_directories(d);
  std::string scene = read_text(reference() / "scene.toml");
  std::ofstream(d / "scene.toml") << scene;
  auto r = run_hscell("run --resume '" + d.string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no checkpoint"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(d / "batches.csv"), read_text(reference() / "batches.csv"));
  fs::remove_all(d);
}

TEST(Resume, BadCheckpointsAreRefused) {
  fs::path d = fresh_dir("resume_bad");
  fs::create_directories(d);
  fs::copy(reference(), d, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const std::string good = read_text(d / "checkpoint.bin");
  ASSERT_GT(good.size(), 100u);
  auto expect_refused = [&](const std::string& bytes, const std::string& why) {
    std::ofstream(d / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
    auto r = run_hscell("run --resume '" + d.string() + "' --quiet");
    EXPECT_EQ(r.exit_code, 2) << why << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
  };
  std::string damaged = good;
  damaged[damaged.size() / 2] ^= 0x10;
  expect_refused(damaged, "damaged");
  expect_refused(good.substr(0, good.size() - 7), "truncated");
  expect_refused("this is not a checkpoint at all", "not an hscell checkpoint");
  std::string future = good;
  future[8] = 99;  // version
  expect_refused(future, "version 99");
  // The right file for another scene.
  std::ofstream(d / "checkpoint.bin", std::ios::binary | std::ios::trunc) << good;
  std::string scene = read_text(d / "scene.toml");
  std::ofstream(d / "scene.toml", std::ios::trunc) << scene << "\n";  // same scene: fine
  std::string other = scene;
  other.replace(other.find("mu = 0.5"), 8, "mu = 0.4");
  std::ofstream(d / "scene.toml", std::ios::trunc) << other;
  auto r = run_hscell("run --resume '" + d.string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another scene"), std::string::npos) << r.output;
  fs::remove_all(d);
}
