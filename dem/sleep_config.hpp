#pragma once
// The thresholds of sleeping grains (dem/sleep.hpp), a scene's [sleep] table.

namespace hscell::dem {

struct SleepConfig {
  bool enabled = false;
  // Measured against seed noise on the study's base pour (bench/README.md, "Sleeping grains").
  double speed = 0.01;      // sqrt(g d): slower (and spinning slower, omega r) grains are still...
  double force = 0.05;      // ... if the net force on them is below this, in m g (torque: m g r)
  double time = 0.5;        // still for this long (tau): asleep
  double wake_force = 0.1;  // a sleeper pushed by more than this (in m g) wakes
  // A pour wakes every grain this long (tau) before it measures a batch, and keeps them awake
  // through the measurement: the forces its frozen contacts held relax first. 0: measured as
  // the pile sleeps (README "Sleeping grains").
  double relax_time = 0.0;
};

}  // namespace hscell::dem
