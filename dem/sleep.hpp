#pragma once
// Quiescence of a settled pile (Box2D's sleeping bodies, for grains). A grain that has been
// still for a while (slow, spinning slowly, almost no net force) is put to sleep: its speed is set
// to zero and it is no longer integrated. A sleeper whose neighbours are all asleep too (or fixed)
// is frozen: nothing around it moves, so its pair forces, wall forces and net force cannot change,
// and no stage computes them; what they were is kept (the pair buffer, the particle's force).
// Sleepers next to a moving grain are computed every step, and one pushed by more than
// wake_force m g wakes, which unfreezes its neighbours: a landing grain's load travels down a
// layer per step, faster than sound in the pile. Off by default; its cost in accuracy is measured
// (bench/README.md, "Sleeping grains"): the weight balance and the foot of the pile move.
#include <cstdint>
#include <vector>

#include "common/binary_io.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/parallel.hpp"
#include "dem/particles.hpp"
#include "dem/sleep_config.hpp"

namespace hscell::dem {

// Sleep's test of stillness, in its parts: a grain is moving (faster than cfg.speed, or spinning
// faster, omega r), else pushed (net force above cfg.force m g, or torque above that times r),
// else still. Tools that ask why grains are awake use the same test.
enum class Stillness { moving, pushed, still };
inline Stillness stillness(const Particles& p, std::size_t i, const SleepConfig& cfg, double g) {
  const double vs2 = cfg.speed * cfg.speed, fs = cfg.force * p.mass[i] * g, r = p.radius[i];
  if (!(norm2(p.v[i]) < vs2 && norm2(p.omega[i]) * r * r < vs2)) return Stillness::moving;
  if (!(norm2(p.f[i]) < fs * fs && norm2(p.torque[i]) < fs * fs * r * r)) return Stillness::pushed;
  return Stillness::still;
}

class Sleep {
 public:
  Sleep() = default;
  Sleep(const SleepConfig& cfg, double g, double dt);

  bool enabled() const { return cfg_.enabled; }
  // Masks for the stages, null when sleeping is off (so a scene without it runs the code it
  // always ran): asleep grains are not integrated, frozen grains not computed at all.
  const std::uint8_t* asleep() const { return cfg_.enabled ? asleep_.data() : nullptr; }
  const std::uint8_t* frozen() const { return cfg_.enabled ? frozen_.data() : nullptr; }
  // The particles that are not frozen, in index order: the stages loop over these.
  const std::vector<std::uint32_t>* active() const { return cfg_.enabled ? &active_ : nullptr; }
  std::size_t sleeping() const;
  std::size_t frozen_count() const;

  void resize(std::size_t n);
  // In step with Particles::permute. Frozen flags are dropped: the neighbour list is rebuilt next.
  void permute(const std::vector<std::uint32_t>& order);
  // Before forces computed on a new neighbour list: every pair and every particle is computed
  // once (the pair buffer is indexed by the old list).
  void thaw_all();

  // After the forces of a step, before the second half kick: sleepers pushed too hard wake.
  void wake(const Particles& p, const NeighborList& nl);
  // At the end of a step: still grains count towards sleep, those still long enough fall asleep
  // (speed zeroed). The frozen set is renewed after a new list, and while grains fall asleep
  // every few steps (it only grows then, and a sleeper not yet frozen is merely computed).
  // first(i) is called for each active grain just before its test, on the thread that tests it,
  // also while held (Verlet's second half kick: the active grains are then gone over once; a
  // grain's test reads only what its own kick wrote). Only with sleeping on.
  template <class First>
  void doze(Particles& p, const NeighborList& nl, First&& first);

  // After a rebuild that carried the pair and wall forces over (same indices): the frozen set for
  // the new list, at once.
  // After a partial build only the active grains, the moved and their neighbours are looked at:
  // a frozen grain stays frozen unless it gained a neighbour, and every pair gained has a moved
  // grain in it (a neighbour that woke has unfrozen it already).
  void renew(const Particles& p, const NeighborList& nl);

  // Every grain awake and computed, and none falls asleep while held (a pour's relaxation and
  // measurement, sleep.relax_time); released, they fall asleep again as they always do.
  void wake_all_and_hold();
  void release() { held_ = false; }

  void save(BinaryWriter& out) const;
  void load(BinaryReader& in, std::size_t n);

 private:
  // asleep_: a grain just put to sleep is drowsy for one step, then asleep.
  static constexpr std::uint8_t kAwake = 0, kAsleep = 1, kDrowsy = 2;
  void freeze(const Particles& p, const NeighborList& nl, bool whole);
  bool idle(const Particles& p, std::size_t i) const { return p.fixed[i] || asleep_[i] == kAsleep; }
  std::uint8_t frozen_now(const Particles& p, const NeighborList& nl, std::size_t i) const {
    return idle(p, i) && nl.for_each_neighbor(i, [&](std::uint32_t j) { return idle(p, j); });
  }
  // doze's test of one grain (its own state only); true when it fell asleep or became drowsy.
  bool doze_one(Particles& p, std::uint32_t i);
  // doze's bookkeeping after the tests: the frozen set renewed when due.
  void after_doze(Particles& p, const NeighborList& nl, bool changed);
  void unfreeze_around(std::size_t i, const NeighborList& nl);
  void list_active();

  SleepConfig cfg_;
  double g_ = 1.0;
  std::uint32_t still_needed_ = 1;  // steps
  std::uint32_t since_freeze_ = 0;
  bool pending_ = false;  // the frozen set is out of date
  bool held_ = false;     // wake_all_and_hold: nobody dozes
  std::vector<std::uint8_t> asleep_, frozen_;
  std::vector<std::uint32_t> still_steps_;
  std::vector<std::uint32_t> active_;
  std::vector<std::uint32_t> thawed_;  // scratch of wake: the grains it unfroze
  std::vector<std::uint8_t> recheck_;  // scratch of renew: the moved and their neighbours
  std::vector<std::uint32_t> pushed_;  // scratch of wake: places in active_ of the sleepers pushed awake
  std::vector<std::vector<std::uint32_t>> pushed_parts_;  // ... each thread's, before they are laid end to end
  std::vector<std::uint32_t> merged_;                     // scratch of wake: the active list with the thawed grains
};

// Each grain's own state only, so on the team.
inline bool Sleep::doze_one(Particles& p, std::uint32_t i) {
  bool fell = false;
  if (asleep_[i] == kDrowsy) {
    // This step's forces on it were computed with its speed zero.
    asleep_[i] = kAsleep;
    fell = true;
  }
  if (asleep_[i] || p.fixed[i]) return fell;
  if (stillness(p, i, cfg_, g_) != Stillness::still) {
    still_steps_[i] = 0;
    return fell;
  }
  if (++still_steps_[i] < still_needed_) return fell;
  asleep_[i] = kDrowsy;
  p.v[i] = {};
  p.omega[i] = {};
  return true;
}

template <class First>
void Sleep::doze(Particles& p, const NeighborList& nl, First&& first) {
  const bool test = cfg_.enabled && !held_;
  const bool changed = parallel_any(active_.size(), [&](std::size_t a) {
    const std::uint32_t i = active_[a];
    first(i);
    return test && doze_one(p, i);
  });
  if (test) after_doze(p, nl, changed);
}

}  // namespace hscell::dem
