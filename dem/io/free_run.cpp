#include "dem/io/free_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "common/atomic_file.hpp"
#include "dem/io/checkpoint.hpp"
#include "dem/io/frame_series.hpp"
#include "dem/io/provenance.hpp"
#include "dem/io/run_writers.hpp"
#include "dem/protocol/free_protocol.hpp"
#include "dem/watchdog.hpp"

namespace hscell::dem {

nlohmann::json engine_summary(const World& w, double wall_time_s) {
  nlohmann::json j;
  j["steps"] = w.steps();
  j["t"] = w.time();
  j["particle_steps"] = w.particle_steps();
  j["wall_time_s"] = wall_time_s;
  j["ns_per_particle_step"] = w.particle_steps() ? 1e9 * wall_time_s / static_cast<double>(w.particle_steps()) : 0.0;
  j["neighbor_builds"] = w.neighbors().builds();
  nlohmann::json stages;
  for (int s = 0; s < static_cast<int>(Stage::count); ++s)
    stages[stage_name(static_cast<Stage>(s))] = w.timers().seconds(static_cast<Stage>(s));
  j["stage_seconds"] = stages;
  nlohmann::json walls;
  for (std::size_t k = 0; k < w.walls().size() && k < w.wall_loads().size(); ++k) {
    const WallLoad& L = w.wall_loads()[k];
    walls[w.walls()[k].name] = {{"normal", {L.normal.x, L.normal.y, L.normal.z}},
                                {"tangential", {L.tangential.x, L.tangential.y, L.tangential.z}},
                                {"contacts", L.contacts}};
  }
  j["walls"] = walls;
  return j;
}

namespace {

// The streams a free run writes as it goes, started fresh or continued where a checkpoint left
// them.
struct FreeRunStreams {
  std::optional<FrameSeries> frames;
  std::optional<TrajectoryWriter> traj;
  std::optional<WallsWriter> walls;

  FreeRunStreams(const Scene& s, const std::filesystem::path& dir, World& world, const FreeRunProgress* resumed) {
    if (writes_frames(s))
      frames.emplace(dir, s, world, resumed ? std::optional<std::uint64_t>(world.steps()) : std::nullopt);
    auto from = [&](std::uint64_t bytes) { return resumed ? std::optional<std::uint64_t>(bytes) : std::nullopt; };
    if (s.output.trajectory_every > 0)
      traj.emplace(dir / "trajectory.csv", s.output.trajectory_ids, from(resumed ? resumed->trajectory_bytes : 0));
    if (s.output.walls_every > 0) walls.emplace(dir / "walls.csv", from(resumed ? resumed->walls_bytes : 0));
  }
  void after_step(const World& world, const Scene& s, std::uint64_t n) {
    if (traj && n % s.output.trajectory_every == 0) traj->write(world);
    if (walls && n % s.output.walls_every == 0) walls->write(world);
    if (frames) frames->after_step(world);
  }
  // Flushed to disk, with the lengths a checkpoint records.
  void sync(FreeRunProgress& at) {
    if (traj) at.trajectory_bytes = traj->sync();
    if (walls) at.walls_bytes = walls->sync();
    if (frames) frames->sync();
  }
  void finish() {
    if (traj) traj->finish();
    if (walls) walls->finish();
    if (frames) frames->finish();
  }
};

// When the loop writes a checkpoint. One costs about 6 ns per grain (an image of the world, its
// checksum, fsync): at every tenth of a run of a few seconds that was a fifth of the loop
// (bench/README.md). At a tenth one is written only if the loop has run kCheckpointCostShare
// times its cost since the last (at most 2% of the run); every `every_seconds` in any case.
struct CheckpointPacer {
  double every_seconds;
  std::uint64_t tenth;
  double last_at = 0.0, last_cost = 0.0;  // loop seconds

  bool due(std::uint64_t n, double now) const {
    const double since = now - last_at;
    return since >= every_seconds || (n % tenth == 0 && since >= kCheckpointCostShare * last_cost);
  }
};

nlohmann::json free_run_summary(const World& world, const Scene& s, double wall_time_s, bool interrupted) {
  nlohmann::json j = engine_summary(world, wall_time_s);
  j["protocol"] = "free";
  j["N"] = world.particles().size();
  j["ke_per_grain"] = world.particles().size() ? world.kinetic_energy() / world.particles().size() : 0.0;
  j["interrupted"] = interrupted;
  j["grains_lost"] = 0;
  j.update(provenance_fields(s));
  return j;
}

}  // namespace

void check_free_run_outputs(const Scene& s, const std::filesystem::path& dir, const FreeRunProgress& at) {
  if (s.output.trajectory_every > 0) ResumableOfstream::check_can_continue(dir / "trajectory.csv", at.trajectory_bytes);
  if (s.output.walls_every > 0) ResumableOfstream::check_can_continue(dir / "walls.csv", at.walls_bytes);
}

nlohmann::json run_free(World& world, const Scene& s, const std::filesystem::path& dir, const std::atomic<bool>& stop,
                        Progress& progress, const FreeRunCheckpoints& checkpoints) {
  const auto ck_path = dir / kCheckpointFile;
  FreeProtocol free(s);
  FreeRunProgress at;
  const bool resumed = checkpoints.resume && std::filesystem::exists(ck_path);
  if (resumed) {
    at = read_checkpoint(ck_path, s, world, free);
    check_free_run_outputs(s, dir, at);
  }
  free.prepare(world);
  FreeRunStreams streams(s, dir, world, resumed ? &at : nullptr);
  const std::uint64_t steps = free.steps();
  if (steps > 0) progress.start_at(static_cast<double>(free.step()) / static_cast<double>(steps));
  if (!resumed && streams.traj) streams.traj->write(world);
  // The loop alone, as LAMMPS's "Loop time": the set-up is not a particle-step.
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const double seconds_before = at.loop_seconds;
  CheckpointPacer pacer{checkpoints.every_seconds, std::max<std::uint64_t>(1, steps / 10)};
  auto checkpoint = [&] {
    const double t0 = elapsed();
    streams.sync(at);
    at.loop_seconds = seconds_before + t0;
    write_checkpoint(ck_path, s, world, free, at);
    pacer.last_cost = elapsed() - t0;
  };
  bool interrupted = false;
  while (!free.done()) {
    if (!free.advance(world, stop)) {
      interrupted = true;
      break;
    }
    const std::uint64_t n = free.step();
    streams.after_step(world, s, n);
    progress.update(static_cast<double>(n) / steps, "t = " + std::to_string(world.time()));
    // Not after the last step: a finished run needs none, and a resumed run must take a step
    // before it has wall loads to report.
    if (n < steps && pacer.due(n, elapsed())) {
      checkpoint();
      pacer.last_at = elapsed();
    }
  }
  progress.finish();
  if (interrupted) checkpoint();
  streams.finish();
  nlohmann::json j = free_run_summary(world, s, seconds_before + elapsed(), interrupted);
  write_file_atomic(dir / "summary.json", j.dump(2) + "\n");
  // A finished run has nothing to continue: a --resume of its folder would cut its outputs back
  // to the last checkpoint and redo the end.
  std::error_code ec;
  if (!interrupted) std::filesystem::remove(ck_path, ec);
  return j;
}

}  // namespace hscell::dem
