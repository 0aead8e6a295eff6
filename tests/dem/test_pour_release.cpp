// The release-height shortcut: batches released a gap above the pile with the speed of a fall
// from the top of the cell must build the same pile as batches released from the top.
// Criterion: over 4 seeds per mode, the Welch t statistic of the difference of the means of
// theta, kappa and the packing fraction stays below 3 (a 3-sigma test of "same mean").
#include <gtest/gtest.h>

#include <cmath>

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
      s.pour.release = mode == 0 ? "follow" : "top";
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
