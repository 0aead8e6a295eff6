// Numerical stress tests (issue: reliability). Each scene is run under the watchdog, with the
// energy ceiling; the claim tested is the README's stability table: below the bounds the run is
// right (against an analytic result or a conservation law), above the scene validation's limit
// a forced run is stopped by the watchdog, never finished with wrong numbers. The same sweep on
// a settled pile of 3438 grains is bench/dem/stability_sweep.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/input_error.hpp"
#include "dem/scene.hpp"
#include "dem/scene_check.hpp"
#include "stress_scenes.hpp"

using namespace hscell::dem;
using namespace hscell::dem::stress;

namespace {

// The scene's limits for Table 1 contacts (the world's contacts are the scene defaults).
double contact_limit() {
  Scene s;
  resolve_defaults(s);
  return stability_limit_dt(s);
}
double packing_limit() {
  Scene s;
  resolve_defaults(s);
  return packing_limit_dt(s);
}

const char* verdict(const Outcome& o) { return o.caught ? "stopped by the watchdog" : "ran to the end"; }

}  // namespace

// A column of 5 grains settled on the floor, then stepped at dt from far below to past the
// limit the scene validation enforces. Below the packing bound: at rest, the floor carries the
// weight to 1e-9. Above the contact limit (a scene would be refused; here the World is built
// directly): the watchdog stops every run.
TEST(Stability, DtSweepOnASettledColumn) {
  const ContactParams p;
  const double limit = contact_limit(), packing = packing_limit();
  std::printf("    contact limit %.5f, packing bound %.5f\n", limit, packing);
  World settled = column(5, 0.0005, p);
  ASSERT_FALSE(run(settled, 10.0).caught);  // settle at a small dt first
  for (double f : {0.02, 0.05, 0.1, 0.11, 0.3, 0.5, 0.8, 0.99, 1.01, 1.2, 1.5, 2.0, 4.0}) {
    const double dt = f * limit;
    World at = with_dt(settled, dt);
    const Outcome o = run(at, 20.0);
    std::printf("    dt = %.5f (%.2f of the limit): %s, floor %.9f of weight 5, ke %.2e%s%s\n", dt, f, verdict(o),
                o.floor_force, o.kinetic_energy, o.caught ? ": " : "", o.caught ? o.caught->substr(0, 90).c_str() : "");
    if (dt <= packing) {
      EXPECT_FALSE(o.caught) << dt;
      EXPECT_NEAR(o.floor_force, 5.0, 1e-9) << dt;
      EXPECT_LT(o.kinetic_energy, 1e-20) << dt;
    }
    if (dt >= limit) EXPECT_TRUE(o.caught) << "dt " << dt << " above the limit ran to the end";
    // In between, a chain of contacts is stiffer than one contact: the column may chatter (a
    // period-two oscillation that looks at rest, with a wrong load) and nothing in one state
    // shows it. The scene validation says so: a pour is refused there, a free run warned.
    if (dt > packing && dt < limit) {
      Scene s;
      resolve_defaults(s);
      s.run.dt = dt;
      EXPECT_THROW(validate_scene(s), hscell::InputError) << "a pour at dt " << dt;
      s.protocol = "free";
      s.particles.push_back({{0, 0, 0.5}, {}, {}, 1.0, 1.0});
      bool warned = false;
      for (const std::string& wmsg : validate_scene(s)) warned |= wmsg.find("12 neighbours and 3 walls") != std::string::npos;
      EXPECT_TRUE(warned) << "a free run at dt " << dt;
    }
  }
}
