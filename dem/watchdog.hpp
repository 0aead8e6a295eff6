#pragma once
// The engine's watchdog: a state that is no longer physical (a NaN or infinite value, grains
// deeper in each other or in a wall than a set fraction of a diameter, kinetic energy beyond
// what the scene could have given) stops the run with a diagnostic instead of being written
// as a result. Protocols call it at every look at the state and before every checkpoint, so
// the last checkpoint is always a good one.
#include <stdexcept>
#include <string>

#include "dem/world.hpp"

namespace hscell::dem {

class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& what) : std::runtime_error(what) {}
};

struct WatchdogLimits {
  double max_overlap = 0.25;  // of the smaller diameter
  // Kinetic energy per moving grain may not exceed this (units m g d); infinity: no check.
  double max_ke_per_grain = 1e300;
  // Ceiling of the mechanical energy (kinetic plus gravitational, of the moving grains): from
  // energy_ceiling(), refreshed whenever energy enters (grains released). Contacts only
  // dissipate, so a run above it is gaining energy from the integrator: unstable.
  double max_energy = 1e300;
};

// Mechanical energy (kinetic + potential in the world's gravity) of the moving grains.
double mechanical_energy(const World& w);

// What the mechanical energy can reach from now on with no energy coming in: its value now plus
// the elastic energy stored in the contacts (normal springs, and tangential springs with their
// histories; wall shear bounded by Coulomb's limit), plus a slack for the integrator's bounded
// energy error: 5% of the kinetic and elastic energy and 1e-3 m |g| d per moving grain. A
// stable run stays below it (shown for every scene of tests/reliability/test_stability.cpp);
// an unstable one, whose energy grows geometrically, crosses it.
double energy_ceiling(const World& w);

// Throws SimulationError naming the step, the particle(s), the overlap or the values.
void check_world(const World& w, const WatchdogLimits& limits);

}  // namespace hscell::dem
