// Single contacts against the analytic linear spring-dashpot (docs/physics.md, "One contact, analytically"):
// omega = sqrt(k_n/m_eff - gamma_n^2/4), t_c = pi/omega, e_n = exp(-gamma_n t_c/2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "collision_probe.hpp"

using namespace hscell::dem;
using hscell::dem::testing::CollisionResult;
using hscell::dem::testing::head_on_collision;

namespace {

struct Analytic {
  double tc, e;
};
Analytic analytic(double meff, const ContactParams& p = {}) {
  double w = std::sqrt(p.kn / meff - p.gamma_n * p.gamma_n / 4.0);
  double tc = std::numbers::pi / w;
  return {tc, std::exp(-p.gamma_n * tc / 2.0)};
}

// Mean relative errors over 16 phases of the first contact within a step: a single collision's
// error jumps with where the contact happens to end between steps, the average does not.
struct Errors {
  double tc, e;
};
Errors mean_errors(bool wall, IntegratorKind integ, int div) {
  const Analytic a = analytic(wall ? 1.0 : 0.5);
  Errors out{0, 0};
  const int phases = 16;
  for (int k = 0; k < phases; ++k) {
    CollisionResult r = head_on_collision(wall, a.tc / div, integ, {}, (k + 0.5) / phases);
    out.tc += std::fabs(r.contact_time - a.tc) / a.tc / phases;
    out.e += std::fabs(r.restitution - a.e) / a.e / phases;
  }
  return out;
}

// Verlet evaluates the dashpot with half-step velocities (as LAMMPS nve/sphere), so both
// figures converge at first order: each halving of dt halves the error.
void check_verlet(bool wall) {
  Errors prev = mean_errors(wall, IntegratorKind::verlet, 20);
  for (int div : {40, 80, 160, 320}) {
    Errors e = mean_errors(wall, IntegratorKind::verlet, div);
    EXPECT_NEAR(prev.tc / e.tc, 2.0, 0.3) << "t_c/" << div;
    EXPECT_NEAR(prev.e / e.e, 2.0, 0.3) << "t_c/" << div;
    prev = e;
  }
  EXPECT_LT(prev.tc, 2.5e-3);
  EXPECT_LT(prev.e, 1.2e-2);
}

// Gear-3: the contact time converges at second order or better, the restitution (read from
// corrected velocities) at better than first order once dt <= t_c/80.
void check_gear(bool wall) {
  Errors prev = mean_errors(wall, IntegratorKind::gear3, 20);
  for (int div : {40, 80, 160}) {
    Errors e = mean_errors(wall, IntegratorKind::gear3, div);
    EXPECT_GT(prev.tc / e.tc, 3.5) << "t_c/" << div;
    prev = e;
  }
  Errors e80 = mean_errors(wall, IntegratorKind::gear3, 80);
  Errors e160 = mean_errors(wall, IntegratorKind::gear3, 160);
  Errors e320 = mean_errors(wall, IntegratorKind::gear3, 320);
  EXPECT_GT(e80.e / e160.e, 2.5);
  EXPECT_GT(e160.e / e320.e, 2.5);
  EXPECT_LT(e320.e, 2e-5);
  EXPECT_LT(e320.tc, 3e-6);
}

}  // namespace

TEST(Collision, AnalyticTableOfPhysicsMd) {
  EXPECT_NEAR(analytic(0.5).tc, 0.054077, 1e-6);
  EXPECT_NEAR(analytic(0.5).e, 0.2588, 1e-4);
  EXPECT_NEAR(analytic(1.0).tc, 0.084723, 1e-6);
  EXPECT_NEAR(analytic(1.0).e, 0.1203, 1e-4);
}

TEST(Collision, GrainGrainVerletConvergesAtFirstOrder) { check_verlet(false); }
TEST(Collision, GrainWallVerletConvergesAtFirstOrder) { check_verlet(true); }
TEST(Collision, GrainGrainGear3ConvergesFaster) { check_gear(false); }
TEST(Collision, GrainWallGear3ConvergesFaster) { check_gear(true); }

TEST(Collision, UndampedVerletContactIsElasticToSecondOrder) {
  ContactParams p;
  p.gamma_n = 0.0;
  const Analytic a = analytic(0.5, p);
  CollisionResult c = head_on_collision(false, a.tc / 20, IntegratorKind::verlet, p);
  CollisionResult f = head_on_collision(false, a.tc / 200, IntegratorKind::verlet, p);
  EXPECT_NEAR(f.restitution, 1.0, 1e-3);
  double ec = std::fabs(c.restitution - 1.0), ef = std::fabs(f.restitution - 1.0);
  EXPECT_LT(ef, ec);
}
