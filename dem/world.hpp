#pragma once
// The state of a DEM simulation and its step: a short list of named stages, each timed.
// Protocols (the pour, a free run) drive a World; the World knows nothing of them.
#include <cstdint>
#include <vector>

#include "dem/contact/models.hpp"
#include "dem/flight_group.hpp"
#include "dem/forces.hpp"
#include "dem/integrator.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/sleep.hpp"
#include "dem/stage_timers.hpp"
#include "dem/wall.hpp"

namespace hscell::dem {

struct WorldConfig {
  ContactParams pair;
  ContactModel model = ContactModel::hooke;  // grain-grain and grain-wall alike
  double dt = 0.002;
  double skin = 0.3;
  Vec3 gravity{0.0, 0.0, -1.0};
  IntegratorKind integrator = IntegratorKind::verlet;
  // Every sort_every-th neighbour rebuild first sorts the particles through the cell grid in
  // sort_order (NeighborList::cell_order), so that grains near in space are near in memory (0:
  // never).
  int sort_every = 0;
  SortOrder sort_order = SortOrder::morton;
  // A batch falling in one piece is not a reason to rebuild (dem/flight_group.hpp); false:
  // LAMMPS's test alone, every grain within half the skin of where the list was built.
  bool flight_group = true;
  SleepConfig sleep;  // Verlet only
};

class World {
 public:
  World(WorldConfig cfg, std::vector<Wall> walls);

  const WorldConfig& config() const { return cfg_; }
  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  const std::vector<Wall>& walls() const { return walls_; }
  // The list with its histories and touch flags as of the last force evaluation: the step keeps
  // contacts' histories elsewhere while nothing looks (PairForceBuffer::kept), and this writes
  // them back first (a pass over the pairs; a step after it goes on as before).
  const NeighborList& neighbors() const {
    settle_pairs();
    return nl_;
  }
  const std::vector<WallLoad>& wall_loads() const { return loads_; }
  const WallHistory& wall_history() const { return wall_hist_; }
  const StageTimers& timers() const { return timers_; }
  const PairForceBuffer& pair_forces() const { return pair_buf_; }  // forces are kept by pair
  const Sleep& sleep() const { return sleep_; }
  // From now on every grain is stepped and every contact computed, as in a run without sleeping:
  // what the frozen contacts held is computed again from positions and histories. For measuring
  // what sleeping left in a pile (bench/dem/sleep_relax.cpp).
  void stop_sleeping();
  // Sleep::wake_all_and_hold and release, for a measurement of the pile awake.
  void wake_all_and_hold() { sleep_.wake_all_and_hold(); }
  void release_sleep() { sleep_.release(); }
  // Each grain's wall forces of the last force evaluation, for contact outputs: kept only while
  // recording is on (off by default: an output that is off costs nothing).
  void record_wall_contacts(bool on) { wall_candidates_.recording = on; }
  const WallCandidates& wall_candidates() const { return wall_candidates_; }
  std::uint64_t steps() const { return step_; }
  double time() const { return time_; }
  std::uint64_t particle_steps() const { return particle_steps_; }
  // Of those, the particle-steps whose forces were computed (all but frozen sleepers): what a
  // step costs. Not checkpointed: counted from this process's start.
  std::uint64_t computed_particle_steps() const { return computed_particle_steps_; }

  std::uint64_t add_particle(const ParticleInit& init);
  // Removes the particles whose index is flagged; their histories go with them.
  void remove_particles(const std::vector<std::uint8_t>& remove);
  // Keeps particle order[k] at index k (a permutation, or a subset to keep): for sorting the
  // arrays for locality and for removal. Histories follow the particles.
  void reorder(const std::vector<std::uint32_t>& order);

  // Neighbours and forces of the current state without advancing histories (LAMMPS's set-up).
  // Called by step() whenever particles were added or removed since the last step; call it
  // directly to inspect contacts before stepping.
  void setup();
  void step();

  // The whole state needed to continue exactly: particles, neighbour list with its histories,
  // wall histories and candidates, integrator state, counters. The configuration and walls are
  // the scene's and must be the same when loading (checked where it can be).
  void save(BinaryWriter& out) const;
  // with_sleep_state false: a checkpoint of version 2, written before sleeping grains existed
  // (nothing asleep; refused when sleep.enabled). with_rebuild_rule false: one written before
  // the flight group (version 4 and older), which goes on without it, as it began.
  void load(BinaryReader& in, bool with_sleep_state = true, bool with_rebuild_rule = true);

  // Total kinetic energy, translational plus rotational.
  double kinetic_energy() const;

 private:
  void compute_forces(bool update_history);
  void settle_pairs() const { pair_buf_.settle(nl_); }
  void rebuild_neighbors();
  void sort_for_locality();
  // Particles, wall histories and integrator state in the new order; pair histories saved by id.
  void permute_particles(const std::vector<std::uint32_t>& order);

  WorldConfig cfg_;
  std::vector<Wall> walls_;
  Particles p_;
  // Mutable for settle_pairs: a look at the pair arrays from outside writes the kept contacts
  // back into them, which changes no state, only where it is held.
  mutable NeighborList nl_;
  FlightGroup flight_;
  WallHistory wall_hist_;
  WallCandidates wall_candidates_;
  Integrator integrator_;
  Sleep sleep_;
  PairKernel pair_kernel_;
  WallKernel wall_kernel_;
  mutable PairForceBuffer pair_buf_;
  PairForceBuffer carried_pair_buf_;  // scratch of a rebuild that carries frozen pair forces
  std::vector<WallLoad> loads_;
  StageTimers timers_;
  bool ready_ = false;
  // Particles from this index on were added since the last set-up: the integrator starts them.
  std::size_t unstarted_from_ = 0;
  std::uint64_t step_ = 0;
  std::uint64_t particle_steps_ = 0;
  std::uint64_t computed_particle_steps_ = 0;
  double time_ = 0.0;
};

}  // namespace hscell::dem
