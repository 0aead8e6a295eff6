#pragma once
// The study's pour: batches released from a box at the top left of the cell, each left to come
// to rest, then measured (wall forces averaged over a window, the pile's shape, the stresses).
// Rest is decided on the pile (the largest contact cluster, ../README.md "Rest"), lone rollers
// beyond the foot are removed and counted, and grains that leave the plate are removed.
#include <atomic>
#include <functional>
#include <optional>

#include "common/progress.hpp"
#include "dem/pour/pile_geometry.hpp"
#include "dem/pour/pile_stresses.hpp"
#include "dem/pour/release_box.hpp"
#include "dem/protocol/protocol.hpp"
#include "dem/random_stream.hpp"
#include "dem/scene.hpp"
#include "dem/watchdog.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

// Plain data (trivially copyable): checkpoints store it as it is.
struct BatchRecord {
  int batch = 0;
  std::size_t N = 0;  // grains in the cell (moving grains; fixed bottom grains not counted)
  double t = 0;
  WallForces forces;
  PileShape shape;
  PileStresses stresses;
  double ke_per_grain = 0;
  double weight = 0;
  double balance_residual = 0;  // (F_b + wall_friction_z - weight) / weight
  double packing_fraction = 0;
  bool at_rest = false;
  std::size_t grains_off_plate = 0;
  std::size_t rollers_removed = 0;
  std::size_t asleep = 0;  // grains asleep when measured (sleep.enabled)
  // The same stresses on the triangle of the fitted surface line (pile_geometry.hpp): the
  // measurement that a crater at the spacer or a rolled-out foot cannot bias.
  SurfaceLine line;
  PileStresses stresses_fit;
  std::size_t grains_lost() const { return grains_off_plate + rollers_removed; }
};

// The cell walls' forces on the grains at the last step (the pour's F_b, F_v, F_s, wall friction).
WallForces cell_wall_forces(const World& world);

// Where a batch of `count` grains is placed (pour.release), with the pile's top at `pile_top`.
// release = box with the pile grown into the box is a runtime_error.
ReleaseBox release_box_of(const Scene& s, int count, double pile_top);

// What one stage of the pour did (PourProtocol::advance).
struct PourAdvance {
  bool released = false;             // a batch was released first
  std::optional<BatchRecord> batch;  // the batch came to rest (or out of time) and was measured
  bool stopped = false;              // `stop` cut the measurement short: nothing to record
};

class PourProtocol {
 public:
  using BatchCallback = std::function<void(const BatchRecord&, const World&)>;
  // Called where the run may be checkpointed: after each batch (batch_end) and at every look
  // at a settling pile (the callee decides by wall time whether to write one).
  // `stopping`: the run stops right after (Ctrl-C), so this is the last chance to write one.
  using CheckpointCallback = std::function<void(const World&, const PourProtocol&, bool batch_end, bool stopping)>;
  // The random stream continues the scene's after its rough walls (scene_rough_walls.hpp),
  // which the world was made with.
  explicit PourProtocol(const Scene& s);
  // Called after every step of the pour (settling and measuring alike), for outputs by steps
  // (frame_series.hpp); it may only read the world.
  using StepCallback = std::function<void(const World&)>;
  void set_step_callback(StepCallback f) { on_step_ = std::move(f); }

  // The stages (protocol.hpp). prepare: the energy ceiling is taken afresh at the next look.
  void prepare(World& world);
  // Releases a batch if none is settling, then steps to the next look at the pile (a tenth of
  // a time unit); if the batch has come to rest there, or its time is up, measures it. Done:
  // nothing.
  PourAdvance advance(World& world, const std::atomic<bool>& stop);
  // Every grain poured and the last batch measured: nothing left to do for this scene.
  bool done() const { return released_ >= s_.pour.grains && !settling_; }
  // The protocol's position and random state, for checkpoints.
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

  // The stages in a loop, with progress: pours until pour.grains are in and the last batch is
  // measured, or until `stop` is set. Returns true when complete. A protocol loaded from a
  // checkpoint continues where it was.
  bool run(World& world, const std::atomic<bool>& stop, const BatchCallback& on_batch, Progress& progress,
           const CheckpointCallback& on_checkpoint = {});

 private:
  // foot, top and in_pile only when the look locates the pile (in_pile empty otherwise).
  struct PileState {
    std::vector<std::uint8_t> in_pile;  // largest contact cluster
    double foot = 0;                    // L of the cluster
    double top = 0;                     // highest grain top of the cluster
    double ke_per_grain = 0;            // over every moving grain that is not a lone roller
  };
  void step(World& world);  // one step of the world, then the step callback
  void release_batch(World& world, int count);
  // `locate`: find the pile (its largest contact cluster), which a measurement needs, and a look
  // while the pile settles only for the flat plate's rollers: the cluster search visits every
  // contact of the pile, at every look.
  PileState inspect(World& world, bool remove_rollers, bool locate);
  BatchRecord measure(World& world, const std::atomic<bool>& stop, bool at_rest);

  Scene s_;
  RandomStream rng_;
  double g_;
  int batch_ = 0;
  std::int64_t released_ = 0;
  std::size_t off_plate_ = 0, rollers_ = 0;
  double pile_top_ = 0;
  bool settling_ = false;  // a batch is released and not yet measured
  double batch_t0_ = 0;    // when it was released
  bool rebase_energy_ = true;  // the energy ceiling is taken at the next look
  WatchdogLimits limits_;
  StepCallback on_step_;
};
static_assert(RunProtocol<PourProtocol>);

}  // namespace hscell::dem
