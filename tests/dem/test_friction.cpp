// Tangential contact physics: the Coulomb limit, stick and slip of the history, its rotation
// into the tangent plane and its erasure, and the classic slide-to-roll transition.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/contact/hertz.hpp"
#include "dem/contact/hooke.hpp"
#include "dem/world.hpp"

using namespace hscell::dem;

namespace {

Vec3 unit(Vec3 a) { return a * (1.0 / norm(a)); }

}  // namespace

TEST(ContactLaw, CoulombLimitNeverExceeded) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ContactParams p;
  int slipping = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Vec3 n = unit({u(rng), u(rng), u(rng)});
    double r = 1.0 - 0.02 * (0.5 + 0.5 * u(rng));
    ContactGeometry g{n * r, r * r, 1.0, 0.25};
    ContactKinematics k{{3 * u(rng), 3 * u(rng), 3 * u(rng)}, {u(rng), u(rng), u(rng)}, 0.5};
    Vec3 shear{0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)};
    ContactResult out = Hooke::evaluate<true>(p, 0.002, true, g, k, &shear);
    double fn = dot(out.force, n);
    Vec3 ft = out.force - n * fn;
    EXPECT_LE(norm(ft), p.mu * std::fabs(fn) * (1 + 1e-12) + 1e-14);
    if (norm(ft) > p.mu * std::fabs(fn) * (1 - 1e-9)) ++slipping;
    // Tangential force and history lie in the tangent plane.
    EXPECT_NEAR(dot(shear, n), 0.0, 1e-12);
    // Torque is -R n x F_t per unit radius: perpendicular to n and to F_t.
    EXPECT_NEAR(dot(out.torque, n), 0.0, 1e-12);
  }
  EXPECT_GT(slipping, 1000);  // both regimes were exercised
  EXPECT_LT(slipping, 19000);
}

TEST(ContactLaw, StickingHistoryIsTheIntegratedSlip) {
  // Resting overlap, a tiny steady tangential slip: F_t = -(k_t u + m gamma_t v_s) with u = v_s t.
  ContactParams p;
  const Vec3 n{0, 0, 1};
  const double r = 0.99;
  ContactGeometry g{n * r, r * r, 1.0, 0.25};
  ContactKinematics k{{1e-3, 0, 0}, {}, 0.5};
  Vec3 shear{};
  const double dt = 0.002;
  ContactResult out{};
  for (int s = 0; s < 10; ++s) out = Hooke::evaluate<true>(p, dt, true, g, k, &shear);
  EXPECT_NEAR(shear.x, 10 * dt * 1e-3, 1e-15);
  EXPECT_NEAR(out.force.x, -(p.kt * shear.x + 0.5 * p.gamma_t * 1e-3), 1e-12);
  EXPECT_NEAR(out.force.z, p.kn * (1.0 - r), 1e-9);
}

TEST(ContactLaw, SlippingHistoryIsRescaledToTheCoulombLimit) {
  ContactParams p;
  const Vec3 n{0, 0, 1};
  const double r = 0.99;
  ContactGeometry g{n * r, r * r, 1.0, 0.25};
  ContactKinematics k{{0, 0, 0}, {}, 0.5};
  Vec3 shear{1.0, 0, 0};  // far beyond the limit: k_t u = 571 > mu k_n delta = 10
  ContactResult out = Hooke::evaluate<true>(p, 0.002, true, g, k, &shear);
  const double fn = p.kn * (1.0 - r);
  EXPECT_NEAR(out.force.x, -p.mu * fn, 1e-9);
  EXPECT_NEAR(shear.x, p.mu * fn / p.kt, 1e-12);  // at rest the history is exactly F_t / k_t
}

TEST(ContactLaw, HistoryRotatesIntoTheTangentPlane) {
  ContactParams p;
  p.mu = 100.0;  // no slip
  Vec3 n = unit({0.0, 0.1, 1.0});
  ContactGeometry g{n * 0.99, 0.99 * 0.99, 1.0, 0.25};
  ContactKinematics k{{}, {}, 0.5};
  Vec3 shear{0.0, 0.0, 1e-3};  // partly along the normal after the contact turned
  Hooke::evaluate<true>(p, 0.002, true, g, k, &shear);
  EXPECT_NEAR(dot(shear, n), 0.0, 1e-15);
  EXPECT_NEAR(shear.y, -1e-3 * n.z * n.y, 1e-15);  // u - (u.n) n
}

TEST(ContactLaw, HertzScalesEveryTermBySqrtOfDeltaReff) {
  ContactParams p;
  p.mu = 100.0;
  const Vec3 n{0, 0, 1};
  const double r = 0.98, reff = 0.25;
  ContactGeometry g{n * r, r * r, 1.0, reff};
  ContactKinematics k{{0.01, 0, -0.2}, {}, 0.5};
  Vec3 s1{1e-4, 0, 0}, s2 = s1;
  ContactResult h = Hertz::evaluate<true>(p, 0.002, true, g, k, &s1);
  ContactResult l = Hooke::evaluate<true>(p, 0.002, true, g, k, &s2);
  const double f = std::sqrt((1.0 - r) * reff);
  EXPECT_NEAR(h.force.x, f * l.force.x, 1e-12);
  EXPECT_NEAR(h.force.z, f * l.force.z, 1e-12);
}

TEST(WallHistory, ErasedWhenTheContactOpens) {
  WorldConfig cfg;
  cfg.gravity = {};
  Wall bottom{"bottom", {0, 0, 0}, {0, 0, 1}, INFINITY, {}};
  World w(cfg, {bottom});
  // Oblique impact: the grain slides while in contact, then leaves.
  w.add_particle({{0, 0, 0.5005}, {0.5, 0, -0.5}, {}, 1.0, 1.0});
  bool seen_contact = false;
  for (int s = 0; s < 400; ++s) {
    w.step();
    if (w.wall_loads()[0].contacts) seen_contact = true;
  }
  ASSERT_TRUE(seen_contact);
  EXPECT_EQ(w.wall_loads()[0].contacts, 0u);
  EXPECT_GT(w.particles().x[0].z, 0.51);
  // A fresh contact starts from zero history: bring the grain back and compare with a new one.
  World fresh(cfg, {bottom});
  fresh.add_particle({{0, 0, 0.5005}, w.particles().v[0] * 0.0 + Vec3{0.5, 0, -0.5}, w.particles().omega[0], 1.0, 1.0});
  World again = w;
  again.particles().x[0] = {0, 0, 0.5005};
  again.particles().v[0] = {0.5, 0, -0.5};
  for (int s = 0; s < 30; ++s) {
    fresh.step();
    again.step();
  }
  EXPECT_NEAR(fresh.particles().v[0].x, again.particles().v[0].x, 1e-12);
  EXPECT_NEAR(fresh.particles().omega[0].y, again.particles().omega[0].y, 1e-12);
}

// A sphere launched sliding (v0, no spin) on a frictional plane: friction mu m g slows it and
// spins it up, v = v0 - mu g t and R w = (5/2) mu g t, until v = R w at t* = 2 v0 / (7 mu g); then
// it rolls at 5/7 v0. In the DEM the tangential dashpot ends the Coulomb phase a little before
// t* (when the spring-dashpot can hold the remaining slip), and the slip then decays on the
// time scale m gamma_t / k_t, so the test checks the sliding kinematics, the end of the Coulomb
// phase within 6% before t*, and the final rolling speed.
TEST(Friction, SlidingSphereStartsRollingAtFiveSevenths) {
  WorldConfig cfg;
  cfg.dt = 0.0005;
  ContactParams wp;
  wp.mu = 0.3;
  Wall bottom{"bottom", {0, 0, 0}, {0, 0, 1}, INFINITY, wp};
  World w(cfg, {bottom});
  const double v0 = 2.0, g = 1.0;
  // Resting on the plane at the static overlap m g / k_n.
  w.add_particle({{0, 0, 0.5 - 1.0 / wp.kn}, {v0, 0, 0}, {}, 1.0, 1.0});
  const double t_star = 2 * v0 / (7 * wp.mu * g);
  double coulomb_end = -1;
  bool checked_half = false;
  for (int s = 0; s < static_cast<int>(3 * t_star / cfg.dt); ++s) {
    w.step();
    const Particles& p = w.particles();
    const double t = w.time();
    if (!checked_half && t >= 0.5 * t_star) {
      checked_half = true;
      EXPECT_NEAR(p.v[0].x, v0 - wp.mu * g * t, 1e-3 * v0);
      EXPECT_NEAR(p.radius[0] * p.omega[0].y, 2.5 * wp.mu * g * t, 1e-3 * v0);
    }
    const WallLoad& L = w.wall_loads()[0];
    if (coulomb_end < 0 && norm(L.tangential) < wp.mu * norm(L.normal) * (1 - 1e-9)) coulomb_end = t;
  }
  const Particles& p = w.particles();
  EXPECT_NEAR(p.v[0].x, 5.0 / 7.0 * v0, 1e-3 * v0);
  EXPECT_NEAR(p.radius[0] * p.omega[0].y, 5.0 / 7.0 * v0, 1e-3 * v0);
  EXPECT_LT(coulomb_end, t_star);
  EXPECT_GT(coulomb_end, 0.94 * t_star);
}

// The branch-free rescale of the stepping block loop gives the bits of LAMMPS's branches, sticking
// and slipping (the same law, two rescale policies).
TEST(ContactLaw, BranchFreeStepLawIsBitForBitTheLammpsLaw) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int slipping = 0;
  for (bool hertz : {false, true})
    for (int trial = 0; trial < 20000; ++trial) {
      ContactParams p;
      p.mu = 0.5 * (1 + u(rng));
      Vec3 n = unit({u(rng), u(rng), u(rng)});
      double r = 1.0 - 0.02 * (0.5 + 0.5 * u(rng));
      ContactGeometry g{n * r, dot(n * r, n * r), 1.0, 0.25};
      ContactKinematics k{{2 * u(rng), 2 * u(rng), 2 * u(rng)}, {u(rng), u(rng), u(rng)}, 0.5};
      Vec3 s1{0.01 * u(rng), 0.01 * u(rng), 0.01 * u(rng)}, s2 = s1;
      ContactResult a = hertz ? Hertz::evaluate<true>(p, 0.002, true, g, k, &s1)
                              : Hooke::evaluate<true>(p, 0.002, true, g, k, &s1);
      Vec3 f, t;
      (hertz ? Hertz::advance_lane : Hooke::advance_lane)(
          p, 0.002, g.del.x, g.del.y, g.del.z, g.rsq, g.radsum, g.reff, k.vr.x, k.vr.y, k.vr.z, k.wsum.x, k.wsum.y,
          k.wsum.z, k.meff, s2.x, s2.y, s2.z, f.x, f.y, f.z, t.x, t.y, t.z);
      ASSERT_EQ(a.force.x, f.x);
      ASSERT_EQ(a.force.y, f.y);
      ASSERT_EQ(a.force.z, f.z);
      ASSERT_EQ(a.torque.x, t.x);
      ASSERT_EQ(a.torque.z, t.z);
      ASSERT_EQ(s1.x, s2.x);
      ASSERT_EQ(s1.y, s2.y);
      ASSERT_EQ(s1.z, s2.z);
      double fn = dot(a.force, n);
      if (norm(a.force - n * fn) > p.mu * std::fabs(fn) * (1 - 1e-9)) ++slipping;
    }
  EXPECT_GT(slipping, 2000);
}
