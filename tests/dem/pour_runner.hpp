#pragma once
// Runs a pour in-process and collects its batch records.
#include <atomic>
#include <vector>

#include "common/progress.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"

namespace hscell::dem::testing {

// `on_look`: called at each look at the settling pile (PourProtocol's checkpoint callback).
inline std::vector<BatchRecord> run_pour(Scene s, const PourProtocol::CheckpointCallback& on_look = {}) {
  resolve_defaults(s);
  validate_scene(s);
  World w = make_world(s);
  PourProtocol pour(s);
  std::vector<BatchRecord> out;
  std::atomic<bool> stop{false};
  Progress quiet(Progress::Mode::quiet);
  pour.run(w, stop, [&](const BatchRecord& r, const World&) { out.push_back(r); }, quiet, on_look);
  return out;
}

inline Scene small_pour(std::int64_t grains, std::int64_t batch, std::int64_t seed) {
  Scene s;
  s.pour.grains = grains;
  s.pour.batch = batch;
  s.run.seed = seed;
  s.cell.length = 40;
  s.cell.height = 25;
  return s;
}

}  // namespace hscell::dem::testing
