// Stiff stress test: a decay length of 1e-6 over a column 1e4 deep (1e10 decay lengths). BDF
// must get there in a few hundred steps; Adams, whose stability region forces steps ~ l, must
// run out of steps, which shows the problem is really stiff.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "continuum/depth_profile.hpp"
#include "continuum/heap_model.hpp"

using namespace hscell::continuum;

namespace {

JanssenLaw stiff_law() {
  JanssenLaw law;
  law.perimeter_over_area = 4e6;  // l = 1 / (4e6 * 0.5 * 0.5) = 1e-6
  law.kappa = 0.5;
  law.mu_w = 0.5;
  return law;
}

SolverOptions options(Method m, long max_steps) {
  SolverOptions opt;
  opt.method = m;
  opt.rtol = 1e-8;
  opt.atol = 1e-3 * opt.rtol * stiff_law().rho * stiff_law().decay_length();
  opt.max_steps = max_steps;
  return opt;
}

}  // namespace

TEST(Stiffness, BdfCrossesTenBillionDecayLengthsInFewSteps) {
  const JanssenLaw law = stiff_law();
  ASSERT_NEAR(law.decay_length(), 1e-6, 1e-18);
  std::array<double, 4> z{1e-7, 1e-5, 1.0, 1e4};
  DepthProfile p = solve_depth_profile(law, z, options(Method::bdf, 100000));
  for (std::size_t k = 0; k < z.size(); ++k) {
    ASSERT_TRUE(std::isfinite(p.sigma_zz[k]));
    EXPECT_NEAR(p.sigma_zz[k], analytic_sigma(law, z[k]), 1e-6 * analytic_sigma(law, z[k])) << "z=" << z[k];
  }
  EXPECT_LT(p.stats.steps, 1000);
  EXPECT_LT(p.stats.total_rhs_evals(), 2000);
  RecordProperty("bdf_steps", static_cast<int>(p.stats.steps));
  RecordProperty("bdf_rhs_evals", static_cast<int>(p.stats.total_rhs_evals()));
}

TEST(Stiffness, AdamsRunsOutOfStepsOnTheSameProblem) {
  std::array<double, 1> z{1e4};
  EXPECT_THROW(solve_depth_profile(stiff_law(), z, options(Method::adams, 20000)), SolverError);
}

TEST(Stiffness, StiffHeapKeepsItsForceBalance) {
  HeapParams p;
  p.w = 6.0;
  p.theta_deg = 25.0;
  p.kappa = 1e6;  // l = 6e-6 against piles thousands of grains high
  p.mu_w = 0.5;
  std::array<double, 3> N{1e3, 1e6, 1e8};
  SolverOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-14;
  opt.max_steps = 100000;
  HeapCurve c = predict_heap(p, N, opt);
  for (const HeapState& s : c.states) {
    EXPECT_NEAR((s.F_b + s.wall_friction_z) / s.weight, 1.0, 1e-7) << "N=" << s.N;
    EXPECT_NEAR(s.sigma_b, p.rho * p.w / (2 * p.kappa * p.mu_w), 1e-3 * s.sigma_b);
  }
  EXPECT_LT(c.stats.steps, 2000);
}
