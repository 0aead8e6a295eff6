// The pour's ETA: summed from a per-batch cost that grows with the pile, measured on the batches
// this process poured (a resumed run knows nothing of the batches before it).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "common/progress.hpp"
#include "dem/pour/batch_eta.hpp"

using hscell::dem::BatchEta;

namespace {
double brute_force_sum(double c, double a, double from, double batch, double to) {
  double s = 0;
  for (double N = from + batch; N <= to; N += batch) s += c * std::pow(N, a);
  return s;
}
}  // namespace

TEST(BatchEta, BatchesOnTheGivenPowerLawGiveTheExactRemainingTime) {
  BatchEta eta(2.0);
  for (double N = 12000; N <= 18000; N += 500) eta.add(N, 7.5e-7 * N * N);
  EXPECT_NEAR(eta.cost(40000), 7.5e-7 * 4e4 * 4e4, 1e-9 * 1200);
  const double truth = brute_force_sum(7.5e-7, 2.0, 18000, 500, 40000);
  EXPECT_NEAR(eta.remaining(18000, 500, 40000), truth, 1e-9 * truth);
}

TEST(BatchEta, TwoBatchesAfterAResumeAlreadyForeseeHoursNotMinutes) {
  // The base pour resumed at N = 18 500: two batches of 100 s. The progress display had taken
  // the rate per grain over all grains poured, earlier processes' too: 100 s / 19 000 grains *
  // 21 000 grains, under 4 minutes; the rate per grain since the resume still says an hour.
  BatchEta eta(2.0);
  eta.add(19000, 100);
  eta.add(19500, 100);
  const double c = 100 / std::sqrt(19000.0 * 19000 * 19500 * 19500);  // geometric mean of the levels
  const double truth = brute_force_sum(c, 2.0, 19500, 500, 40000);
  EXPECT_NEAR(eta.remaining(19500, 500, 40000), truth, 1e-9 * truth);
  EXPECT_GT(truth, 2.5 * 3600.0);
  EXPECT_LT(hscell::linear_eta(200, 0.0, 19500.0 / 40000), 240.0);
  EXPECT_LT(hscell::linear_eta(200, 18500.0 / 40000, 19500.0 / 40000), truth / 2);
}

TEST(BatchEta, TheLastBatchMayBeSmaller) {
  BatchEta eta(1.0);
  eta.add(1000, 2.0);
  EXPECT_NEAR(eta.remaining(1000, 500, 1200), 2.0 * 1.2, 1e-12);
  EXPECT_EQ(eta.remaining(1200, 500, 1200), 0.0);
}

TEST(BatchEta, OnlyTheRecentBatchesSetTheLevel) {
  BatchEta eta(2.0);
  for (int k = 0; k < 5; ++k) eta.add(1000 + 500 * k, 1000.0);  // the slow start of another era
  for (std::size_t k = 0; k < BatchEta::kWindow; ++k) {
    const double N = 5000 + 500 * k;
    eta.add(N, 1e-6 * N * N);
  }
  EXPECT_NEAR(eta.cost(20000), 1e-6 * 2e4 * 2e4, 1e-9 * 400);
}

TEST(BatchEta, NoisyBatchTimesGiveTheRemainingTimeWithinAFewTensOfPercent) {
  // Batch times scatter by a factor ~1.35 (log-normal, sigma 0.3) about c N^2 in the base pour.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    BatchEta eta(2.0);
    for (double N = 9000; N < 15000; N += 500) eta.add(N, 7.5e-7 * N * N * std::exp(noise(rng)));
    const double truth = brute_force_sum(7.5e-7, 2.0, 14500, 500, 40000);
    const double ratio = eta.remaining(14500, 500, 40000) / truth;
    EXPECT_GT(ratio, 0.7) << "trial " << trial;
    EXPECT_LT(ratio, 1.4) << "trial " << trial;
  }
}

TEST(BatchEta, NothingSeenIsNoEstimate) {
  BatchEta eta(2.0);
  EXPECT_LT(eta.remaining(0, 500, 1500), 0);
  eta.add(500, 0.0);  // too quick for the clock
  EXPECT_TRUE(eta.empty());
}

TEST(ProgressEta, TheRateCountsOnlyWhatThisProcessDid) {
  // Resumed at half way; 10 s later at 60%: 40% to go at 10% per 10 s.
  EXPECT_DOUBLE_EQ(hscell::linear_eta(10, 0.5, 0.6), 40.0);
  EXPECT_DOUBLE_EQ(hscell::linear_eta(10, 0.0, 0.5), 10.0);
  EXPECT_LT(hscell::linear_eta(10, 0.5, 0.5), 0);
}

// 10^12 grains in batches of 200 once hung the run in this sum (issue 19): beyond
// kExactBatches it is computed in closed form, at once and within 1e-6 of the exact sum.
TEST(BatchEta, ManyBatchesAreSummedInClosedForm) {
  BatchEta eta(1.5);
  eta.add(1000, 2.0);
  const double c = 2.0 / std::pow(1000.0, 1.5);
  const double truth = brute_force_sum(c, 1.5, 1000, 1, 61000.5);
  EXPECT_NEAR(eta.remaining(1000, 1, 61000.5), truth + c * std::pow(61000.5, 1.5), 1e-6 * truth);
  const auto t0 = std::chrono::steady_clock::now();
  const double huge = eta.remaining(1000, 200, 1e12);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.1);
  EXPECT_TRUE(std::isfinite(huge) && huge > 0);
}
