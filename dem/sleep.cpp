#include "dem/sleep.hpp"

#include <algorithm>
#include <cmath>

namespace hscell::dem {
namespace {

// Steps between renewals of the frozen set while grains fall asleep: it only grows then, and a
// sleeper not yet frozen is merely computed.
constexpr std::uint32_t kRefreshSteps = 25;

// asleep_: a grain just put to sleep is drowsy for one step, then asleep.
constexpr std::uint8_t kAwake = 0, kAsleep = 1, kDrowsy = 2;

}  // namespace

Sleep::Sleep(const SleepConfig& cfg, double g, double dt)
    : cfg_(cfg), g_(g), still_needed_(std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::llround(cfg.time / dt)))) {}

std::size_t Sleep::sleeping() const {
  return asleep_.size() - static_cast<std::size_t>(std::count(asleep_.begin(), asleep_.end(), kAwake));
}

std::size_t Sleep::frozen_count() const { return static_cast<std::size_t>(std::count(frozen_.begin(), frozen_.end(), 1)); }

void Sleep::resize(std::size_t n) {
  if (!cfg_.enabled) return;
  asleep_.resize(n, 0);
  frozen_.resize(n, 0);
  still_steps_.resize(n, 0);
  list_active();
}

void Sleep::list_active() {
  active_.clear();
  for (std::size_t i = 0; i < frozen_.size(); ++i)
    if (!frozen_[i]) active_.push_back(static_cast<std::uint32_t>(i));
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

void Sleep::unfreeze_around(std::size_t i, const NeighborList& nl) {
  frozen_[i] = 0;
  for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) frozen_[nl.partner()[k]] = 0;
  for (std::uint32_t m = nl.rbegin(i); m < nl.rend(i); ++m) frozen_[nl.owner()[nl.rpair()[m]]] = 0;
}

void Sleep::wake(const Particles& p, const NeighborList& nl) {
  if (!cfg_.enabled) return;
  bool woke = false;
  for (const std::uint32_t i : active_) {
    if (!asleep_[i]) continue;
    const double fw = cfg_.wake_force * p.mass[i] * g_;
    if (norm2(p.f[i]) > fw * fw || norm2(p.torque[i]) > fw * fw * p.radius[i] * p.radius[i]) {
      asleep_[i] = kAwake;
      still_steps_[i] = 0;
      unfreeze_around(i, nl);
      woke = true;
    }
  }
  if (woke) list_active();
}

void Sleep::doze(Particles& p, const NeighborList& nl) {
  if (!cfg_.enabled || held_) return;
  for (const std::uint32_t i : active_) {
    if (asleep_[i] == kDrowsy) {
      // This step's forces on it were computed with its speed zero.
      asleep_[i] = kAsleep;
      pending_ = true;
    }
    if (asleep_[i] || p.fixed[i]) continue;
    if (stillness(p, i, cfg_, g_) != Stillness::still) {
      still_steps_[i] = 0;
      continue;
    }
    if (++still_steps_[i] < still_needed_) continue;
    asleep_[i] = kDrowsy;
    p.v[i] = {};
    p.omega[i] = {};
    pending_ = true;
  }
  if (since_freeze_ < kRefreshSteps) ++since_freeze_;
  if (pending_ && since_freeze_ >= kRefreshSteps) freeze(p, nl);
}

void Sleep::freeze(const Particles& p, const NeighborList& nl) {
  since_freeze_ = 0;
  pending_ = false;
  const std::size_t n = p.size();
  // Idle: fixed, or asleep since before this step's forces (a drowsy grain's pairs still hold the
  // damping of its last speed).
  auto idle = [&](std::size_t i) -> std::uint8_t { return p.fixed[i] || asleep_[i] == kAsleep; };
  for (std::size_t i = 0; i < n; ++i) frozen_[i] = idle(i);
  const auto& partner = nl.partner();
  for (std::size_t i = 0; i < n; ++i) {
    const bool idle_i = idle(i);
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = partner[k];
      if (!idle_i || !idle(j)) frozen_[i] = frozen_[j] = 0;
    }
  }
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
