// The watchdog stops states that are no longer physical, and lets physical ones through.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/watchdog.hpp"

using namespace hscell::dem;

namespace {

World two_grains(Vec3 v) {
  WorldConfig cfg;
  cfg.gravity = {};
  World w(cfg, {{"floor", {0, 0, -5}, {0, 0, 1}, INFINITY, {}}});
  w.add_particle({{0, 0, 0}, v, {}, 1.0, 1.0});
  w.add_particle({{1.05, 0, 0}, -v, {}, 1.0, 1.0});
  return w;
}

std::string watchdog_message(World& w, int steps, WatchdogLimits limits = {}) {
  try {
    for (int s = 0; s < steps; ++s) {
      w.step();
      check_world(w, limits);
    }
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Watchdog, PassesAnOrdinaryCollision) {
  World w = two_grains({1.0, 0, 0});
  EXPECT_EQ(watchdog_message(w, 200), "");
}

TEST(Watchdog, CatchesGrainsDrivenIntoEachOther) {
  // 100 d/t0 each at dt = 0.002: 0.4 d closer per step, far beyond what the spring can stop.
  World w = two_grains({100.0, 0, 0});
  std::string m = watchdog_message(w, 50);
  EXPECT_NE(m.find("overlap by"), std::string::npos) << m;
  EXPECT_NE(m.find("particles 0 and 1"), std::string::npos) << m;
}

TEST(Watchdog, CatchesNonFiniteValues) {
  World w = two_grains({1.0, 0, 0});
  w.setup();
  w.particles().v[1].y = std::nan("");
  std::string m = watchdog_message(w, 1);
  EXPECT_NE(m.find("particle 1 is not finite"), std::string::npos) << m;
}

TEST(Watchdog, CatchesEnergyFromNowhere) {
  World w = two_grains({1.0, 0, 0});
  WatchdogLimits limits;
  limits.max_ke_per_grain = 0.4;  // the grains have 0.5 each
  std::string m = watchdog_message(w, 1, limits);
  EXPECT_NE(m.find("kinetic energy per grain"), std::string::npos) << m;
}

TEST(Watchdog, CatchesAGrainThroughAWall) {
  World w = two_grains({0, 0, 0});
  w.particles().x[0].z = -4.8;  // 0.3 d into the floor
  std::string m = watchdog_message(w, 1);
  EXPECT_NE(m.find("deep in wall 'floor'"), std::string::npos) << m;
}
