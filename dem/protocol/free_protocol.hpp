#pragma once
// Protocol "free": the scene's explicit particles and planes, stepped for run.duration with the
// watchdog watching. What it writes (trajectory, wall forces, frames, summary) is its run
// folder's (dem/io/free_run.hpp).
#include <atomic>
#include <cstdint>

#include "common/binary_io.hpp"
#include "dem/protocol/protocol.hpp"
#include "dem/scene.hpp"
#include "dem/watchdog.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

class FreeProtocol {
 public:
  explicit FreeProtocol(const Scene& s);

  // Fresh: sets the world up and takes the watchdog's limits from its starting state (they bound
  // the energy the run may have). Loaded from a checkpoint: keeps the limits it had.
  void prepare(World& world);
  // One step, the watchdog every kCheckEvery steps; false (and no step) when stopped or done.
  bool advance(World& world, const std::atomic<bool>& stop);
  bool done() const { return step_ >= steps_; }

  std::uint64_t step() const { return step_; }
  std::uint64_t steps() const { return steps_; }

  void save(BinaryWriter& out) const { out.pod(limits_); }
  void load(BinaryReader& in) {
    in.pod(limits_);
    loaded_ = true;
  }

  static constexpr std::uint64_t kCheckEvery = 100;

 private:
  Vec3 gravity_;
  std::uint64_t steps_ = 0, step_ = 0;
  WatchdogLimits limits_;
  bool loaded_ = false;
};
static_assert(RunProtocol<FreeProtocol>);

}  // namespace hscell::dem
