#pragma once
// Protocol "pour" in its run folder: resumed or continued from the folder's checkpoint or started
// fresh, each batch's row, summary, profile, fields and snapshots written at its rest,
// checkpoints at batch ends, every `checkpoint_seconds` and when stopped, and final.data at the
// end. The CLI's `hscell run` calls it in one line, as it calls run_free.
#include <atomic>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/progress.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

struct PourRunOptions {
  double checkpoint_seconds = 120.0;  // wall-time seconds between checkpoints while a batch settles
  bool resume = false;                // continue from DIR/checkpoint.bin (if there is one)
  bool continuing = false;            // resume and pour on to this scene's pour.grains
};

struct PourRunResult {
  bool complete = false;          // every grain poured and the last batch measured
  bool already_complete = false;  // resumed a complete pour: nothing was run or written
  std::optional<BatchRecord> last;  // the last batch measured, if any
  nlohmann::json engine;          // the summary's engine fields
};

// Runs until the pour is complete or `stop` is set. Throws InputError (nothing written) when the
// folder's checkpoint or batches.csv cannot be continued.
PourRunResult run_pour_in_folder(World& world, const Scene& s, const std::filesystem::path& dir, const std::atomic<bool>& stop,
                                 Progress& progress, const PourRunOptions& options);

}  // namespace hscell::dem
