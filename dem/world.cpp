#include "dem/world.hpp"
#include "dem/parallel.hpp"

#include <algorithm>
#include <stdexcept>

namespace hscell::dem {
namespace {

std::size_t history_width(ContactModel model, bool rolling) {
  return with_evaluator(model, rolling, []<class E>() { return E::kHistoryWidth; });
}

}  // namespace

World::World(WorldConfig cfg, std::vector<Wall> walls)
    : cfg_(cfg),
      walls_(std::move(walls)),
      nl_(cfg.skin, history_width(cfg.model, cfg.pair.has_rolling())),
      integrator_(cfg.integrator),
      sleep_(cfg.sleep, norm(cfg.gravity), cfg.dt),
      pair_kernel_(select_pair_kernel(cfg.model, cfg.pair)),
      wall_kernel_(select_wall_kernel(cfg.model, walls_)) {
  wall_hist_.width = history_width(cfg.model, any_wall_rolling(walls_));
  wall_hist_.resize(walls_.size(), 0);
  if (cfg.sleep.enabled && cfg.integrator != IntegratorKind::verlet)
    throw std::invalid_argument("sleeping grains need the Verlet integrator");
}

std::uint64_t World::add_particle(const ParticleInit& init) {
  std::uint64_t id = p_.add(init);
  wall_hist_.resize(walls_.size(), p_.size());
  integrator_.resize(p_.size());
  sleep_.resize(p_.size());
  ready_ = false;
  return id;
}

void World::remove_particles(const std::vector<std::uint8_t>& remove) {
  std::vector<std::uint32_t> keep;
  keep.reserve(p_.size());
  for (std::uint32_t i = 0; i < p_.size(); ++i)
    if (!remove[i]) keep.push_back(i);
  if (keep.size() == p_.size()) return;
  reorder(keep);
}

void World::permute_particles(const std::vector<std::uint32_t>& order) {
  settle_pairs();
  nl_.permute(order);
  p_.permute(order);
  wall_hist_.permute(order);
  integrator_.permute(order);
  sleep_.permute(order);
}

void World::reorder(const std::vector<std::uint32_t>& order) {
  permute_particles(order);
  unstarted_from_ = std::min(unstarted_from_, order.size());
  ready_ = false;
}

// Between the drift and the force computation: positions are new, forces are the last step's
// (Verlet's second half kick uses only the new ones), every particle is started. The list is
// rebuilt next, carrying histories through the permutation.
void World::sort_for_locality() {
  StageScope s(timers_, Stage::neighbors);
  permute_particles(nl_.cell_order(p_, cfg_.sort_order));
}

void World::rebuild_neighbors() {
  StageScope s(timers_, Stage::neighbors);
  settle_pairs();  // the build carries the pairs' histories
  nl_.build(p_, sleep_.enabled());
  if (cfg_.flight_group) flight_.form(p_, nl_.positions_at_build(), walls_, cfg_.skin);
  // With the same indices as before, frozen grains stay frozen across the rebuild: their pair
  // and wall forces follow them into the new lists. After a permutation everything is computed
  // once more.
  const bool carried = sleep_.enabled() && nl_.carried();
  wall_candidates_.build(p_, walls_, cfg_.skin, carried, nl_.last_build_partial() ? &nl_.moved() : nullptr);
  if (!sleep_.enabled()) return;
  if (!carried) return sleep_.thaw_all();
  // As the list's own histories: laid out anew, into the buffers of the build before last (every
  // pair is written: no need to clear them); edited in place, only the blocks it rewrote.
  PairForceBuffer& spare = carried_pair_buf_;
  nl_.carry(pair_buf_.force, 1, spare.force);
  nl_.carry(pair_buf_.torque, 1, spare.torque);
  if (!pair_buf_.roll.empty()) nl_.carry(pair_buf_.roll, 1, spare.roll);
  sleep_.renew(p_, nl_);
}

void World::compute_forces(bool update_history) {
  StepContext ctx{cfg_.dt, update_history, &nl_.offsets(), sleep_.frozen(), sleep_.active()};
  {
    StageScope s(timers_, Stage::pair_forces);
    pair_kernel_(p_, nl_, cfg_.pair, ctx, pair_buf_);
  }
  {
    StageScope s(timers_, Stage::gather);
    gather_pair_forces(p_, nl_, pair_buf_, cfg_.gravity, ctx.active);
  }
  StageScope s(timers_, Stage::walls);
  wall_kernel_(p_, walls_, wall_candidates_, wall_hist_, ctx, loads_);
}

void World::stop_sleeping() {
  cfg_.sleep.enabled = false;
  sleep_ = Sleep(cfg_.sleep, norm(cfg_.gravity), cfg_.dt);
}

void World::setup() {
  rebuild_neighbors();
  compute_forces(false);
  integrator_.start(p_, cfg_.dt, unstarted_from_);
  unstarted_from_ = p_.size();
  ready_ = true;
}

void World::step() {
  if (!ready_) setup();
  bool rebuild;
  {
    // LAMMPS's rebuild test goes with the drift, each thread over the grains it has just moved:
    // one pass over them, not two (its time is the integration's).
    StageScope s(timers_, Stage::integrate);
    const bool stale = nl_.stale(p_);
    const RebuildWatch watch = nl_.rebuild_watch(flight_.exempt());
    rebuild = integrator_.before_forces(p_, cfg_.dt, {sleep_.asleep(), sleep_.active(), &nl_.offsets()},
                                        stale ? nullptr : &watch) ||
              stale;
  }
  {
    StageScope s(timers_, Stage::neighbors);
    rebuild = rebuild || flight_.group_needs_rebuild(p_, nl_);  // never formed without run.flight_group
  }
  if (rebuild) {
    if (cfg_.sort_every > 0 && nl_.builds() % static_cast<std::size_t>(cfg_.sort_every) == 0) sort_for_locality();
    rebuild_neighbors();
  }
  compute_forces(true);
  computed_particle_steps_ += sleep_.active() ? sleep_.active()->size() : p_.size();
  {
    StageScope s(timers_, Stage::integrate);
    sleep_.wake(p_, nl_);
    if (sleep_.enabled()) {
      // Verlet's second half kick (sleeping needs Verlet) and the doze in one pass over the
      // active grains: scattered through the arrays, they cost a pass each in cache misses.
      const std::uint8_t* asleep = sleep_.asleep();
      const double dtf = 0.5 * cfg_.dt;
      sleep_.doze(p_, nl_, [&](std::size_t i) {
        if (moves(p_, asleep, i)) verlet_half_kick(p_, i, dtf);
      });
    } else {
      integrator_.after_forces(p_, cfg_.dt, {sleep_.asleep(), sleep_.active(), &nl_.offsets()});
    }
  }
  ++step_;
  particle_steps_ += p_.size();
  time_ += cfg_.dt;
}

void World::save(BinaryWriter& out) const {
  settle_pairs();
  out.pod<std::uint64_t>(walls_.size());
  out.pod(cfg_.dt);
  p_.save(out);
  nl_.save(out);
  for (const auto& s : wall_hist_.shear) out.vec(s);
  for (const auto& c : wall_candidates_.of_wall) out.vec(c);
  integrator_.save(out);
  sleep_.save(out);
  if (sleep_.enabled()) {
    // Frozen pairs and wall contacts are not computed again: their forces are state.
    out.vec(pair_buf_.force);
    out.vec(pair_buf_.torque);
    if (cfg_.pair.has_rolling()) out.vec(pair_buf_.roll);
    out.pod<std::uint64_t>(wall_candidates_.kept.size());
    for (const auto& k : wall_candidates_.kept) out.vec(k);
  }
  out.pod(ready_);
  out.pod<std::uint64_t>(unstarted_from_);
  out.pod(step_);
  out.pod(particle_steps_);
  out.pod(time_);
  out.pod<std::uint8_t>(cfg_.flight_group ? 1 : 0);
}

void World::load(BinaryReader& in, bool with_sleep_state, bool with_rebuild_rule) {
  if (in.pod<std::uint64_t>() != walls_.size()) in.fail("made for another scene (number of walls)");
  if (in.pod<double>() != cfg_.dt) in.fail("made for another scene (run.dt)");
  p_.load(in);
  nl_.load(in);
  pair_buf_ = PairForceBuffer{};  // nothing kept: the loaded pair arrays are the state
  wall_hist_.shear.assign(walls_.size(), {});
  for (auto& s : wall_hist_.shear) {
    in.vec(s);
    if (s.size() != p_.size() * wall_hist_.width) in.fail("wall history of the wrong length");
  }
  wall_candidates_.of_wall.assign(walls_.size(), {});
  for (auto& c : wall_candidates_.of_wall) {
    in.vec(c);
    for (auto i : c)
      if (i >= p_.size()) in.fail("wall candidate out of range");
  }
  // Not saved: fixed grains do not move, so they are found as the last rebuild found them.
  wall_candidates_.assign_grains(p_, walls_);
  integrator_.load(in);
  if (with_sleep_state) sleep_.load(in, p_.size());
  else if (sleep_.enabled()) in.fail("checkpoint version 2 holds no sleep state: it continues with sleep.enabled = false");
  if (sleep_.enabled()) {
    in.vec(pair_buf_.force);
    in.vec(pair_buf_.torque);
    if (cfg_.pair.has_rolling()) in.vec(pair_buf_.roll);
    if (pair_buf_.force.size() != nl_.pairs() || pair_buf_.torque.size() != nl_.pairs() ||
        (cfg_.pair.has_rolling() && pair_buf_.roll.size() != nl_.pairs()))
      in.fail("pair forces of the wrong length");
    const auto walls_kept = in.pod<std::uint64_t>();
    if (walls_kept != 0 && walls_kept != walls_.size()) in.fail("kept wall forces for another number of walls");
    wall_candidates_.kept.assign(walls_kept, {});
    for (std::size_t w = 0; w < wall_candidates_.kept.size(); ++w) {
      in.vec(wall_candidates_.kept[w]);
      if (wall_candidates_.kept[w].size() != wall_candidates_.of_wall[w].size()) in.fail("kept wall forces of the wrong length");
    }
  }
  in.pod(ready_);
  unstarted_from_ = in.pod<std::uint64_t>();
  in.pod(step_);
  in.pod(particle_steps_);
  in.pod(time_);
  // The rebuild rule a run began with stays with it, so that it continues as it began; the flight
  // group is a function of the build's positions, formed again rather than stored.
  cfg_.flight_group = with_rebuild_rule && in.pod<std::uint8_t>() != 0;
  if (cfg_.flight_group) flight_.form(p_, nl_.positions_at_build(), walls_, cfg_.skin);
}

double World::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.fixed[i]) continue;
    e += 0.5 * p_.mass[i] * norm2(p_.v[i]) + 0.5 * p_.inertia(i) * norm2(p_.omega[i]);
  }
  return e;
}

}  // namespace hscell::dem
