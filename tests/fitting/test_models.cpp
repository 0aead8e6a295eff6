// Each law on its own: values, analytic Jacobians, exact recovery from noise-free data.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/input_error.hpp"
#include "fitting/courrech_law.hpp"
#include "fitting/fit.hpp"
#include "fitting/models.hpp"
#include "synthetic.hpp"

namespace hscell::fitting {
namespace {

using testing::exact_data;
using testing::linspace;

struct Case {
  Model model;
  std::vector<double> x;
  std::vector<double> truth;
};

std::vector<Case> cases() {
  return {
      {janssen(), linspace(20.0, 2000.0, 25), {0.85, 420.0}},
      {janssen_sqrt(), linspace(100.0, 40000.0, 30), {11.5, 37.0}},
      {hydrostatic(), linspace(0.5, 120.0, 40), {9.0, 18.0, 6.5}},
      {exponential(), linspace(2.0, 18.0, 9), {21.0, 0.65, 3.8}},
      {courrech(), linspace(2.0, 18.0, 9), {22.5, 7.0}},
  };
}

TEST(Models, NoiseFreeDataRecoverParametersTo1e8Relative) {
  for (const Case& c : cases()) {
    FitOutcome f = fit(c.model, exact_data(c.model, c.x, c.truth));
    ASSERT_TRUE(f.ok()) << c.model.name << ": " << f.failure;
    for (std::size_t j = 0; j < c.truth.size(); ++j)
      EXPECT_NEAR(f.result->values[j], c.truth[j], 1e-8 * std::abs(c.truth[j]))
          << c.model.name << " " << c.model.parameters[j];
    EXPECT_LT(f.result->chi2, 1e-20 * c.x.size()) << c.model.name;
  }
}

TEST(Models, AnalyticJacobiansAgreeWithCentralDifferences) {
  for (const Case& c : cases()) {
    const std::size_t k = c.truth.size();
    // Several parameter points around the truth, and x over and beyond the data range.
    for (double shift : {0.7, 1.0, 1.3}) {
      std::vector<double> p = c.truth;
      for (std::size_t j = 0; j < k; ++j) p[j] *= (j % 2 ? 1.0 / shift : shift);
      for (double x : c.x) {
        std::vector<double> g(k);
        c.model.gradient(x, p, g);
        for (std::size_t j = 0; j < k; ++j) {
          double h = 1e-6 * std::max(std::abs(p[j]), 1e-3);
          std::vector<double> up = p, dn = p;
          up[j] += h;
          dn[j] -= h;
          double fd = (c.model.value(x, up) - c.model.value(x, dn)) / (2 * h);
          double scale = std::max({std::abs(fd), std::abs(g[j]), 1e-12 * std::abs(c.model.value(x, p)) / h});
          EXPECT_NEAR(g[j], fd, 2e-6 * scale) << c.model.name << " d/d" << c.model.parameters[j] << " at x=" << x;
        }
      }
    }
  }
}

TEST(Models, HydrostaticIsContinuousInValueAndSlopeAtZ0AndJanssenAtZeroDepth) {
  Model m = hydrostatic();
  std::vector<double> p = {9.0, 18.0, 6.5};
  double z0 = p[2], h = 1e-7;
  double below = m.value(z0 - h, p), at = m.value(z0, p), above = m.value(z0 + h, p);
  EXPECT_NEAR(below, at, 1e-6);
  EXPECT_NEAR(above, at, 1e-6);
  double slope_below = (at - below) / h, slope_above = (above - at) / h;
  EXPECT_NEAR(slope_below, p[0] / (p[1] + p[2]), 1e-6);
  EXPECT_NEAR(slope_above, p[0] / (p[1] + p[2]), 1e-5);
  // Deep below the layer it saturates at y_sat; with z0 = 0 it is Janssen's law.
  EXPECT_NEAR(m.value(1e4, p), p[0], 1e-12);
  std::vector<double> pj = {9.0, 18.0, 0.0};
  for (double x : {1.0, 10.0, 50.0}) EXPECT_NEAR(m.value(x, pj), janssen().value(x, std::vector<double>{9.0, 18.0}), 1e-13);
}

TEST(CourrechLaw, ClosedFormSatisfiesTheImplicitLaw) {
  constexpr double deg = std::numbers::pi / 180.0;
  for (double theta_inf : {5.0, 20.0, 35.0, 60.0, 85.0})
    for (double B : {0.5, 3.0, 10.0, 100.0})
      for (double w : {0.3, 2.0, 6.0, 18.0, 500.0}) {
        double th = courrech_law::theta_deg(w, theta_inf, B) * deg;
        double lhs = (std::sin(th) - std::sin(theta_inf * deg)) / std::cos(th);
        double rhs = 1.0 - (w / B) * (1.0 - std::exp(-B / w));
        EXPECT_NEAR(lhs, rhs, 1e-12) << theta_inf << " " << B << " " << w;
        EXPECT_GT(th, theta_inf * deg - 1e-15);  // walls only steepen the pile
        EXPECT_LT(th, std::numbers::pi / 2);
      }
}

TEST(CourrechLaw, LimitsOfWideAndNarrowCells) {
  // w >> B: no wall effect; w << B: g -> 1, sin(theta) - cos(theta) = sin(theta_inf).
  EXPECT_NEAR(courrech_law::theta_deg(1e7, 25.0, 1.0), 25.0, 1e-5);
  double narrow = courrech_law::theta_deg(1e-6, 25.0, 10.0);
  EXPECT_NEAR(narrow, 45.0 + std::asin(std::sin(25.0 * std::numbers::pi / 180) / std::sqrt(2.0)) * 180 / std::numbers::pi, 1e-3);
}

TEST(CourrechLaw, SeriesAndClosedFormsAgreeWhereTheyMeet) {
  for (double t : {0.0999999, 0.1, 0.1000001, 0.05, 0.2}) {
    double direct_g = 1.0 + std::expm1(-t) / t;
    double direct_dg = (-std::expm1(-t) - t * std::exp(-t)) / (t * t);
    EXPECT_NEAR(courrech_law::g_of_t(t), direct_g, 1e-13 * direct_g) << t;
    EXPECT_NEAR(courrech_law::dg_dt(t), direct_dg, 1e-12 * direct_dg) << t;
  }
  // Small t, where the closed forms cancel: the series' leading terms.
  EXPECT_NEAR(courrech_law::g_of_t(1e-6), 0.5e-6 - 1e-12 / 6 + 1e-18 / 24, 1e-21);
  EXPECT_NEAR(courrech_law::dg_dt(1e-6), 0.5 - 1e-6 / 3 + 1e-12 / 8, 1e-15);
}

TEST(Models, RegistryKnowsEveryModelAndNamesUnknownOnes) {
  for (const auto& name : model_names()) EXPECT_EQ(model_by_name(name).name, name);
  try {
    model_by_name("courech");
    FAIL() << "no error for an unknown model";
  } catch (const InputError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("'courech'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'courrech'"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace hscell::fitting
