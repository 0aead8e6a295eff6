#include "dem/protocol/free_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace hscell::dem {
namespace {

// The lowest a grain can fall, as -g.x: the highest floor (a plane facing against gravity over
// its whole extent) below the grains; none (a scene without a floor, or with only a plate that
// ends, as a cell's bottom does at its open side): a fall without end.
std::optional<double> floor_level(const World& world, Vec3 gravity) {
  const double g = norm(gravity);
  if (!(g > 0.0)) return std::nullopt;
  const Vec3 up = gravity * (-1.0 / g);
  std::optional<double> level;
  for (const Wall& w : world.walls())
    if (w.x_max == std::numeric_limits<double>::infinity() && dot(w.normal, up) > 1.0 - 1e-12)
      level = std::max(level.value_or(-1e300), -dot(gravity, w.point));
  return level;
}

// Contacts only dissipate (or, undamped, conserve): the kinetic energy can never exceed the
// initial kinetic plus potential energy (measured from the floor) by much. Without a floor
// there is no such bound: a falling grain gains without end, and only the mechanical-energy
// ceiling (which a fall conserves) is checked.
WatchdogLimits limits_of_start(const World& world, Vec3 gravity) {
  WatchdogLimits limits;
  const Particles& p = world.particles();
  const std::optional<double> floor = floor_level(world, gravity);
  double e = world.kinetic_energy();
  std::size_t moving = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) {
      ++moving;
      if (floor) e += p.mass[i] * std::max(0.0, -dot(gravity, p.x[i]) - *floor);
    }
  if (moving && (floor || !(norm(gravity) > 0.0))) limits.max_ke_per_grain = 2.0 * e / moving + 1.0;
  limits.max_energy = energy_ceiling(world);
  return limits;
}

}  // namespace

FreeProtocol::FreeProtocol(const Scene& s)
    : gravity_(s.gravity), steps_(static_cast<std::uint64_t>(std::llround(s.run.duration / s.run.dt))) {}

void FreeProtocol::prepare(World& world) {
  if (!loaded_) {
    world.setup();
    limits_ = limits_of_start(world, gravity_);
    check_world(world, limits_);
  }
  step_ = world.steps();
}

bool FreeProtocol::advance(World& world, const std::atomic<bool>& stop) {
  if (done() || stop.load(std::memory_order_relaxed)) return false;
  world.step();
  ++step_;
  if (step_ % kCheckEvery == 0) check_world(world, limits_);
  return true;
}

}  // namespace hscell::dem
