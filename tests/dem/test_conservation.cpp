// Conservation laws of the engine: energy without dissipation (Verlet's error ~ dt^2), linear
// momentum in grain-grain contacts exactly, angular momentum up to the LAMMPS lever arm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "dem/world.hpp"
#include "listed_pairs.hpp"

using namespace hscell::dem;

namespace {

// A cloud of grains in a box of six frictionless elastic walls, no gravity.
World gas_in_box(double dt, double mu, double gamma, bool walls, unsigned seed = 7) {
  WorldConfig cfg;
  cfg.dt = dt;
  cfg.gravity = {};
  cfg.pair.mu = mu;
  cfg.pair.gamma_n = gamma;
  cfg.pair.gamma_t = gamma;
  std::vector<Wall> ws;
  if (walls) {
    ContactParams wp;
    wp.mu = 0.0;
    wp.gamma_n = 0.0;
    wp.gamma_t = 0.0;
    const double L = 6.0;
    ws = {{"x0", {0, 0, 0}, {1, 0, 0}, INFINITY, wp}, {"x1", {L, 0, 0}, {-1, 0, 0}, INFINITY, wp},
          {"y0", {0, 0, 0}, {0, 1, 0}, INFINITY, wp}, {"y1", {0, L, 0}, {0, -1, 0}, INFINITY, wp},
          {"z0", {0, 0, 0}, {0, 0, 1}, INFINITY, wp}, {"z1", {0, 0, L}, {0, 0, -1}, INFINITY, wp}};
  }
  World w(cfg, ws);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        Vec3 x{0.9 + 1.4 * i + 0.1 * u(rng), 0.9 + 1.4 * j + 0.1 * u(rng), 0.9 + 1.4 * k + 0.1 * u(rng)};
        w.add_particle({x, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 1.0, 1.0});
      }
  return w;
}

Vec3 momentum(const Particles& p) {
  Vec3 m{};
  for (std::size_t i = 0; i < p.size(); ++i) m += p.v[i] * p.mass[i];
  return m;
}

Vec3 angular_momentum(const Particles& p) {
  Vec3 l{};
  for (std::size_t i = 0; i < p.size(); ++i) l += cross(p.x[i], p.v[i]) * p.mass[i] + p.omega[i] * p.inertia(i);
  return l;
}

double max_energy_error(double dt, double t_end) {
  World w = gas_in_box(dt, 0.0, 0.0, true);
  w.setup();
  const double e0 = w.kinetic_energy();
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s < steps; ++s) {
    w.step();
    // Total energy = kinetic + elastic; sampled when no contact is open the elastic part is 0.
    bool any = false;
    const Particles& p = w.particles();
    for (std::size_t i = 0; i < p.size() && !any; ++i) {
      for (std::uint32_t k = w.neighbors().begin(i); k < w.neighbors().end(i); ++k)
        if (w.neighbors().touching()[k]) any = true;
      for (const Wall& wall : w.walls())
        if (dot(p.x[i] - wall.point, wall.normal) < p.radius[i]) any = true;
    }
    if (!any) worst = std::max(worst, std::fabs(w.kinetic_energy() - e0) / e0);
  }
  return worst;
}

}  // namespace

TEST(Conservation, EnergyWithoutDissipationErrorScalesAsDtSquared) {
  const double dt = 0.002, t_end = 10.0;
  double e1 = max_energy_error(dt, t_end);
  double e2 = max_energy_error(dt / 2, t_end);
  std::printf("energy error dt=%g: %.3e, dt/2: %.3e\n", dt, e1, e2);
  EXPECT_LT(e1, 1e-2);
  // Second order: halving dt divides the error by about four (collisions are chaotic, so the
  // two runs are not the same trajectory; allow 2.5 to 6).
  EXPECT_GT(e1 / e2, 2.5) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 6.5) << e1 << " " << e2;
}

TEST(Conservation, LinearMomentumExactInGrainContacts) {
  World w = gas_in_box(0.002, 0.5, 50.0, false);
  w.setup();
  const Vec3 p0 = momentum(w.particles());
  double contacts = 0;
  for (int s = 0; s < 3000; ++s) {
    w.step();
    for (auto t : w.neighbors().touching()) contacts += t;
  }
  EXPECT_GT(contacts, 100);  // the test means something only if grains collided
  const Vec3 p1 = momentum(w.particles());
  EXPECT_NEAR(p1.x, p0.x, 1e-12);
  EXPECT_NEAR(p1.y, p0.y, 1e-12);
  EXPECT_NEAR(p1.z, p0.z, 1e-12);
}

// LAMMPS applies the tangential force at lever arms R_i and R_j, which add up to R_i + R_j,
// not to the centre distance r = R_i + R_j - delta: each contact changes the total angular
// momentum at the rate -delta n x F_t. The test integrates exactly that rate and checks that it
// accounts for the whole change, so that nothing else (a sign, a missing torque) leaks.
TEST(Conservation, AngularMomentumChangesOnlyByTheLeverArmTerm) {
  World w = gas_in_box(0.0005, 0.5, 50.0, false, 11);
  w.setup();
  const Vec3 l0 = angular_momentum(w.particles());
  Vec3 predicted{};
  double lever_scale = 0.0;
  for (int s = 0; s < 8000; ++s) {
    // Rate from the forces of the state before the step, trapezoid with the one after.
    auto rate = [&] {
      Vec3 r{};
      const Particles& p = w.particles();
      const auto& buf = w.pair_forces();
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::uint32_t k = w.neighbors().begin(i); k < w.neighbors().end(i); ++k) {
          if (!w.neighbors().touching()[k]) continue;
          std::uint32_t j = w.neighbors().partner()[k];
          Vec3 del = p.x[i] - p.x[j];
          double rr = norm(del);
          double delta = p.radius[i] + p.radius[j] - rr;
          // torque buffer holds n x F_t
          r -= buf.torque[k] * delta;
        }
      return r;
    };
    Vec3 before = rate();
    w.step();
    Vec3 after = rate();
    predicted += (before + after) * (0.5 * w.config().dt);
    lever_scale += 0.5 * w.config().dt * (norm(before) + norm(after));
  }
  Vec3 change = angular_momentum(w.particles()) - l0;
  std::printf("angular momentum change %.3e, lever-arm prediction %.3e, mismatch %.3e, scale %.3e\n", norm(change), norm(predicted), norm(change - predicted), lever_scale);
  ASSERT_GT(lever_scale, 1e-6);
  EXPECT_LT(norm(change - predicted), 1e-4 * lever_scale) << norm(change) << " " << norm(predicted);
}

// The frictional step learns which pairs began or ended touching from its last step's contacts
// (PairForceBuffer::LastContacts) instead of from every pair's flag: after each step of a gas
// whose contacts open and close, every pair's flag says whether the two grains overlap, and a
// pair apart has no history and no force.
TEST(PairState, EveryPairsFlagHistoryAndForceFollowItsOverlap) {
  World w = gas_in_box(0.0005, 0.5, 5.0, true, 3);
  w.setup();
  std::size_t began = 0, ended = 0;
  std::vector<std::uint8_t> before;
  std::uint64_t generation = NeighborList::kNoGeneration;
  for (int s = 0; s < 6000; ++s) {
    w.step();
    const NeighborList& nl = w.neighbors();
    const Particles& p = w.particles();
    const PairForceBuffer& buf = w.pair_forces();
    for (std::uint32_t k = 0; k < nl.pairs(); ++k) {
      const bool overlap = hscell::dem::testing::overlaps(p, nl, k);
      ASSERT_EQ(nl.touching()[k] != 0, overlap) << "step " << s << ", pair " << k;
      if (overlap) continue;
      ASSERT_EQ(norm2(nl.history()[k]), 0.0) << "step " << s << ", pair " << k;
      ASSERT_EQ(norm2(buf.force[k]) + norm2(buf.torque[k]), 0.0) << "step " << s << ", pair " << k;
    }
    if (nl.generation() == generation)
      for (std::uint32_t k = 0; k < nl.pairs(); ++k) began += !before[k] && nl.touching()[k], ended += before[k] && !nl.touching()[k];
    before = nl.touching();
    generation = nl.generation();
  }
  std::printf("between rebuilds %zu contacts began and %zu ended\n", began, ended);
  EXPECT_GT(began, 50u);  // the test means something only if contacts opened and closed
  EXPECT_GT(ended, 50u);
}
