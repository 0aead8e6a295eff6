// Small pours of the base scene (w = 6, mu_p = mu_w = 0.5, rough bottom): the weight balance
// after every batch, the pile's growth, the angle of repose, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/pour/pile_geometry.hpp"
#include "pour_runner.hpp"

using namespace hscell::dem;
using hscell::dem::testing::run_pour;
using hscell::dem::testing::small_pour;

namespace {

const std::vector<BatchRecord>& base_pour() {
  static const std::vector<BatchRecord> records = run_pour(small_pour(1000, 125, 1));
  return records;
}

}  // namespace

// At rest the bottom plus the walls' vertical friction carry the whole weight.
TEST(Pour, WeightBalanceHoldsAfterEveryBatch) {
  const auto& recs = base_pour();
  ASSERT_EQ(recs.size(), 8u);
  for (const BatchRecord& r : recs) {
    EXPECT_TRUE(r.at_rest) << "batch " << r.batch;
    EXPECT_LT(std::fabs(r.balance_residual), 0.01) << "batch " << r.batch;
    EXPECT_NEAR(r.forces.F_b + r.forces.wall_friction_z, r.weight, 0.01 * r.weight);
    EXPECT_EQ(r.weight, static_cast<double>(r.N));
  }
  EXPECT_EQ(recs.back().N, 1000u);
  EXPECT_EQ(recs.back().grains_lost(), 0u);  // the cell is long enough
}

// A heap of fixed angle has L and H proportional to sqrt(N): log-log slopes near 1/2.
TEST(Pour, LengthAndHeightGrowLikeSqrtN) {
  const auto& recs = base_pour();
  std::vector<double> lnN, lnL, lnH;
  for (std::size_t k = 2; k < recs.size(); ++k) {  // the first batches are not yet a heap
    lnN.push_back(std::log(static_cast<double>(recs[k].N)));
    lnL.push_back(std::log(recs[k].shape.L));
    lnH.push_back(std::log(recs[k].shape.H));
  }
  LineFit fl = fit_line(lnN, lnL), fh = fit_line(lnN, lnH);
  std::printf("L ~ N^%.3f (+- %.3f), H ~ N^%.3f (+- %.3f), theta = %.1f +- %.1f deg, kappa = %.3f at N = %zu\n", fl.slope,
              fl.slope_err, fh.slope, fh.slope_err, recs.back().shape.theta_deg, recs.back().shape.theta_err_deg,
              recs.back().stresses.kappa, recs.back().N);
  EXPECT_NEAR(fl.slope, 0.5, 0.15);
  EXPECT_NEAR(fh.slope, 0.5, 0.15);
}

TEST(Pour, AngleOfReposeAndKappaArePhysical) {
  const BatchRecord& r = base_pour().back();
  // Frictional spheres (mu 0.5) between close walls: steeper than the ~22 deg of a free heap
  // of such spheres, far below 45.
  EXPECT_GT(r.shape.theta_deg, 18.0);
  EXPECT_LT(r.shape.theta_deg, 35.0);
  EXPECT_GT(r.stresses.kappa, 0.3);
  EXPECT_LT(r.stresses.kappa, 0.8);
  EXPECT_GT(r.packing_fraction, 0.45);
  EXPECT_LT(r.packing_fraction, 0.64);
}

TEST(Pour, SameSeedSameResultBitForBit) {
  auto a = run_pour(small_pour(200, 100, 7));
  auto b = run_pour(small_pour(200, 100, 7));
  auto c = run_pour(small_pour(200, 100, 8));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].forces.F_b, b[k].forces.F_b);
    EXPECT_EQ(a[k].forces.F_v_front, b[k].forces.F_v_front);
    EXPECT_EQ(a[k].shape.L, b[k].shape.L);
    EXPECT_EQ(a[k].t, b[k].t);
  }
  EXPECT_NE(a.back().forces.F_v_front, c.back().forces.F_v_front);
}

// With sleeping grains the bottom (the fixed layer's kept forces among them) and the walls still
// carry the weight after every batch, and most of the pile sleeps when measured.
TEST(Pour, WithSleepingGrainsTheWeightBalanceHolds) {
  Scene s = small_pour(1000, 125, 1);
  s.sleep.enabled = true;
  const auto recs = run_pour(s);
  ASSERT_EQ(recs.size(), 8u);
  for (const BatchRecord& r : recs) {
    EXPECT_TRUE(r.at_rest) << "batch " << r.batch;
    EXPECT_LT(std::fabs(r.balance_residual), 0.01) << "batch " << r.batch;
  }
  const BatchRecord& r = recs.back();
  EXPECT_GT(r.asleep, r.N / 3) << r.asleep << " of " << r.N;
  EXPECT_EQ(r.grains_lost(), 0u);
  // One seed against one seed: the same pile within the spread of seeds (README "Sleeping").
  EXPECT_NEAR(r.shape.theta_deg, base_pour().back().shape.theta_deg, 3.0);
  EXPECT_NEAR(r.stresses.kappa, base_pour().back().stresses.kappa, 0.06);
}

// On a flat plate (no rolling resistance) the first batches spread as a monolayer and lose
// grains to the roller rule; once a heap stands it keeps what is poured on it: the later
// batches lose few grains, come to rest, balance their weight, and the heap has a slope.
TEST(Pour, OnAFlatPlateTheHeapKeepsItsBatches) {
  Scene s = small_pour(1000, 125, 1);
  s.pour.rough_bottom = false;
  s.pour.release = ReleaseMode::rest;
  const auto recs = run_pour(s);
  ASSERT_EQ(recs.size(), 8u);
  for (std::size_t k = 4; k < recs.size(); ++k) {
    const BatchRecord& r = recs[k];
    EXPECT_TRUE(r.at_rest) << "batch " << r.batch;
    EXPECT_LT(std::fabs(r.balance_residual), 0.01) << "batch " << r.batch;
    EXPECT_LT(r.grains_lost() - recs[k - 1].grains_lost(), 125u / 5) << "batch " << r.batch;
  }
  EXPECT_GT(recs.back().shape.theta_deg, 12.0);
  EXPECT_GT(recs.back().N, 600u);
}

// Gear-3 below its dashpot bound (scene_check.hpp) settles a pour as Verlet does; above it, at
// the dt the study's text suggests for it, the pile chatters and the walls and bottom do not
// carry its weight (README, numerical stability).
TEST(Pour, GearSettlesBelowItsDashpotBoundAndChattersAbove) {
  Scene s = small_pour(200, 100, 1);
  s.cell.length = 20;
  s.cell.height = 15;
  s.run.integrator = IntegratorKind::gear3;
  s.pour.max_batch_time = 40;
  s.run.dt = 0.0005;
  double worst_below = 0;
  for (const BatchRecord& r : run_pour(s)) {
    EXPECT_TRUE(r.at_rest) << "batch " << r.batch;
    worst_below = std::max(worst_below, std::fabs(r.balance_residual));
  }
  EXPECT_LT(worst_below, 0.004);
  s.run.dt = 0.001;
  double worst_above = 0;
  for (const BatchRecord& r : run_pour(s)) worst_above = std::max(worst_above, std::fabs(r.balance_residual));
  EXPECT_GT(worst_above, 2.0 * worst_below) << worst_below;
}

// Rough front, rear and spacer walls (pour.rough_*) are grain walls: layers of fixed grains
// whose loads are their walls'. Newton's third law, at every look: what the moving grains get
// from walls and fixed grains (their net force less gravity) is what the walls' loads sum to, so
// every fixed grain is in exactly one wall. And after every batch the walls carry the weight.
TEST(Pour, RoughWallsAreGrainWallsThatCarryTheWeight) {
  Scene s = small_pour(600, 200, 2);
  s.cell.length = 24;
  s.cell.height = 16;
  s.pour.rough_front = s.pour.rough_rear = s.pour.rough_spacer = true;
  s.pour.release = ReleaseMode::rest;
  double worst_newton = 0;
  std::size_t looks = 0, fixed = 0;
  const auto newton = [&](const World& x, const PourProtocol&, bool, bool) {
    const Particles& p = x.particles();
    Vec3 on_moving{}, loads{};
    double scale = 0;
    fixed = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.fixed[i]) on_moving += p.f[i] - s.gravity * p.mass[i], scale += p.mass[i];
      else ++fixed;
    for (const WallLoad& L : x.wall_loads()) loads += L.total();
    worst_newton = std::max(worst_newton, norm(on_moving - loads) / scale);
    ++looks;
  };
  const auto recs = run_pour(s, newton);
  ASSERT_EQ(recs.size(), 3u);
  EXPECT_GT(looks, 100u);
  EXPECT_LT(worst_newton, 1e-9);
  // The layers: a bottom 24 x 6 and walls 24 x 15, 24 x 15 and 4 x 15 grains.
  EXPECT_EQ(fixed, 24u * 6 + 2 * 24 * 15 + 4 * 15);
  for (const BatchRecord& r : recs) {
    EXPECT_TRUE(r.at_rest) << "batch " << r.batch;
    EXPECT_LT(std::fabs(r.balance_residual), 1e-3) << "batch " << r.batch;
  }
  // Once the pile stands twice as high as the cell is wide, the rough walls hold part of it up
  // (on the lowest grains, under the walls' first row, they push down: measured -21 of a weight
  // of 200 after the first batch, +58 of 600 after the third).
  EXPECT_GT(recs.back().shape.H, 10.0);
  EXPECT_GT(recs.back().forces.wall_friction_z, 0.05 * recs.back().weight);
}
