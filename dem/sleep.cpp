#include "dem/sleep.hpp"
#include "dem/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace hscell::dem {
namespace {

// Steps between renewals of the frozen set while grains fall asleep: it only grows then, and a
// sleeper not yet frozen is merely computed.
constexpr std::uint32_t kRefreshSteps = 25;

}  // namespace

Sleep::Sleep(const SleepConfig& cfg, double g, double dt)
    : cfg_(cfg), g_(g), still_needed_(std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::llround(cfg.time / dt)))) {}

std::size_t Sleep::sleeping() const {
  return asleep_.size() - static_cast<std::size_t>(std::count(asleep_.begin(), asleep_.end(), kAwake));
}

std::size_t Sleep::frozen_count() const { return static_cast<std::size_t>(std::count(frozen_.begin(), frozen_.end(), 1)); }

void Sleep::resize(std::size_t n) {
  if (!cfg_.enabled) return;
  const std::size_t before = frozen_.size();
  asleep_.resize(n, 0);
  frozen_.resize(n, 0);
  still_steps_.resize(n, 0);
  if (n < before) return list_active();
  // Grains added one at a time (a pour's batch, a pile read from a file) come unfrozen, after
  // every index listed: appended, not listed anew (that made reading a pile of N grains cost N^2).
  for (std::size_t i = before; i < n; ++i) active_.push_back(static_cast<std::uint32_t>(i));
}

void Sleep::list_active() {
  parallel_select(frozen_.size(), active_, [&](std::size_t i) { return frozen_[i] == 0; });
}

void Sleep::permute(const std::vector<std::uint32_t>& order) {
  if (!cfg_.enabled) return;
  permute_array(asleep_, order);
  permute_array(still_steps_, order);
  frozen_.assign(order.size(), 0);
  list_active();
}

void Sleep::thaw_all() {
  if (!cfg_.enabled) return;
  std::fill(frozen_.begin(), frozen_.end(), 0);
  list_active();
  pending_ = true;
  since_freeze_ = kRefreshSteps;  // renewed at the end of this step
}

void Sleep::wake_all_and_hold() {
  if (!cfg_.enabled) return;
  std::fill(asleep_.begin(), asleep_.end(), kAwake);
  std::fill(still_steps_.begin(), still_steps_.end(), 0);
  std::fill(frozen_.begin(), frozen_.end(), 0);
  list_active();
  pending_ = false;
  held_ = true;
}

// Unfreezes i and its neighbours; those that were frozen are noted in thawed_.
void Sleep::unfreeze_around(std::size_t i, const NeighborList& nl) {
  auto thaw = [&](std::uint32_t j) {
    if (frozen_[j]) frozen_[j] = 0, thawed_.push_back(j);
    return true;
  };
  thaw(static_cast<std::uint32_t>(i));
  nl.for_each_neighbor(i, thaw);
}

// The test of every active sleeper runs on the team; the few that wake, and the neighbours they
// unfreeze, are handled after, in index order (the active list then gains the thawed grains).
void Sleep::wake(const Particles& p, const NeighborList& nl) {
  if (!cfg_.enabled) return;
  auto pushed = [&](std::uint32_t i) {
    if (!asleep_[i]) return false;
    const double fw = cfg_.wake_force * p.mass[i] * g_;
    return norm2(p.f[i]) > fw * fw || norm2(p.torque[i]) > fw * fw * p.radius[i] * p.radius[i];
  };
  parallel_collect(active_.size(), pushed_, pushed_parts_, [&](std::size_t a) { return pushed(active_[a]); });
  if (pushed_.empty()) return;
  thawed_.clear();
  // In index order, as the active list is (a wake changes no other grain's test).
  for (const std::uint32_t a : pushed_) {
    const std::uint32_t i = active_[a];
    asleep_[i] = kAwake;
    still_steps_[i] = 0;
    unfreeze_around(i, nl);
  }
  if (thawed_.empty()) return;
  std::sort(thawed_.begin(), thawed_.end());
  merged_.resize(active_.size() + thawed_.size());
  std::merge(active_.begin(), active_.end(), thawed_.begin(), thawed_.end(), merged_.begin());
  active_.swap(merged_);
}

void Sleep::after_doze(Particles& p, const NeighborList& nl, bool changed) {
  if (changed) pending_ = true;
  if (since_freeze_ < kRefreshSteps) ++since_freeze_;
  if (pending_ && since_freeze_ >= kRefreshSteps) freeze(p, nl, false);
}

// A grain is frozen when it and every neighbour are idle: fixed, or asleep since before this
// step's forces (a drowsy grain's pairs still hold the damping of its last speed). Each grain's
// flag from its own reads (its row and the reverse index), so on the team. On the same list a
// frozen grain stays frozen (a neighbour that woke unfroze it), so only the active are looked
// at; a new list is looked at whole.
void Sleep::freeze(const Particles& p, const NeighborList& nl, bool whole) {
  since_freeze_ = 0;
  pending_ = false;
  if (whole) {
    parallel_for(p.size(), [&](std::size_t i) { frozen_[i] = frozen_now(p, nl, i); });
    return list_active();
  }
  parallel_for(active_.size(), [&](std::size_t a) { frozen_[active_[a]] = frozen_now(p, nl, active_[a]); });
  active_.erase(std::remove_if(active_.begin(), active_.end(), [&](std::uint32_t i) { return frozen_[i] != 0; }),
                active_.end());
}

void Sleep::renew(const Particles& p, const NeighborList& nl) {
  if (!nl.last_build_partial() || frozen_.size() != p.size()) return freeze(p, nl, true);
  since_freeze_ = 0;
  pending_ = false;
  const std::vector<std::uint32_t>& moved = nl.moved();
  recheck_.assign(p.size(), 0);
  // Two moved grains may share a neighbour: the same byte set by both threads, atomically.
  auto mark = [&](std::uint32_t j) {
    std::atomic_ref<std::uint8_t>(recheck_[j]).store(1, std::memory_order_relaxed);
    return true;
  };
  parallel_for(moved.size(), [&](std::size_t a) {
    mark(moved[a]);
    nl.for_each_neighbor(moved[a], mark);
  });
  parallel_for(p.size(), [&](std::size_t i) {
    if (!frozen_[i] || recheck_[i]) frozen_[i] = frozen_now(p, nl, i);
  });
  list_active();
}

void Sleep::save(BinaryWriter& out) const {
  out.vec(asleep_);
  out.vec(frozen_);
  out.vec(still_steps_);
  out.pod(since_freeze_);
  out.pod(pending_);
}

void Sleep::load(BinaryReader& in, std::size_t n) {
  in.vec(asleep_);
  in.vec(frozen_);
  in.vec(still_steps_);
  in.pod(since_freeze_);
  in.pod(pending_);
  const std::size_t want = cfg_.enabled ? n : 0;
  if (asleep_.size() != want || frozen_.size() != want || still_steps_.size() != want)
    in.fail("sleep state of the wrong length (sleep.enabled differs?)");
  list_active();
}

}  // namespace hscell::dem
