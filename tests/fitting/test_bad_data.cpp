// Every kind of data no fit can honestly use is a clear error, and a failed fit carries no numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "fitting/fit.hpp"
#include "fitting/guess.hpp"
#include "fitting/models.hpp"
#include "synthetic.hpp"

namespace hscell::fitting {
namespace {

using testing::exact_data;
using testing::linspace;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

FitData good_janssen_data() {
  FitData d = exact_data(janssen(), linspace(10.0, 1000.0, 8), {2.0, 300.0});
  // Built then moved in: assigning short literals here trips GCC 12's -Wrestrict false positive.
  std::string x_name = "N", y_name = "sigma_b";
  d.x_name = std::move(x_name);
  d.y_name = std::move(y_name);
  return d;
}

// Runs the fit and returns the InputError message ("" when none was thrown).
std::string input_error(const Model& m, const FitData& d) {
  try {
    fit(m, d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const Model& m, const FitData& d, const std::string& fragment) {
  std::string msg = input_error(m, d);
  EXPECT_NE(msg.find(fragment), std::string::npos) << "expected an error containing '" << fragment << "', got '" << msg << "'";
}

TEST(BadData, FewerPointsThanParameters) {
  FitData d = exact_data(exponential(), {4.0, 8.0}, {20.0, 0.5, 3.0});
  d.yerr = {0.1, 0.1};
  expect_error(exponential(), d, "2 points for 3 parameters");
}

TEST(BadData, AsManyPointsAsParametersWithoutErrorsLeavesNoScatterEstimate) {
  FitData d = exact_data(courrech(), {4.0, 8.0}, {20.0, 5.0});
  expect_error(courrech(), d, "no degree of freedom");
  d.yerr = {0.2, 0.2};  // with errors it is a well-posed (if exact) fit
  EXPECT_EQ(input_error(courrech(), d), "");
}

TEST(BadData, NaNOrInfiniteValuesNameTheirPoint) {
  FitData d = good_janssen_data();
  d.x[3] = kNaN;
  expect_error(janssen(), d, "N at point 4 is NaN");
  d = good_janssen_data();
  d.y[0] = kInf;
  expect_error(janssen(), d, "sigma_b at point 1 is infinite");
  d = good_janssen_data();
  d.yerr.assign(d.size(), 0.1);
  d.yerr[5] = kNaN;
  expect_error(janssen(), d, "sigma_b error at point 6 is NaN");
}

TEST(BadData, ZeroOrNegativeErrors) {
  FitData d = good_janssen_data();
  d.yerr.assign(d.size(), 0.1);
  d.yerr[2] = 0.0;
  expect_error(janssen(), d, "error at point 3 is 0");
  d.yerr[2] = -0.5;
  expect_error(janssen(), d, "error at point 3 is -0.5");
}

TEST(BadData, MagnitudesWhoseSquaresOverflowAreRefused) {
  FitData d = good_janssen_data();
  d.y[0] = 1e200;
  expect_error(janssen(), d, "sigma_b at point 1 is 1e+200: beyond 1e100");
  d = good_janssen_data();
  d.x[7] = -3e150;
  expect_error(janssen(), d, "N at point 8 is -3e+150");
  d = good_janssen_data();
  d.yerr.assign(d.size(), 0.1);
  d.yerr[4] = 5e-324;  // 1/err^2 is infinite: a weight no fit can use
  expect_error(janssen(), d, "sigma_b error at point 5 is 4.94066e-324: below 1e-100");
  d.yerr[4] = 1e-90;  // tiny but squarable: accepted
  EXPECT_EQ(input_error(janssen(), d), "");
}

// A law that overflows on finite data at its starting guess: a failed fit with the point
// named, not an exception out of the solver (found by fuzz_csv).
TEST(FailedFits, ALawThatOverflowsAtItsStartIsAFailureNamingThePoint) {
  Model m = janssen();
  m.value = [](double x, std::span<const double> p) { return x > 500.0 ? std::exp(1000.0) : p[0] * x; };
  m.initial_guess = [](const FitData&) { return std::vector<double>{1.0, 1.0}; };
  FitData d = good_janssen_data();
  FitOutcome f = fit(m, d);
  EXPECT_FALSE(f.ok());
  EXPECT_NE(f.failure.find("cannot be evaluated at its starting guess"), std::string::npos) << f.failure;
  EXPECT_NE(f.failure.find("point 5 (N = 575.714"), std::string::npos) << f.failure;
}

TEST(FailedFits, AGuessOutsideTheDomainIsAFailureNotAnException) {
  Model m = janssen();
  m.initial_guess = [](const FitData&) { return std::vector<double>{1.0, std::nan("")}; };
  FitOutcome f = fit(m, good_janssen_data());
  EXPECT_FALSE(f.ok());
  EXPECT_NE(f.failure.find("no starting guess from these data: the guess of l is nan"), std::string::npos) << f.failure;
}

TEST(FailedFits, XSoSmallThatTheGuessGridUnderflowsIsNoException) {
  // fuzz find 11: x = 1e-322, 1e-3 x underflows to 0 and the grid of decay lengths had no range
  // (std::invalid_argument escaped the fit). Every law with a grid guess now falls back.
  for (const Model& m : {janssen(), hydrostatic()}) {
    FitData d;
    d.x = {1e-322, 0.0, 2e-322, 3e-322};
    d.y = {4.0, 23.0, 27.9, 26.0};
    d.x_name = "w";
    d.y_name = "theta";
    FitOutcome f;
    EXPECT_NO_THROW(f = fit(m, d)) << m.name;
  }
  EXPECT_TRUE(log_grid(0.0, 1.0, 5).empty());
  EXPECT_TRUE(log_grid(1.0, std::numeric_limits<double>::infinity(), 5).empty());
  const std::vector<double> g = log_grid(1.0, 100.0, 3);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_NEAR(g[1], 10.0, 1e-12);
}

TEST(BadData, AllXEqual) {
  FitData d = good_janssen_data();
  d.x.assign(d.size(), 500.0);
  expect_error(janssen(), d, "all 8 values of N are equal");
}

TEST(BadData, SizeMismatch) {
  FitData d = good_janssen_data();
  d.y.pop_back();
  expect_error(janssen(), d, "x has 8 values but y has 7");
  d = good_janssen_data();
  d.yerr = {0.1};
  expect_error(janssen(), d, "but yerr has 1");
}

TEST(BadData, OutsideTheLawsDomain) {
  FitData d = good_janssen_data();
  d.x[0] = -1.0;
  expect_error(janssen_sqrt(), d, "negative");
  FitData t = exact_data(courrech(), linspace(2.0, 18.0, 6), {20.0, 5.0});
  t.x[0] = 0.0;
  expect_error(courrech(), t, "cell thicknesses must be > 0");
  t = exact_data(courrech(), linspace(2.0, 18.0, 6), {20.0, 5.0});
  t.y[1] = 0.41;  // fine: degrees
  t.y[2] = 95.0;
  expect_error(courrech(), t, "in (0, 90)");
}

TEST(FailedFits, NonConvergenceReturnsNoNumbers) {
  FitData d = exact_data(exponential(), linspace(2.0, 18.0, 9), {21.0, 0.65, 3.8});
  FitOptions opt;
  opt.solver.max_iterations = 1;
  opt.solver.polish = false;
  opt.start = {40.0, 3.0, 0.3};
  FitOutcome f = fit(exponential(), d, opt);
  EXPECT_FALSE(f.ok());
  EXPECT_FALSE(f.solver.converged);
  EXPECT_NE(f.failure.find("did not converge"), std::string::npos) << f.failure;
  EXPECT_NE(f.failure.find("iteration limit"), std::string::npos) << f.failure;
  EXPECT_THROW(f.value("theta_inf"), std::logic_error);
  EXPECT_THROW(f.standard_error("Delta"), std::logic_error);
}

TEST(FailedFits, ParametersTheDataCannotDetermineAreRefused) {
  // Three parameters but only two distinct thicknesses: alpha and Delta trade off exactly.
  FitData d;
  d.x = {4.0, 4.0, 4.0, 10.0, 10.0, 10.0};
  d.y = {30.0, 30.2, 29.8, 24.0, 24.1, 23.9};
  FitOutcome f = fit(exponential(), d);
  EXPECT_FALSE(f.ok());
  EXPECT_FALSE(f.failure.empty());
  std::printf("    %s\n", f.failure.c_str());
}

TEST(FailedFits, ADecayLengthRunningToZeroIsNotAResult) {
  // Data already saturated at every x: the best Janssen curve has l -> 0, outside l > 0.
  FitData d;
  d.x = {100.0, 200.0, 300.0, 400.0, 500.0};
  d.y = {5.0, 5.1, 4.9, 5.05, 4.95};
  FitOutcome f = fit(janssen(), d);
  EXPECT_FALSE(f.ok());
  std::printf("    %s\n", f.failure.c_str());
}

TEST(FailedFits, ALayerDepthOfZeroIsAllowed) {
  // Pure Janssen data through the hydrostatic model: z0 = 0 is inside its closed bound.
  FitData d = exact_data(janssen(), linspace(1.0, 100.0, 30), {9.0, 18.0});
  FitOutcome f = fit(hydrostatic(), d);
  ASSERT_TRUE(f.ok()) << f.failure;
  EXPECT_NEAR(f.value("y_sat"), 9.0, 1e-6);
  EXPECT_NEAR(f.value("l"), 18.0, 1e-5);
  // z0 enters the model only at second order near 0, so it creeps there slowly; 1e-3 of the
  // data's depth range is zero for any practical purpose.
  EXPECT_LT(f.value("z0"), 0.1);
}

}  // namespace
}  // namespace hscell::fitting

namespace hscell::fitting {

namespace {

std::string everything_said(const FitOutcome& f) {
  if (!f.ok()) return f.failure;
  std::string s;
  for (const auto& w : f.result->warnings) s += w + "\n";
  return s;
}

}  // namespace

TEST(FailedFits, AStressStillRisingLinearlyIsSaidToShowNoSaturation) {
  // sigma_b of a small pile: still growing like sqrt(N), l runs off far beyond the data.
  FitData rising;
  rising.x_name = "N";
  rising.y_name = "sigma_b";
  for (double n : linspace(300.0, 3000.0, 10)) {
    rising.x.push_back(n);
    rising.y.push_back(0.15 * std::sqrt(n) * (1.0 + 0.01 * std::sin(n)));
  }
  const std::string said = everything_said(fit(janssen_sqrt(), rising));
  EXPECT_NE(said.find("no saturation in the data"), std::string::npos) << said;
  EXPECT_NE(said.find("sqrt(N)"), std::string::npos) << said;
  // Data that do saturate (l = 20 against sqrt(N) up to 200): fitted, and no such remark.
  FitData saturating = exact_data(janssen_sqrt(), linspace(500.0, 40000.0, 12), {8.0, 20.0});
  saturating.x_name = "N";
  FitOutcome f = fit(janssen_sqrt(), saturating);
  ASSERT_TRUE(f.ok()) << f.failure;
  EXPECT_NEAR(f.value("l"), 20.0, 1e-6);
  EXPECT_EQ(everything_said(f).find("no saturation"), std::string::npos) << everything_said(f);
}

}  // namespace hscell::fitting
