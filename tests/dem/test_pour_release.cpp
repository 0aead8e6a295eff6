// The release-height shortcut: batches released a gap above the pile with the speed of a fall
// from the top of the cell must build the same pile as batches released from the top.
// Criterion: over 4 seeds per mode, the Welch t statistic of the difference of the means of
// theta, kappa and the packing fraction stays below 3 (a 3-sigma test of "same mean").
#include <gtest/gtest.h>

#include <cmath>

#include "dem/pour/release_box.hpp"
#include "pour_runner.hpp"

using namespace hscell::dem;
using hscell::dem::testing::run_pour;
using hscell::dem::testing::small_pour;

namespace {

struct Stats {
  double mean, var;
};
Stats stats(const std::vector<double>& v) {
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= v.size();
  for (double x : v) s += (x - m) * (x - m);
  return {m, s / (v.size() - 1)};
}
double welch_t(const std::vector<double>& a, const std::vector<double>& b) {
  Stats x = stats(a), y = stats(b);
  return (x.mean - y.mean) / std::sqrt(x.var / a.size() + y.var / b.size());
}

}  // namespace

TEST(PourRelease, FollowingThePileGivesTheSamePileAsTheFullFall) {
  std::vector<double> theta[2], kappa[2], phi[2], sim_time[2];
  for (int mode = 0; mode < 2; ++mode)
    for (int seed = 1; seed <= 4; ++seed) {
      Scene s = small_pour(400, 100, seed);
      s.pour.release = mode == 0 ? ReleaseMode::follow : ReleaseMode::top;
      const BatchRecord r = run_pour(s).back();
      theta[mode].push_back(r.shape.theta_deg);
      kappa[mode].push_back(r.stresses.kappa);
      phi[mode].push_back(r.packing_fraction);
      sim_time[mode].push_back(r.t);
    }
  double tt = welch_t(theta[0], theta[1]), tk = welch_t(kappa[0], kappa[1]), tp = welch_t(phi[0], phi[1]);
  std::printf("follow vs top: theta %.2f vs %.2f (t = %.2f), kappa %.3f vs %.3f (t = %.2f), phi %.3f vs %.3f (t = %.2f), "
              "simulated time %.0f vs %.0f\n",
              stats(theta[0]).mean, stats(theta[1]).mean, tt, stats(kappa[0]).mean, stats(kappa[1]).mean, tk,
              stats(phi[0]).mean, stats(phi[1]).mean, tp, stats(sim_time[0]).mean, stats(sim_time[1]).mean);
  EXPECT_LT(std::fabs(tt), 3.0);
  EXPECT_LT(std::fabs(tk), 3.0);
  EXPECT_LT(std::fabs(tp), 3.0);
}

// pour.release = box (the study's): a box hanging from the top of the cell, grains at random in
// it without overlap and at rest; its height from pour.box_height or, at 0, from the batch.
TEST(PourRelease, TheBoxHangsFromTheTopOfTheCell) {
  Scene s = small_pour(400, 100, 1);
  s.pour.release = ReleaseMode::box;
  s.pour.box_height = 12.0;
  resolve_defaults(s);
  validate_scene(s);
  const ReleaseBox box = release_box_of(s, 100, 3.0);
  EXPECT_DOUBLE_EQ(box.z0, s.cell.height - 12.0 + 0.5);  // the lowest centre a radius above the box's floor
  EXPECT_DOUBLE_EQ(box.height, 11.0);                     // the highest a radius below cell.height
  RandomStream rng(7);
  const std::vector<Vec3> pos = place_batch(box, 100, 1.0, rng, {});
  ASSERT_EQ(pos.size(), 100u);
  for (std::size_t a = 0; a < pos.size(); ++a) {
    EXPECT_GE(pos[a].z, box.z0);
    EXPECT_LE(pos[a].z, s.cell.height - 0.5);
    EXPECT_GE(pos[a].x, 0.5);
    EXPECT_LE(pos[a].x, s.pour.box_length - 0.5);
    for (std::size_t b = 0; b < a; ++b) EXPECT_GE(norm(pos[a] - pos[b]), 1.0);
  }
  // At 0 the box is as tall as the batch needs, a quarter filled, still below cell.height.
  s.pour.box_height = 0.0;
  const ReleaseBox fitted = release_box_of(s, 100, 3.0);
  EXPECT_DOUBLE_EQ(fitted.height, fill_height(fitted, 100, 1.0));
  EXPECT_DOUBLE_EQ(fitted.z0 + fitted.height, s.cell.height - 0.5);
  // A pile grown into the box cannot be poured on from it.
  EXPECT_THROW(release_box_of(s, 100, s.cell.height - 2.0), std::runtime_error);
}

// pour.release = rest: where follow releases (a gap above the pile), at rest; top: at rest from
// cell.height - 4 up.
TEST(PourRelease, RestAndFollowShareTheBoxTopIsHigh) {
  Scene s = small_pour(400, 100, 1);
  resolve_defaults(s);
  s.pour.release = ReleaseMode::follow;
  const double follow_z0 = release_box_of(s, 100, 7.25).z0;
  EXPECT_DOUBLE_EQ(follow_z0, 7.25 + s.pour.release_gap + 0.5);
  s.pour.release = ReleaseMode::rest;
  EXPECT_DOUBLE_EQ(release_box_of(s, 100, 7.25).z0, follow_z0);
  s.pour.release = ReleaseMode::top;
  EXPECT_DOUBLE_EQ(release_box_of(s, 100, 7.25).z0, s.cell.height - 4.0);
}

// The release velocity: follow gives each grain the speed of a fall from cell.height, the
// others none. Seen on the first batch: its kinetic energy just after release.
TEST(PourRelease, OnlyFollowReleasesGrainsWithTheSpeedOfAFall) {
  for (const ReleaseMode mode : {ReleaseMode::follow, ReleaseMode::rest, ReleaseMode::box, ReleaseMode::top}) {
    Scene s = small_pour(100, 100, 3);
    s.pour.release = mode;
    resolve_defaults(s);
    validate_scene(s);
    World w = make_world(s);
    PourProtocol pour(s);
    std::atomic<bool> stop{true};  // stops at the first look at the pile, 0.1 after release
    hscell::Progress quiet(hscell::Progress::Mode::quiet);
    pour.run(w, stop, [](const BatchRecord&, const World&) {}, quiet);
    double vz_min = 0, vz_mean = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < w.particles().size(); ++i) {
      if (w.particles().fixed[i]) continue;
      vz_min = std::min(vz_min, w.particles().v[i].z);
      vz_mean += w.particles().v[i].z, ++n;
    }
    ASSERT_EQ(n, 100u) << static_cast<int>(mode);
    vz_mean /= static_cast<double>(n);
    if (mode == ReleaseMode::follow) {
      // released a few diameters above the floor: about the fall from cell.height = 25
      EXPECT_LT(vz_mean, -0.7 * std::sqrt(2.0 * s.cell.height)) << static_cast<int>(mode);
    } else {
      // 0.1 of free fall from rest: v = -g t (grains still in the air)
      EXPECT_NEAR(vz_mean, -w.time() * std::fabs(s.gravity.z), 1e-6) << static_cast<int>(mode);
    }
  }
}

// A pour from the study's box: at rest at the end, weight balance held, no grain lost.
TEST(PourRelease, APourFromTheBoxSettlesAndBalances) {
  Scene s = small_pour(400, 100, 2);
  s.pour.release = ReleaseMode::box;
  const std::vector<BatchRecord> recs = run_pour(s);
  ASSERT_EQ(recs.size(), 4u);
  for (const BatchRecord& r : recs) {
    EXPECT_TRUE(r.at_rest) << r.batch;
    EXPECT_LT(std::fabs(r.balance_residual), 0.01) << r.batch;
  }
  EXPECT_EQ(recs.back().grains_lost(), 0u);
  EXPECT_GT(recs.back().shape.theta_deg, 15.0);
}
