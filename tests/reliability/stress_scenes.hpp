#pragma once
// Small scenes for the numerical stress tests: each built as a World, run with the watchdog
// looking at every step, and summed up as "caught (with the watchdog's message)" or the state
// it ended in. Units: d = m = g = 1, as in docs/physics.md.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "dem/watchdog.hpp"
#include "dem/world.hpp"

namespace hscell::dem::stress {

struct Outcome {
  std::optional<std::string> caught;  // the watchdog's message, when it stopped the run
  double floor_force = 0.0;           // normal force of the wall named "floor" at the end
  double kinetic_energy = 0.0;        // at the end
  double max_ke = 0.0;                // largest along the run
};

inline Wall plane(const std::string& name, Vec3 point, Vec3 normal, const ContactParams& p) {
  Wall w;
  w.name = name;
  w.point = point;
  w.normal = normal;
  w.params = p;
  return w;
}

// Runs for `time` (at the world's dt), the watchdog checking every step, with the energy
// ceiling of the state it starts from (no energy enters these scenes).
inline Outcome run(World& w, double time, WatchdogLimits limits = {}) {
  Outcome o;
  const auto steps = static_cast<long>(std::llround(time / w.config().dt));
  w.setup();
  limits.max_energy = energy_ceiling(w);
  try {
    for (long s = 0; s < steps; ++s) {
      w.step();
      check_world(w, limits);
      o.max_ke = std::max(o.max_ke, w.kinetic_energy());
    }
  } catch (const SimulationError& e) {
    o.caught = e.what();
  }
  o.kinetic_energy = w.kinetic_energy();
  for (std::size_t k = 0; k < w.walls().size(); ++k)
    if (w.walls()[k].name == "floor") o.floor_force = w.wall_loads()[k].normal.z;
  return o;
}

// A vertical column of n unit grains on a floor, each placed `gap` above the one below.
inline World column(int n, double dt, const ContactParams& p, double gap = 0.0) {
  WorldConfig cfg;
  cfg.pair = p;
  cfg.dt = dt;
  World w(cfg, {plane("floor", {0, 0, 0}, {0, 0, 1}, p)});
  for (int i = 0; i < n; ++i) w.add_particle({{0, 0, 0.5 + i * (1.0 + gap)}, {}, {}, 1.0, 1.0});
  return w;
}

// The same grains (positions, velocities, spins) in a World of another time step; for scenes
// without tangential history (a vertical column), the state is all there is.
inline World with_dt(const World& from, double dt) {
  WorldConfig cfg = from.config();
  cfg.dt = dt;
  World w(cfg, from.walls());
  const Particles& p = from.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    w.add_particle({p.x[i], p.v[i], p.omega[i], 2.0 * p.radius[i], p.mass[i], p.fixed[i] != 0});
  return w;
}

}  // namespace hscell::dem::stress
