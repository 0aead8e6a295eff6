// The integrators on a dashpot alone (force -c m v, torque -c I w), where the two differ most:
// velocity Verlet as LAMMPS runs it (the dashpot fed the half-step velocity) damps any c dt < 2, Gear-3's predictor-corrector only
// c dt < kGearDashpotLimit (0.546). The scene check's Gear bound rests on that number.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/integrator.hpp"
#include "dem/scene_check.hpp"

using namespace hscell::dem;

namespace {

// |v| + R |w| after `steps` steps of a dashpot of rate c, from v = w = 1.
double after_dashpot(IntegratorKind kind, double c_dt, int steps = 400) {
  const double dt = 0.001, c = c_dt / dt;
  Particles p;
  p.add({{0, 0, 0}, {1.0, 0, 0}, {0, 1.0, 0}, 1.0, 1.0});
  auto damp = [&] {
    p.f[0] = p.v[0] * (-c * p.mass[0]);
    p.torque[0] = p.omega[0] * (-c * p.inertia(0));
  };
  Integrator integ(kind);
  damp();
  integ.start(p, dt);
  for (int s = 0; s < steps; ++s) {
    integ.before_forces(p, dt);
    damp();
    integ.after_forces(p, dt);
  }
  return norm(p.v[0]) + p.radius[0] * norm(p.omega[0]);
}

}  // namespace

TEST(IntegratorStability, GearDampsADashpotOnlyBelowItsLimit) {
  EXPECT_LT(after_dashpot(IntegratorKind::gear3, 0.98 * kGearDashpotLimit), 1e-3);
  EXPECT_GT(after_dashpot(IntegratorKind::gear3, 1.02 * kGearDashpotLimit), 1.0);
}

TEST(IntegratorStability, VerletDampsADashpotUpToTwo) {
  EXPECT_LT(after_dashpot(IntegratorKind::verlet, 0.98 * kGearDashpotLimit), 1e-3);
  EXPECT_LT(after_dashpot(IntegratorKind::verlet, 1.9), 1e-3);
  EXPECT_GT(after_dashpot(IntegratorKind::verlet, 2.1), 1.0);
}

// Table 1: the tangential dashpot of a contact, with the grains' spin, relaxes at
// gamma_t m_eff (1/m_i + 1/m_j + R^2/I_i + R^2/I_j) = 50 * 0.5 * 7 = 175 per time unit; six
// contacts put a grain's Gear-3 limit at 0.546 / 1050.
TEST(IntegratorStability, TheGearBoundOfTable1) {
  Scene s;
  resolve_defaults(s);
  EXPECT_NEAR(gear_dashpot_limit_dt(s), kGearDashpotLimit / (6.0 * 175.0), 1e-15);
  EXPECT_LT(gear_dashpot_limit_dt(s), 0.001);  // where Gear-3 pours chattered
  EXPECT_GT(gear_dashpot_limit_dt(s), 0.0005);  // where they came to rest
}
