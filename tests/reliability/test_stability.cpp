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
    if (dt >= limit) {
      EXPECT_TRUE(o.caught) << "dt " << dt << " above the limit ran to the end";
    }
    // In between, a chain of contacts is stiffer than one contact: the column may chatter (a
    // period-two oscillation that looks at rest, with a wrong load) and nothing in one state
    // shows it. The scene validation says so: a pour is refused there, a free run warned.
    if (dt > packing && dt < limit) {
      Scene s;
      resolve_defaults(s);
      s.run.dt = dt;
      EXPECT_THROW(validate_scene(s), hscell::InputError) << "a pour at dt " << dt;
      s.protocol = Protocol::free;
      s.particles.push_back({{0, 0, 0.5}, {}, {}, 1.0, 1.0});
      bool warned = false;
      for (const std::string& wmsg : validate_scene(s)) warned |= wmsg.find("12 neighbours and 3 walls") != std::string::npos;
      EXPECT_TRUE(warned) << "a free run at dt " << dt;
    }
  }
}

namespace {

WorldConfig config(const ContactParams& p, double dt, Vec3 gravity = {0, 0, -1}) {
  WorldConfig cfg;
  cfg.pair = p;
  cfg.dt = dt;
  cfg.gravity = gravity;
  return cfg;
}

// A grain resting on a floor (at its equilibrium overlap), given 1 d/t0 along x, after 5 time
// units with friction mu on the floor.
World slid(double mu) {
  ContactParams p;
  p.mu = mu;
  World w(config(p, 0.0005), {plane("floor", {0, 0, 0}, {0, 0, 1}, p)});
  w.add_particle({{0, 0, 0.5 - 1.0 / p.kn}, {1.0, 0, 0}, {}, 1.0, 1.0});
  const Outcome o = run(w, 5.0);
  EXPECT_FALSE(o.caught) << *o.caught;
  return w;
}

}  // namespace

// mu = 0: nothing acts along the floor; the grain slides on at its speed, without spin.
TEST(Stability, FrictionlessGrainSlidesOnExactly) {
  const World w = slid(0.0);
  EXPECT_NEAR(w.particles().v[0].x, 1.0, 1e-12);
  EXPECT_NEAR(norm(w.particles().omega[0]), 0.0, 1e-12);
  std::printf("    mu = 0: v_x %.15f after 5 time units\n", w.particles().v[0].x);
}

// mu = 10: the grain sticks at once and rolls at 5/7 of its speed (angular momentum about the
// contact point is conserved: m v0 r = m v r + (2/5) m r^2 v / r).
TEST(Stability, VeryFrictionalGrainRollsAtFiveSevenths) {
  const World w = slid(10.0);
  const double v = w.particles().v[0].x, spin = w.particles().omega[0].y * 0.5;
  std::printf("    mu = 10: v %.6f (5/7 = %.6f), omega r %.6f\n", v, 5.0 / 7.0, spin);
  EXPECT_NEAR(v, 5.0 / 7.0, 5e-3);
  EXPECT_NEAR(spin, v, 1e-3);
}

// gamma = 0: an elastic head-on collision keeps its kinetic energy, to the integrator's error,
// which falls with dt.
TEST(Stability, UndampedCollisionKeepsItsEnergy) {
  ContactParams p;
  p.gamma_n = p.gamma_t = 0.0;
  auto energy_error = [&](double dt) {
    World w(config(p, dt, {}), {});
    w.add_particle({{0, 0, 0}, {1, 0, 0}, {}, 1.0, 1.0});
    w.add_particle({{1.5, 0, 0}, {-1, 0, 0}, {}, 1.0, 1.0});
    const double before = w.kinetic_energy();
    const Outcome o = run(w, 1.0);
    EXPECT_FALSE(o.caught) << *o.caught;
    EXPECT_LT(w.particles().v[0].x, 0.0);  // it did collide
    return std::abs(o.kinetic_energy / before - 1.0);
  };
  const double e2 = energy_error(0.002), e05 = energy_error(0.0005);
  std::printf("    gamma = 0: relative energy error %.2e at dt 0.002, %.2e at 0.0005\n", e2, e05);
  EXPECT_LT(e2, 5e-3);
  EXPECT_LT(e05, e2 / 2.0);
}

// k_n = 1e5 (50 times Table 1) with the dt the scene validation allows for it: a column of 5
// settles and carries its weight.
TEST(Stability, StiffContactsWithTheirDt) {
  Scene s;
  s.contact.kn = s.wall.kn = 1e5;
  s.contact.kt = s.wall.kt = 1e5 * 2.0 / 7.0;
  const double dt = 0.9 * packing_limit_dt(s);
  ContactParams p;
  p.kn = 1e5;
  p.kt = 1e5 * 2.0 / 7.0;
  World w = column(5, dt, p);
  const Outcome o = run(w, 20.0);
  ASSERT_FALSE(o.caught) << *o.caught;
  std::printf("    k_n = 1e5, dt %.6f: floor %.12f of 5, ke %.1e\n", dt, o.floor_force, o.kinetic_energy);
  EXPECT_NEAR(o.floor_force, 5.0, 1e-9);
}

// w = 1.05 d: grains dropped into a slot barely wider than they are settle between the plates;
// the floor and the plates' vertical friction together carry the weight.
TEST(Stability, SlotBarelyWiderThanAGrainCarriesTheWeight) {
  ContactParams p;
  World w(config(p, 0.002), {plane("floor", {0, 0, 0}, {0, 0, 1}, p), plane("front", {0, 0, 0}, {0, 1, 0}, p),
                             plane("rear", {0, 1.05, 0}, {0, -1, 0}, p), plane("spacer", {-0.6, 0, 0}, {1, 0, 0}, p),
                             plane("end", {5.6, 0, 0}, {-1, 0, 0}, p)});
  for (int i = 0; i < 6; ++i) w.add_particle({{0.9 * i, 0.5 + 0.02 * (i % 2 ? 1 : -1), 0.6 + 0.3 * i}, {}, {}, 1.0, 1.0});
  const Outcome o = run(w, 30.0);
  ASSERT_FALSE(o.caught) << *o.caught;
  double carried = 0.0;
  for (const WallLoad& l : w.wall_loads()) carried += l.total().z;
  std::printf("    w = 1.05: floor %.6f, all walls %.9f of weight 6, ke %.1e\n", o.floor_force, carried, o.kinetic_energy);
  EXPECT_NEAR(carried, 6.0, 1e-6);
  EXPECT_LT(o.kinetic_energy, 1e-2);  // settled but for slow rolling: spheres have no rolling resistance
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    EXPECT_GT(w.particles().x[i].y, 0.5 - 0.05);
    EXPECT_LT(w.particles().x[i].y, 0.55 + 0.05);
  }
}

// One grain in free fall: velocity Verlet is exact for a constant force.
TEST(Stability, SingleGrainFallsExactly) {
  World w(config(ContactParams{}, 0.002), {});
  w.add_particle({{0, 0, 10}, {}, {}, 1.0, 1.0});
  ASSERT_FALSE(run(w, 2.0).caught);
  EXPECT_NEAR(w.particles().x[0].z, 10.0 - 0.5 * w.time() * w.time(), 1e-12);
  EXPECT_NEAR(w.particles().v[0].z, -w.time(), 1e-12);
}

// Grains at rest in exact contact (centres one diameter apart) exert nothing: nothing moves.
TEST(Stability, GrainsInExactContactStayPut) {
  World w(config(ContactParams{}, 0.002, {}), {});
  w.add_particle({{0, 0, 0}, {}, {}, 1.0, 1.0});
  w.add_particle({{1, 0, 0}, {}, {}, 1.0, 1.0});
  w.add_particle({{1, 1, 0}, {}, {}, 1.0, 1.0});
  ASSERT_FALSE(run(w, 2.0).caught);
  const Particles& q = w.particles();
  EXPECT_EQ(q.x[0].x, 0.0);
  EXPECT_EQ(q.x[1].x, 1.0);
  EXPECT_EQ(q.x[2].y, 1.0);
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(norm(q.v[i]), 0.0);
}

// Fast impacts on the floor: at 5 d/t0 the overlap stays below a quarter diameter and the
// rebound has the analytic restitution exp(-gamma_n t_c / 2); at 30 d/t0 the grain would sink
// 0.67 d into the floor and the watchdog stops it.
TEST(Stability, FastImpactsBounceRightOrAreStopped) {
  const ContactParams p;
  const double omega = std::sqrt(p.kn - p.gamma_n * p.gamma_n / 4.0), e = std::exp(-p.gamma_n * (M_PI / omega) / 2.0);
  {
    World w(config(p, 0.0002, {}), {plane("floor", {0, 0, 0}, {0, 0, 1}, p)});
    w.add_particle({{0, 0, 0.6}, {0, 0, -5}, {}, 1.0, 1.0});
    const Outcome o = run(w, 0.3);
    ASSERT_FALSE(o.caught) << *o.caught;
    const double out = w.particles().v[0].z / 5.0;
    std::printf("    impact at 5: restitution %.5f (analytic %.5f)\n", out, e);
    EXPECT_NEAR(out, e, 0.02 * e);
  }
  {
    World w(config(p, 0.002, {}), {plane("floor", {0, 0, 0}, {0, 0, 1}, p)});
    w.add_particle({{0, 0, 0.6}, {0, 0, -30}, {}, 1.0, 1.0});
    const Outcome o = run(w, 0.3);
    ASSERT_TRUE(o.caught);
    EXPECT_NE(o.caught->find("deep in wall 'floor'"), std::string::npos) << *o.caught;
  }
}

// A column of 100 grains built at its analytic equilibrium (the contact under grain k carries
// the n - k grains above: overlap (n - k) m g / k_n) stays there: the floor carries the weight
// and nothing moves. Dropped from exact contact instead, its slow fundamental mode (damped only
// through relative velocities, at a rate ~ gamma_n (pi / 2n)^2) rings for hundreds of time
// units: physics of the spring-dashpot column, not an instability, and the watchdog lets it be.
TEST(Stability, TallColumnHoldsItsEquilibrium) {
  const int n = 100;
  const ContactParams p;
  WorldConfig cfg = config(p, 0.002);
  World w(cfg, {plane("floor", {0, 0, 0}, {0, 0, 1}, p)});
  double z = 0.5 - n / p.kn;
  for (int k = 0; k < n; ++k) {
    w.add_particle({{0, 0, z}, {}, {}, 1.0, 1.0});
    z += 1.0 - (n - 1 - k) / p.kn;
  }
  const Outcome o = run(w, 20.0);
  ASSERT_FALSE(o.caught) << *o.caught;
  std::printf("    column of %d at equilibrium: floor %.12f, ke %.1e\n", n, o.floor_force, o.kinetic_energy);
  EXPECT_NEAR(o.floor_force, n, 1e-9);
  EXPECT_LT(o.kinetic_energy, 1e-20);
  World dropped = column(n, 0.002, p);
  const Outcome r = run(dropped, 20.0);
  EXPECT_FALSE(r.caught) << *r.caught;
  std::printf("    column of %d dropped from exact contact: ke %.2e after 20 time units\n", n, r.kinetic_energy);
}
