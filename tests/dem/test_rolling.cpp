// Rolling resistance (EPSD, dem/contact/rolling_epsd.hpp) against what it must do: a rolling
// sphere decelerates at (5/7) mu_r g, a sphere at rest on a slope stays there up to
// tan(alpha) = mu_r and rolls with (5/7) g (sin alpha - mu_r cos alpha) above it, the rolling
// dashpot removes exactly the energy C_r w_r^2 dt, and its history travels with the pair.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "box_walls.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"
#include "dem/world.hpp"

using namespace hscell::dem;

namespace {

// One unit sphere resting on the plane z = 0 (at the static overlap) in gravity tilted by
// alpha about y: down the slope is +x.
World sphere_on_plane(const ContactParams& wp, double alpha, Vec3 v, Vec3 omega, double dt = 0.001) {
  WorldConfig cfg;
  cfg.dt = dt;
  cfg.gravity = {std::sin(alpha), 0.0, -std::cos(alpha)};
  World w(cfg, {Wall{"bottom", {0, 0, 0}, {0, 0, 1}, INFINITY, wp}});
  w.add_particle({{0, 0, 0.5 - std::cos(alpha) / wp.kn}, v, omega, 1.0, 1.0});
  return w;
}

ContactParams rolling_wall(double mu_roll, double eta = 0.0) {
  ContactParams wp;
  wp.roll.mu = mu_roll;
  wp.roll.eta = eta;
  return wp;
}

}  // namespace

// Rolling without slip under the full torque mu_r R F_n: m a = F_t, I dw/dt = -R F_t - mu_r R m g,
// a = R dw/dt, so a = -mu_r g m R^2 / (I + m R^2) = -(5/7) mu_r g; it stops after v0 / a, having
// gone v0^2 / (2 a).
TEST(RollingResistance, RollingSphereDeceleratesAtFiveSeventhsMuRollG) {
  const double mu_r = 0.1, v0 = 0.5, g = 1.0;
  World w = sphere_on_plane(rolling_wall(mu_r), 0.0, {v0, 0, 0}, {0, v0 / 0.5, 0});
  const double a = 5.0 / 7.0 * mu_r * g, t_stop = v0 / a;
  const double x0 = w.particles().x[0].x;
  while (w.time() < 0.5 * t_stop) w.step();
  EXPECT_NEAR(w.particles().v[0].x, v0 - a * w.time(), 2e-3 * v0);
  EXPECT_NEAR(w.particles().omega[0].y * 0.5, w.particles().v[0].x, 2e-3 * v0);  // still rolling, not sliding
  EXPECT_NEAR(w.particles().x[0].x - x0, v0 * w.time() - 0.5 * a * w.time() * w.time(), 2e-3 * v0 * t_stop);
  while (w.time() < 1.02 * t_stop) w.step();
  EXPECT_NEAR(w.particles().x[0].x - x0, v0 * v0 / (2 * a), 5e-3 * v0 * v0 / (2 * a));
  EXPECT_LT(std::fabs(w.particles().v[0].x), 1.5e-2 * v0);  // only the rolling spring's small rocking is left
  // Without rolling resistance the same sphere keeps rolling.
  World free = sphere_on_plane(ContactParams{}, 0.0, {v0, 0, 0}, {0, v0 / 0.5, 0});
  while (free.time() < 0.5 * t_stop) free.step();
  EXPECT_NEAR(free.particles().v[0].x, v0, 1e-6);
}

// At rest on a slope the rolling spring must carry R m g sin(alpha), at most mu_r R m g cos(alpha).
TEST(RollingResistance, SphereOnSlopeStopsBelowTheRollingFrictionAngleAndRollsAbove) {
  const double mu_r = 0.1, alpha_r = std::atan(mu_r);
  {
    // Below: released at rest it stays; launched down the slope it decelerates at
    // (5/7) g (mu_r cos - sin) and stops.
    const double alpha = 0.7 * alpha_r;
    World rest = sphere_on_plane(rolling_wall(mu_r, 0.3), alpha, {}, {});
    const double x0 = rest.particles().x[0].x;
    while (rest.time() < 20.0) rest.step();
    EXPECT_LT(norm(rest.particles().v[0]), 1e-6);
    EXPECT_LT(std::fabs(rest.particles().x[0].x - x0), 1e-3);
    const double v0 = 0.2, a = 5.0 / 7.0 * (mu_r * std::cos(alpha) - std::sin(alpha));
    World rolling = sphere_on_plane(rolling_wall(mu_r, 0.3), alpha, {v0, 0, 0}, {0, v0 / 0.5, 0});
    // Measured after the first 10% of the way: while the rolling spring loads (a few steps)
    // its dashpot acts too and takes ~1% of v0 at once, which is the model, not the rate.
    while (rolling.time() < 0.1 * v0 / a) rolling.step();
    const double t1 = rolling.time(), v1 = rolling.particles().v[0].x;
    while (rolling.time() < 0.6 * v0 / a) rolling.step();
    EXPECT_NEAR((v1 - rolling.particles().v[0].x) / (rolling.time() - t1), a, 3e-3 * a);
    while (rolling.time() < 2.0 * v0 / a) rolling.step();
    EXPECT_LT(norm(rolling.particles().v[0]), 1e-6);
  }
  {
    // Above: it rolls away at (5/7) g (sin - mu_r cos).
    const double alpha = 1.5 * alpha_r;
    World w = sphere_on_plane(rolling_wall(mu_r, 0.3), alpha, {}, {});
    while (w.time() < 10.0) w.step();
    const double a = 5.0 / 7.0 * (std::sin(alpha) - mu_r * std::cos(alpha));
    EXPECT_NEAR(w.particles().v[0].x, a * w.time(), 1e-2 * a * w.time());
    EXPECT_NEAR(w.particles().omega[0].y * 0.5, w.particles().v[0].x, 1e-3 * a * w.time());
  }
}

// With no other dashpot and no slip, the mechanical energy (kinetic, gravitational, and the
// springs' as the evaluator counts them) falls by the rolling dashpot's work, sum C_r |w_r|^2 dt,
// and is conserved without it.
TEST(RollingResistance, DashpotRemovesItsWorkFromTheEnergy) {
  auto run = [](double eta, double& dissipated) {
    ContactParams wp = rolling_wall(5.0, eta);  // mu_r so large that the spring never gives
    wp.mu = 5.0;
    wp.gamma_n = wp.gamma_t = 0.0;
    World w = sphere_on_plane(wp, 0.0, {0.05, 0, 0}, {0, 0.1, 0}, 0.0005);
    using E = EpsdRolling<Hooke>;
    const double irot = 0.4 * 0.25 + 0.25;  // I + m R^2
    const double cr = eta * 2.0 * std::sqrt(irot * E::rolling_stiffness(wp, 1.0, 0.5));
    auto energy = [&] {
      const Particles& p = w.particles();
      const double delta = 0.5 - p.x[0].z;
      double e = w.kinetic_energy() + p.x[0].z;
      if (delta > 0) e += E::normal_energy(wp, delta, 0.5) + E::history_energy(wp, delta, 0.5, w.wall_history().shear[0].data());
      return e;
    };
    auto rolling_rate = [&] {  // w_r^2 of the wall contact
      const Vec3 om = w.particles().omega[0];
      return om.x * om.x + om.y * om.y;
    };
    w.setup();
    const double e0 = energy();
    dissipated = 0.0;
    double before = rolling_rate();
    for (int s = 0; s < 4000; ++s) {
      w.step();
      const double after = rolling_rate();
      dissipated += cr * 0.5 * (before + after) * w.config().dt;
      before = after;
    }
    return e0 - energy();
  };
  double dissipated = 0.0;
  const double lost = run(0.2, dissipated);
  ASSERT_GT(dissipated, 1e-3);
  EXPECT_NEAR(lost, dissipated, 0.02 * dissipated);
  double none = 0.0;
  EXPECT_LT(std::fabs(run(0.0, none)), 0.01 * dissipated);
}

// The rolling spring is pair history like the tangential one: rebuilding the list after a
// permutation (by ids) or without one (by index) carries both slots alike, and sign-flipped.
TEST(RollingResistance, PairHistoryCarriedByIdAndByIndexAlike) {
  WorldConfig cfg;
  cfg.pair.roll.mu = 0.1;
  cfg.pair.roll.eta = 0.3;
  World w(cfg, hscell::dem::testing::open_box(2.5, 2.5, cfg.pair));
  ASSERT_EQ(w.neighbors().history_width(), 2u);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.6, 1.9);
  for (int i = 0; i < 25; ++i) w.add_particle({{u(rng), u(rng), 0.6 + 0.4 * i}, {}, {}, 1.0, 1.0});
  for (int s = 0; s < 3000; ++s) w.step();
  const Particles& p = w.particles();
  NeighborList by_index = w.neighbors(), by_id = w.neighbors();
  by_id.save_history(p);
  by_index.build(p);
  by_id.build(p);
  std::size_t rolled = 0;
  for (std::size_t k = 0; k < 2 * by_id.pairs(); ++k) {
    ASSERT_EQ(by_index.history()[k].x, by_id.history()[k].x) << k;
    ASSERT_EQ(by_index.history()[k].y, by_id.history()[k].y) << k;
    if (k % 2 && norm(by_id.history()[k]) > 0) ++rolled;
  }
  EXPECT_GT(rolled, 10u);
}

TEST(RollingResistance, SceneKeysChooseTheRollingEvaluator) {
  Scene s;
  apply_override(s, "contact.mu_roll=0.08");
  apply_override(s, "wall.eta_roll=0.2");
  apply_override(s, "wall.mu_roll=0.05");
  resolve_defaults(s);
  validate_scene(s);
  World w = make_world(s);
  EXPECT_EQ(w.config().pair.roll.mu, 0.08);
  EXPECT_EQ(w.neighbors().history_width(), 2u);
  EXPECT_EQ(w.wall_history().width, 2u);
  EXPECT_NE(scene_to_toml(s).find("mu_roll = 0.08"), std::string::npos);
  World plain = make_world(Scene{});
  EXPECT_EQ(plain.neighbors().history_width(), 1u);
  EXPECT_EQ(plain.wall_history().width, 1u);
  Scene bad;
  apply_override(bad, "contact.mu_roll=-0.1");
  EXPECT_THROW(validate_scene(bad), std::exception);
  // A rolling spring stiff enough to rock faster than the normal spring sets the time-step
  // bound: omega_0 = sqrt(k_r / I_r) = sqrt(1e4 kt / 16 / 0.175) = 1429, 2 / omega_0 < dt.
  Scene stiff;
  apply_override(stiff, "contact.mu_roll=0.1");
  apply_override(stiff, "contact.k_roll=1e4");
  resolve_defaults(stiff);
  EXPECT_LT(stability_limit_dt(stiff), 2.0 / 1428.0);
  EXPECT_THROW(validate_scene(stiff), std::exception);
  Scene soft = stiff;
  soft.contact.roll.mu = 0.0;  // the same k_roll unused: the normal spring's bound
  EXPECT_GT(stability_limit_dt(soft), 0.02);
}
