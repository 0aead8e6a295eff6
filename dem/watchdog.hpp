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
};

// Throws SimulationError naming the step, the particle(s), the overlap or the values.
void check_world(const World& w, const WatchdogLimits& limits);

}  // namespace hscell::dem
