#pragma once
// Protocol "free" in its run folder (dem/protocol/free_protocol.hpp steps it): the trajectory,
// wall forces and frames written at their intervals, checkpoints as paced below, and a summary
// at the end.
#include <atomic>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/progress.hpp"
#include "dem/scene.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

// At a tenth of a free run a checkpoint is written only after the loop has run this many times
// what the last one cost.
inline constexpr double kCheckpointCostShare = 50.0;

struct FreeRunCheckpoints {
  // Wall-time seconds between checkpoints; one is also written when the run is stopped, and at
  // a tenth of the run when the time since the last is kCheckpointCostShare times its cost.
  double every_seconds = 120.0;
  // Continue from DIR/checkpoint.bin (a world made from the same scene, not yet set up).
  bool resume = false;
};

struct FreeRunProgress;
// Throws InputError, touching nothing, unless the folder's streamed outputs are at least as long
// as the checkpoint `at` says they were when it was written.
void check_free_run_outputs(const Scene& s, const std::filesystem::path& dir, const FreeRunProgress& at);

// Runs to the end or until `stop` is set; returns the summary (also written to DIR).
nlohmann::json run_free(World& world, const Scene& s, const std::filesystem::path& dir, const std::atomic<bool>& stop,
                        Progress& progress, const FreeRunCheckpoints& checkpoints = {});

// Summary fields every protocol reports: steps, times, speed, stages, walls.
nlohmann::json engine_summary(const World& w, double wall_time_s);

}  // namespace hscell::dem
