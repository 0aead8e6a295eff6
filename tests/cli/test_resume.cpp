// Checkpoint and restart: a pour or a free run killed (SIGKILL) at random moments and resumed,
// as often as it takes, ends with the same outputs, byte for byte, as a run never interrupted;
// a folder killed before its first checkpoint starts again; a damaged, truncated, foreign or
// mismatched checkpoint is refused with exit code 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <map>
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

void run_and_kill(const std::string& args, double seconds) { run_and_signal(args, seconds, SIGKILL); }

// Runs `start` into folder d, killed at a random moment; then resumes it, killing every other
// resume too, until a resume completes. Returns how many resumes found a checkpoint.
// Kill moments are spread over `seconds`, about how long an uninterrupted run takes here.
int kill_and_resume_until_done(const fs::path& d, const std::string& start, std::mt19937& rng, double seconds = 0.6) {
  std::uniform_real_distribution<double> when(0.05, std::max(0.6, seconds));
  const std::string fresh = start + " --out '" + d.string() + "'";
  run_and_kill(fresh, when(rng));
  int from_checkpoint = 0;
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (fs::exists(d / "checkpoint.bin")) ++from_checkpoint;
    // Killed before it even wrote its scene: nothing to resume, the run is started again.
    const std::string cmd = fs::exists(d / "scene.toml") ? "run --resume '" + d.string() + "' --quiet" : fresh;
    if (attempt % 2 == 0) {
      run_and_kill(cmd, when(rng));
      continue;
    }
    auto r = run_hscell(cmd);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return from_checkpoint;
  }
  ADD_FAILURE() << "no resume completed in 20 attempts";
  return from_checkpoint;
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

// A free run of 216 grains dropped as a lattice into a box: collisions, wall contacts and
// histories from the first steps on, about a second of stepping.
std::string free_scene_text() {
  std::ostringstream t;
  t << "protocol = \"free\"\n[run]\ndt = 0.002\nduration = 40.0\n[output]\ntrajectory_every = 1000\nwalls_every = 50\n";
  const char* planes[][3] = {{"floor", "[0.0, 0.0, 0.0]", "[0.0, 0.0, 1.0]"},
                             {"left", "[0.0, 0.0, 0.0]", "[1.0, 0.0, 0.0]"},
                             {"right", "[7.0, 0.0, 0.0]", "[-1.0, 0.0, 0.0]"},
                             {"front", "[0.0, 0.0, 0.0]", "[0.0, 1.0, 0.0]"},
                             {"rear", "[0.0, 7.0, 0.0]", "[0.0, -1.0, 0.0]"}};
  for (auto& p : planes) t << "[[plane]]\nname = \"" << p[0] << "\"\npoint = " << p[1] << "\nnormal = " << p[2] << "\n";
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        t << "[[particle]]\nx = [" << 0.6 + 1.15 * i << ", " << 0.6 + 1.15 * j << ", " << 1.0 + 1.3 * k << "]\nv = ["
          << 0.1 * ((i * 7 + j * 3 + k) % 5 - 2) << ", " << 0.1 * ((i + j * 5 + k * 3) % 5 - 2) << ", 0.0]\n";
  return t.str();
}

const fs::path& free_scene() {
  static const fs::path file = [] {
    fs::path f = fresh_dir("resume_free_scene.toml");
    std::ofstream(f) << free_scene_text();
    return f;
  }();
  return file;
}

// Wall time of the uninterrupted free run, start-up included (seconds).
double free_run_seconds = 1.0;

const fs::path& free_reference() {
  static const fs::path dir = [] {
    fs::path d = fresh_dir("resume_free_reference");
    const auto t0 = std::chrono::steady_clock::now();
    auto r = run_hscell("run '" + free_scene().string() + "' --out '" + d.string() + "' --quiet");
    free_run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

// A fresh folder holding a copy of the reference pour (its outputs and last checkpoint).
fs::path copy_of_reference(const std::string& name) {
  fs::path d = fresh_dir(name);
  fs::create_directories(d);
  fs::copy(reference(), d, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  return d;
}

}  // namespace

TEST(Resume, KilledAtRandomMomentsAndResumedEqualsUninterrupted) {
  const std::string want = read_text(reference() / "batches.csv");
  ASSERT_FALSE(want.empty());
  std::mt19937 rng(12345);
  int resumed_from_checkpoint = 0;
  for (int trial = 0; trial < 3; ++trial) {
    fs::path d = fresh_dir("resume_" + std::to_string(trial));
    resumed_from_checkpoint += kill_and_resume_until_done(d, "run" + kPour, rng);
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
  fs::path d = copy_of_reference("resume_bad");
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

TEST(Resume, AFreeRunKilledAndResumedEqualsUninterrupted) {
  const std::string want_traj = read_text(free_reference() / "trajectory.csv");
  const std::string want_walls = read_text(free_reference() / "walls.csv");
  ASSERT_GT(std::count(want_traj.begin(), want_traj.end(), '\n'), 216 * 20);
  ASSERT_FALSE(want_walls.empty());
  const std::string start = "run '" + free_scene().string() + "' --checkpoint-every 0.05 --quiet";
  std::mt19937 rng(777);
  int resumed_from_checkpoint = 0;
  for (int trial = 0; trial < 2; ++trial) {
    fs::path d = fresh_dir("resume_free_" + std::to_string(trial));
    resumed_from_checkpoint += kill_and_resume_until_done(d, start, rng, 0.9 * free_run_seconds);
    // No row written twice or lost, though a killed run wrote rows after its last checkpoint.
    EXPECT_EQ(read_text(d / "trajectory.csv"), want_traj) << "trial " << trial;
    EXPECT_EQ(read_text(d / "walls.csv"), want_walls) << "trial " << trial;
    EXPECT_FALSE(fs::exists(d / "trajectory.csv.partial"));
    auto a = nlohmann::json::parse(read_text(free_reference() / "summary.json"));
    auto b = nlohmann::json::parse(read_text(d / "summary.json"));
    for (const char* k : {"N", "steps", "t", "ke_per_grain", "walls"}) EXPECT_EQ(a[k], b[k]) << k;
    EXPECT_EQ(b["interrupted"], false);
    fs::remove_all(d);
  }
  EXPECT_GT(resumed_from_checkpoint, 0);
}

TEST(Resume, AStoppedFreeRunLeavesValidOutputsAndContinues) {
  fs::path d = fresh_dir("resume_free_stopped");
  // SIGINT: the run stops after the current step, commits what it wrote and checkpoints.
  const int status =
      run_and_signal_once("run '" + free_scene().string() + "' --quiet --out '" + d.string() + "'",
                          d / "checkpoint.bin", SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130);
  auto stopped = nlohmann::json::parse(read_text(d / "summary.json"));
  EXPECT_EQ(stopped["interrupted"], true);
  const std::string part = read_text(d / "walls.csv");
  const std::string want = read_text(free_reference() / "walls.csv");
  ASSERT_FALSE(part.empty());
  EXPECT_EQ(part.back(), '\n');
  EXPECT_EQ(want.compare(0, part.size(), part), 0) << "the stopped run's walls.csv is a prefix of the full one";
  auto r = run_hscell("run --resume '" + d.string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(d / "walls.csv"), want);
  EXPECT_EQ(read_text(d / "trajectory.csv"), read_text(free_reference() / "trajectory.csv"));
  fs::remove_all(d);
}

TEST(Resume, AFreeRunFolderChangedAfterItsCheckpointIsRefused) {
  // A finished run keeps no checkpoint (a resume would only redo its end).
  EXPECT_FALSE(fs::exists(free_reference() / "checkpoint.bin"));
  fs::path d = fresh_dir("resume_free_changed");
  run_and_signal_once("run '" + free_scene().string() + "' --quiet --out '" + d.string() + "'", d / "checkpoint.bin",
                      SIGINT);
  ASSERT_TRUE(fs::exists(d / "checkpoint.bin"));
  // The checkpoint says walls.csv was longer than the file now is.
  fs::resize_file(d / "walls.csv", 10);
  auto r = run_hscell("run --resume '" + d.string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("walls.csv"), std::string::npos) << r.output;
  EXPECT_EQ(fs::file_size(d / "walls.csv"), 10u);  // refused before anything was touched
  // A pour's checkpoint in a free run's folder is refused too (another scene).
  const std::string free_checkpoint = read_text(d / "checkpoint.bin");
  fs::copy_file(reference() / "checkpoint.bin", d / "checkpoint.bin", fs::copy_options::overwrite_existing);
  r = run_hscell("run --resume '" + d.string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another scene"), std::string::npos) << r.output;
  // With --or-restart the unusable checkpoint is set aside and the run starts again, to the
  // same outputs as a run never interrupted.
  r = run_hscell("run --resume '" + d.string() + "' --or-restart --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("set aside"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(d / "checkpoint.bin.refused"));
  EXPECT_EQ(read_text(d / "walls.csv"), read_text(free_reference() / "walls.csv"));
  EXPECT_EQ(read_text(d / "trajectory.csv"), read_text(free_reference() / "trajectory.csv"));
  fs::remove_all(d);
}

TEST(Resume, OrRestartSetsADamagedPourCheckpointAsideAndStartsAgain) {
  fs::path d = copy_of_reference("resume_or_restart");
  std::string bytes = read_text(d / "checkpoint.bin");
  bytes[bytes.size() / 3] ^= 0x01;
  std::ofstream(d / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
  auto r = run_hscell("run --resume '" + d.string() + "' --or-restart --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("damaged"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(d / "batches.csv"), read_text(reference() / "batches.csv"));
  // --or-restart alone is a mistake, said as one.
  r = run_hscell("run --or-restart --quiet --out '" + d.string() + "'" + kPour);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--or-restart: goes with --resume"), std::string::npos) << r.output;
  fs::remove_all(d);
}

// A run started by an older hscell goes on with this one. tests/cli/data/pour_v2/ was written by
// the hscell of 1f2cb0a (checkpoint version 2, before sleeping grains; its scene.toml knows no
// [sleep] table and no output.profile keys): `interrupted/` stopped with Ctrl-C while batch 4
// settled, `uninterrupted_batches.csv` the same pour run to the end by that hscell. Resumed
// here, the pour ends with the older code's numbers, every column of every batch to the last
// digit, and the column it did not have (asleep) says 0.
TEST(Resume, ACheckpointOfVersion2ContinuesTheOlderRunExactly) {
  const fs::path data = fs::path(HSCELL_SOURCE_DIR) / "tests" / "cli" / "data" / "pour_v2";
  fs::path d = fresh_dir("resume_v2");
  fs::create_directories(d);
  fs::copy(data / "interrupted", d, fs::copy_options::recursive);
  auto r = run_hscell("run --resume '" + d.string() + "' --threads 1 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Row by row as text (the first batch's sigma_v is NaN, equal to nothing as a number).
  std::istringstream got(read_text(d / "batches.csv")), want(read_text(data / "uninterrupted_batches.csv"));
  std::string g, w;
  int rows = 0;
  // The columns added since follow: `asleep` 0, and the fitted surface line, which the older
  // code did not measure (nan) for the 3 batches it poured and this one measured for the others.
  const std::string old_header = read_text(data / "uninterrupted_batches.csv").substr(0, read_text(data / "uninterrupted_batches.csv").find('\n'));
  const auto old_columns = static_cast<std::size_t>(std::count(old_header.begin(), old_header.end(), ',')) + 1;
  while (std::getline(want, w)) {
    ASSERT_TRUE(std::getline(got, g)) << "missing row " << rows;
    std::size_t cut = 0;
    for (std::size_t c = 0; c < old_columns + 1 && cut != std::string::npos; ++c) cut = g.find(',', cut + (c > 0));
    ASSERT_NE(cut, std::string::npos) << g;
    EXPECT_EQ(g.substr(0, cut), w + (rows == 0 ? ",asleep" : ",0")) << "row " << rows;
    const std::string added = g.substr(cut + 1);
    if (rows == 0) EXPECT_EQ(added.substr(0, 6), "H_fit,") << added;
    else if (rows <= 3) EXPECT_EQ(added.substr(0, 4), "nan,") << "row " << rows << ": " << added;
    else EXPECT_EQ(std::count(added.begin(), added.end(), ','), 7) << "row " << rows << ": " << added;
    ++rows;
  }
  EXPECT_FALSE(std::getline(got, g)) << "extra row " << g;
  EXPECT_EQ(rows, 5);
  // Its scene file edited after the fact is still another scene.
  fs::remove_all(d);
  fs::create_directories(d);
  fs::copy(data / "interrupted", d, fs::copy_options::recursive);
  std::string scene = read_text(d / "scene.toml");
  scene.replace(scene.find("mu = 0.5"), 8, "mu = 0.4");
  std::ofstream(d / "scene.toml", std::ios::trunc) << scene;
  r = run_hscell("run --resume '" + d.string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another scene"), std::string::npos) << r.output;
  fs::remove_all(d);
}

namespace {

// The files of a folder, by name, for comparing a time series whole.
std::map<std::string, std::string> folder_files(const fs::path& d) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(d)) out[e.path().filename().string()] = read_text(e.path());
  return out;
}

void expect_same_folder(const fs::path& got, const fs::path& want, const std::string& what) {
  const auto a = folder_files(got), b = folder_files(want);
  std::string names_a, names_b;
  for (const auto& [n, _] : a) names_a += n + " ";
  for (const auto& [n, _] : b) names_b += n + " ";
  ASSERT_EQ(names_a, names_b) << what;
  for (const auto& [n, text] : b) EXPECT_TRUE(a.at(n) == text) << what << ": " << n << " differs";
}

const std::string kFrames = " --set output.dump_every=1000 --set output.contacts_every=500";

}  // namespace

// The time series (frames/) of a pour killed at random moments, also while a batch settles,
// and resumed: every dump, .vtp and .pvd byte for byte those of the pour never interrupted; and
// writing frames changes nothing in the physics (batches.csv as without them).
TEST(Resume, TheFramesOfAKilledPourEqualUninterrupted) {
  fs::path ref = fresh_dir("resume_frames_reference");
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_hscell("run --out '" + ref.string() + "'" + kPour + kFrames);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(ref / "batches.csv"), read_text(reference() / "batches.csv"));
  ASSERT_GT(folder_files(ref / "frames").size(), 60u);
  std::mt19937 rng(2468);
  int resumed_from_checkpoint = 0;
  for (int trial = 0; trial < 2; ++trial) {
    fs::path d = fresh_dir("resume_frames_" + std::to_string(trial));
    resumed_from_checkpoint += kill_and_resume_until_done(d, "run" + kPour + kFrames, rng, 0.9 * seconds);
    EXPECT_EQ(read_text(d / "batches.csv"), read_text(ref / "batches.csv")) << "trial " << trial;
    expect_same_folder(d / "frames", ref / "frames", "trial " + std::to_string(trial));
    EXPECT_EQ(read_text(d / "walls.vtp"), read_text(ref / "walls.vtp"));
    fs::remove_all(d);
  }
  EXPECT_GT(resumed_from_checkpoint, 0);
  fs::remove_all(ref);
}

TEST(Resume, TheFramesOfAKilledFreeRunEqualUninterrupted) {
  const std::string frames = " --set output.dump_every=4000 --set output.contacts_every=2000";
  fs::path ref = fresh_dir("resume_free_frames_reference");
  const std::string start = "run '" + free_scene().string() + "'" + frames + " --checkpoint-every 0.05 --quiet";
  auto r = run_hscell(start + " --out '" + ref.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // duration 40 / dt 0.002 = 20000 steps: 5 particle frames, 10 contact frames, each a .vtp,
  // three dumps and two collections.
  EXPECT_EQ(folder_files(ref / "frames").size(), 5u + 10u + 3u + 2u);
  EXPECT_EQ(read_text(ref / "trajectory.csv"), read_text(free_reference() / "trajectory.csv"));
  std::mt19937 rng(1357);
  int resumed_from_checkpoint = 0;
  for (int trial = 0; trial < 2; ++trial) {
    fs::path d = fresh_dir("resume_free_frames_" + std::to_string(trial));
    resumed_from_checkpoint += kill_and_resume_until_done(d, start, rng, 0.9 * free_run_seconds);
    expect_same_folder(d / "frames", ref / "frames", "trial " + std::to_string(trial));
    fs::remove_all(d);
  }
  EXPECT_GT(resumed_from_checkpoint, 0);
  // A dump cut back after the checkpoint is refused, naming it, and left as it is.
  fs::path d = fresh_dir("resume_free_frames_changed");
  // Stopped (SIGINT) once the first frame is out: the checkpoint counts it; the dump is committed.
  run_and_signal_once(start + " --out '" + d.string() + "'", d / "frames" / "particles_0000004000.vtp", SIGINT);
  ASSERT_TRUE(fs::exists(d / "checkpoint.bin"));
  const fs::path dump = d / "frames" / "particles.dump";
  ASSERT_GT(fs::file_size(dump), 10u);
  fs::resize_file(dump, 10);
  r = run_hscell("run --resume '" + d.string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("particles.dump"), std::string::npos) << r.output;
  EXPECT_EQ(fs::file_size(dump), 10u);
  fs::remove_all(d);
  fs::remove_all(ref);
}

// hscell run --resume DIR --set pour.grains=M (the LAMMPS user's restart-and-run-more): a pour
// of 60 grains continued to 120 is the pour asked for 120 from the start, to the last bit of
// batches.csv, final.data, scene.toml and the frames.
TEST(Resume, APourContinuedToMoreGrainsEqualsOneAskedForThemFromTheStart) {
  fs::path whole = fresh_dir("continue_whole"), d = fresh_dir("continue");
  auto r = run_hscell("run --out '" + whole.string() + "'" + kPour + kFrames);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_hscell("run --out '" + d.string() + "'" + kPour + kFrames + " --set pour.grains=60");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(nlohmann::json::parse(read_text(d / "summary.json"))["N"], 60);
  r = run_hscell("run --resume '" + d.string() + "' --set pour.grains=120 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("continuing the pour"), std::string::npos) << r.output;
  for (const char* f : {"batches.csv", "final.data", "scene.toml", "profile.csv", "walls.vtp"})
    EXPECT_EQ(read_text(d / f), read_text(whole / f)) << f;
  expect_same_folder(d / "frames", whole / "frames", "continued");
  const auto a = nlohmann::json::parse(read_text(whole / "summary.json"));
  const auto b = nlohmann::json::parse(read_text(d / "summary.json"));
  for (const char* k : {"N", "F_b", "kappa", "steps", "t", "complete", "batches"}) EXPECT_EQ(a[k], b[k]) << k;
  // Done: a plain resume changes nothing; fewer grains, another key, or a pour whose last batch
  // was not full are refused (exit 2, the key named, nothing changed).
  r = run_hscell("run --resume '" + d.string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("nothing to resume"), std::string::npos) << r.output;
  for (const auto& [args, why] : std::vector<std::pair<std::string, std::string>>{
           {"--set pour.grains=90", "pour.grains: = 90 would not continue the pour of 120"},
           {"--set contact.mu=0.3", "with --resume only pour.grains may be set"},
       }) {
    r = run_hscell("run --resume '" + d.string() + "' " + args + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
  }
  EXPECT_EQ(read_text(d / "batches.csv"), read_text(whole / "batches.csv"));
  fs::path odd = fresh_dir("continue_odd");
  r = run_hscell("run --out '" + odd.string() + "'" + kPour + " --set pour.grains=45");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_hscell("run --resume '" + odd.string() + "' --set pour.grains=120 --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ended with a batch of 15 grains"), std::string::npos) << r.output;
  fs::remove_all(whole);
  fs::remove_all(d);
  fs::remove_all(odd);
}
