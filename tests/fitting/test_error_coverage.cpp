// The standard errors are honest: on noisy synthetic data with known sigma, the truth falls
// within one standard error of the fitted value about 68.3% of the time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "fitting/fit.hpp"
#include "fitting/models.hpp"
#include "synthetic.hpp"

namespace hscell::fitting {
namespace {

using testing::linspace;
using testing::noisy_data;

constexpr int kSeeds = 1000;

struct Coverage {
  std::vector<double> fraction;  // per parameter
  double mean_chi2 = 0.0;
  int failures = 0;
};

Coverage coverage(const Model& m, const std::vector<double>& x, const std::vector<double>& truth,
                  const std::vector<double>& sigma, bool give_errors) {
  std::vector<int> inside(truth.size(), 0);
  Coverage c;
  for (int seed = 0; seed < kSeeds; ++seed) {
    std::mt19937_64 rng(1000003ULL * seed + 17);
    FitOutcome f = fit(m, noisy_data(m, x, truth, sigma, give_errors, rng));
    if (!f.ok()) {
      ++c.failures;
      continue;
    }
    for (std::size_t j = 0; j < truth.size(); ++j)
      if (std::abs(f.result->values[j] - truth[j]) <= f.result->standard_errors[j]) ++inside[j];
    c.mean_chi2 += f.result->chi2 / kSeeds;
  }
  std::printf("    %-12s %s:", m.name.c_str(), give_errors ? "sigma given " : "sigma from scatter");
  for (std::size_t j = 0; j < truth.size(); ++j) {
    c.fraction.push_back(static_cast<double>(inside[j]) / kSeeds);
    std::printf("  %s %.3f", m.parameters[j].c_str(), c.fraction.back());
  }
  std::printf("  (mean chi2 %.2f, %d failed fits)\n", c.mean_chi2, c.failures);
  return c;
}

// With sigma known, |fitted - truth| <= se is a 1-sigma Gaussian event: 0.6827. Over 1000 seeds
// the binomial standard deviation is 0.0147; the test accepts [0.64, 0.73] (about 3 sigma) for
// each parameter, and mean chi2 within 3 standard deviations of dof (sd of the mean sqrt(2 dof/1000)).
void expect_honest(const Coverage& c, std::size_t dof, double expected) {
  EXPECT_EQ(c.failures, 0);
  for (double f : c.fraction) {
    EXPECT_GE(f, expected - 0.044);
    EXPECT_LE(f, expected + 0.044);
  }
  double sd = std::sqrt(2.0 * dof / kSeeds);
  EXPECT_NEAR(c.mean_chi2, static_cast<double>(dof), 3 * sd);
}

std::vector<double> relative_sigma(const Model& m, const std::vector<double>& x, const std::vector<double>& p, double rel) {
  std::vector<double> s;
  for (double xi : x) s.push_back(rel * std::abs(m.value(xi, p)) + 1e-3 * std::abs(m.value(x.back(), p)));
  return s;
}

TEST(ErrorCoverage, JanssenWithKnownSigma) {
  Model m = janssen();
  std::vector<double> x = linspace(20.0, 2000.0, 20), p = {0.85, 420.0};
  expect_honest(coverage(m, x, p, relative_sigma(m, x, p, 0.02), true), x.size() - 2, 0.6827);
}

TEST(ErrorCoverage, CourrechWithKnownSigma) {
  Model m = courrech();
  std::vector<double> x = linspace(3.0, 18.0, 10), p = {22.5, 7.0};
  std::vector<double> sigma(x.size(), 0.3);  // degrees
  expect_honest(coverage(m, x, p, sigma, true), x.size() - 2, 0.6827);
}

TEST(ErrorCoverage, ExponentialWithKnownSigma) {
  Model m = exponential();
  std::vector<double> x = linspace(2.0, 18.0, 12), p = {21.0, 0.65, 3.8};
  std::vector<double> sigma(x.size(), 0.15);
  expect_honest(coverage(m, x, p, sigma, true), x.size() - 3, 0.6827);
}

TEST(ErrorCoverage, HydrostaticWithKnownSigma) {
  Model m = hydrostatic();
  std::vector<double> x = linspace(1.0, 120.0, 30), p = {9.0, 18.0, 6.5};
  std::vector<double> sigma(x.size(), 0.05);
  expect_honest(coverage(m, x, p, sigma, true), x.size() - 3, 0.6827);
}

// Without y errors the errors are scaled by chi2/dof, so (fitted - truth)/se follows Student's
// t with dof = 18: P(|t| < 1) = 0.6695. Same band half-width.
TEST(ErrorCoverage, JanssenWithSigmaEstimatedFromScatter) {
  Model m = janssen();
  std::vector<double> x = linspace(20.0, 2000.0, 20), p = {0.85, 420.0};
  std::vector<double> sigma(x.size(), 0.01);
  Coverage c = coverage(m, x, p, sigma, false);
  EXPECT_EQ(c.failures, 0);
  for (double f : c.fraction) {
    EXPECT_GE(f, 0.6695 - 0.044);
    EXPECT_LE(f, 0.6695 + 0.044);
  }
}

}  // namespace
}  // namespace hscell::fitting
