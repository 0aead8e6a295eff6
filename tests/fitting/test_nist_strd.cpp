// The wrapper and the Janssen model against certified results of the NIST StRD suite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fitting/fit.hpp"
#include "fitting/models.hpp"
#include "nist_strd_data.hpp"

namespace hscell::fitting {
namespace {

// NIST prints 11 significant digits; the computed value agrees with them when it is within one
// unit of the last printed digit (the certified value is itself rounded to half a unit).
double last_digit_unit(double certified) { return std::pow(10.0, std::floor(std::log10(std::abs(certified))) - 10.0); }

// Log relative error: the number of correct significant digits.
double lre(double v, double c) { return v == c ? 15.0 : -std::log10(std::abs(v - c) / std::abs(c)); }

void expect_published_digits(double value, double certified, const std::string& what, double units = 1.0) {
  EXPECT_LE(std::abs(value - certified), units * last_digit_unit(certified))
      << what << ": computed " << std::scientific << value << ", certified " << certified;
  std::printf("    %-22s computed %.12e  certified %.10e  LRE %.1f\n", what.c_str(), value, certified, lre(value, certified));
}

// The Janssen model is NIST's y = b1 (1 - exp(-b2 x)) with y_sat = b1 and l = 1 / b2; the
// linearised covariance maps exactly, so se(b2) = se(l) / l^2.
void check_saturation_problem(const nist::Problem& prob, const std::vector<double>& start_b) {
  FitData d{prob.x, prob.y, {}, "x", "y", ""};
  FitOptions opt;
  if (!start_b.empty()) opt.start = {start_b[0], 1.0 / start_b[1]};
  FitOutcome f = fit(janssen(), d, opt);
  std::printf("    %s\n", f.solver.brief_report().c_str());
  ASSERT_TRUE(f.ok()) << f.failure;
  const FitResult& r = *f.result;
  double l = r.values[1];
  expect_published_digits(r.values[0], prob.certified[0], std::string(prob.name) + " b1");
  expect_published_digits(1.0 / l, prob.certified[1], std::string(prob.name) + " b2");
  expect_published_digits(r.standard_errors[0], prob.certified_stderr[0], std::string(prob.name) + " se(b1)");
  expect_published_digits(r.standard_errors[1] / (l * l), prob.certified_stderr[1], std::string(prob.name) + " se(b2)");
  expect_published_digits(r.chi2, prob.certified_rss, std::string(prob.name) + " RSS");
  EXPECT_EQ(r.dof, static_cast<std::size_t>(prob.dof));
  EXPECT_TRUE(r.errors_scaled);
}

TEST(NistStrd, Misra1aThroughJanssenFromAutomaticGuess) { check_saturation_problem(nist::misra1a(), {}); }
TEST(NistStrd, Misra1aThroughJanssenFromStart1) { check_saturation_problem(nist::misra1a(), nist::misra1a().start1); }
TEST(NistStrd, Misra1aThroughJanssenFromStart2) { check_saturation_problem(nist::misra1a(), nist::misra1a().start2); }
TEST(NistStrd, BoxBODThroughJanssenFromAutomaticGuess) { check_saturation_problem(nist::boxbod(), {}); }
TEST(NistStrd, BoxBODThroughJanssenFromStart2) { check_saturation_problem(nist::boxbod(), nist::boxbod().start2); }

// BoxBOD's start 1 (b1 = 1, b2 = 1) is the suite's hard start: far from the minimum, the
// trust region slides into the degenerate limit b2 -> infinity (l -> 0, a constant at the mean,
// RSS 9771.5). That is not a minimum inside the law's domain, and the fit must say so rather than
// report numbers; the automatic guess (above) avoids the trap.
TEST(NistStrd, BoxBODFromStart1IsRefusedNotMisreported) {
  nist::Problem prob = nist::boxbod();
  FitData d{prob.x, prob.y, {}, "x", "y", ""};
  FitOptions opt;
  opt.start = {prob.start1[0], 1.0 / prob.start1[1]};
  FitOutcome f = fit(janssen(), d, opt);
  std::printf("    %s\n    %s\n", f.solver.brief_report().c_str(), f.failure.c_str());
  EXPECT_FALSE(f.ok());
  EXPECT_NE(f.failure.find("l ran to its bound 0"), std::string::npos) << f.failure;
  EXPECT_THROW(f.value("l"), std::logic_error);
}

// Thurber: a 7-parameter rational model, unbounded, fitted as a Model through the same fit().
Model thurber_model(const std::vector<double>& start) {
  Model m;
  m.name = "thurber";
  m.parameters = {"b1", "b2", "b3", "b4", "b5", "b6", "b7"};
  m.bounds.assign(7, Bound{});
  m.value = [](double x, std::span<const double> b) {
    double num = b[0] + x * (b[1] + x * (b[2] + x * b[3]));
    double den = 1.0 + x * (b[4] + x * (b[5] + x * b[6]));
    return num / den;
  };
  m.gradient = [](double x, std::span<const double> b, std::span<double> g) {
    double num = b[0] + x * (b[1] + x * (b[2] + x * b[3]));
    double den = 1.0 + x * (b[4] + x * (b[5] + x * b[6]));
    double p = 1.0;
    for (int k = 0; k < 4; ++k, p *= x) g[k] = p / den;
    p = x;
    for (int k = 4; k < 7; ++k, p *= x) g[k] = -num * p / (den * den);
  };
  m.initial_guess = [start](const FitData&) { return start; };
  return m;
}

// Thurber is ill-conditioned enough (a cubic over a cubic) that double precision pins its
// minimum to about 10.5 digits: the test allows 3 units in the 11th digit (LRE >= 10.3) and
// prints the LRE of each number.
void check_thurber(const std::vector<double>& start) {
  nist::Problem prob = nist::thurber();
  FitData d{prob.x, prob.y, {}, "x", "y", ""};
  FitOutcome f = fit(thurber_model(start), d);
  std::printf("    %s\n", f.solver.brief_report().c_str());
  ASSERT_TRUE(f.ok()) << f.failure;
  for (std::size_t j = 0; j < 7; ++j) {
    expect_published_digits(f.result->values[j], prob.certified[j], "Thurber b" + std::to_string(j + 1), 3.0);
    expect_published_digits(f.result->standard_errors[j], prob.certified_stderr[j],
                            "Thurber se(b" + std::to_string(j + 1) + ")", 3.0);
  }
  expect_published_digits(f.result->chi2, prob.certified_rss, "Thurber RSS");
}

TEST(NistStrd, ThurberFromStart1) { check_thurber(nist::thurber().start1); }
TEST(NistStrd, ThurberFromStart2) { check_thurber(nist::thurber().start2); }

}  // namespace
}  // namespace hscell::fitting
