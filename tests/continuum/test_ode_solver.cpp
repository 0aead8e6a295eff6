// The CVODE wrapper on problems with known solutions: accuracy of dense output, events,
// statistics, restarts, and errors carried out of callbacks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "continuum/ode_solver.hpp"

using namespace hscell::continuum;

namespace {

void decay(double, std::span<const double> y, std::span<double> dy) { dy[0] = -y[0]; }

// y'' = -y as a first-order system: y = (cos t, -sin t) from (1, 0).
void oscillator(double, std::span<const double> y, std::span<double> dy) {
  dy[0] = y[1];
  dy[1] = -y[0];
}

}  // namespace

TEST(OdeSolver, DenseOutputMatchesExponentialForBothMethods) {
  for (Method m : {Method::bdf, Method::adams}) {
    SolverOptions opt;
    opt.method = m;
    opt.rtol = 1e-10;
    opt.atol = 1e-14;
    std::array<double, 1> y0{1.0};
    OdeSolver s(1, decay, 0.0, y0, opt);
    std::vector<double> t{0.0, 0.1, 0.5, 1.0, 2.0, 5.0};
    auto y = s.solve_at(t);
    ASSERT_EQ(y.size(), t.size());
    for (std::size_t k = 0; k < t.size(); ++k)
      EXPECT_NEAR(y[k][0], std::exp(-t[k]), 1e-8 * std::exp(-t[k])) << "t=" << t[k];
    SolverStats st = s.stats();
    EXPECT_GT(st.steps, 10);
    EXPECT_GE(st.rhs_evals, st.steps);
    EXPECT_GE(st.error_test_failures, 0);
    if (m == Method::adams) EXPECT_EQ(st.linear_solver_rhs_evals, 0);
    else EXPECT_GT(st.linear_solver_rhs_evals, 0);  // difference-quotient Jacobian
  }
}

TEST(OdeSolver, EventLocatesZeroCrossingOfCosine) {
  std::array<double, 2> y0{1.0, 0.0};
  OdeSolver s(2, oscillator, 0.0, y0, {});
  s.set_events(1, [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; });
  AdvanceResult r = s.advance(10.0);
  ASSERT_TRUE(r.event);
  EXPECT_NEAR(r.t, M_PI / 2, 1e-8);
  ASSERT_EQ(r.events_found.size(), 1u);
  EXPECT_EQ(r.events_found[0], -1);  // cos falls through zero at pi/2
  r = s.advance(10.0);
  ASSERT_TRUE(r.event);
  EXPECT_NEAR(r.t, 3 * M_PI / 2, 1e-8);
  EXPECT_EQ(r.events_found[0], +1);
  EXPECT_GT(s.stats().event_function_evals, 0);
}

TEST(OdeSolver, SolveAtStepsThroughEvents) {
  std::array<double, 2> y0{1.0, 0.0};
  OdeSolver s(2, oscillator, 0.0, y0, {});
  s.set_events(1, [](double, std::span<const double> y, std::span<double> g) { g[0] = y[0]; });
  std::vector<double> t{3.0, 7.0};
  auto y = s.solve_at(t);
  EXPECT_NEAR(y[0][0], std::cos(3.0), 1e-8);
  EXPECT_NEAR(y[1][0], std::cos(7.0), 1e-8);
}

TEST(OdeSolver, StopTimeIsNeverPassedAndReinitRestarts) {
  std::array<double, 1> y0{1.0};
  double max_t_seen = 0.0;
  auto rhs = [&max_t_seen](double t, std::span<const double> y, std::span<double> dy) {
    max_t_seen = std::max(max_t_seen, t);
    dy[0] = -y[0];
  };
  OdeSolver s(1, rhs, 0.0, y0, {});
  s.set_stop_time(1.0);
  s.advance(1.0);
  EXPECT_LE(max_t_seen, 1.0);
  EXPECT_NEAR(s.state()[0], std::exp(-1.0), 1e-9);
  std::array<double, 1> y1{2.0};
  s.reinit(1.0, y1);
  s.clear_stop_time();
  EXPECT_EQ(s.stats().steps, 0);
  s.advance(2.0);
  EXPECT_NEAR(s.state()[0], 2.0 * std::exp(-1.0), 1e-9);
}

TEST(OdeSolver, AnalyticJacobianGivesSameAnswerWithoutQuotientEvaluations) {
  std::array<double, 1> y0{1.0};
  OdeSolver s(1, decay, 0.0, y0, {});
  s.set_jacobian([](double, std::span<const double>, std::span<double> J) { J[0] = -1.0; });
  s.advance(3.0);
  EXPECT_NEAR(s.state()[0], std::exp(-3.0), 1e-9);
  EXPECT_EQ(s.stats().linear_solver_rhs_evals, 0);
  EXPECT_GT(s.stats().jacobian_evals, 0);
}

TEST(OdeSolver, ExceptionInRightHandSideReachesTheCaller) {
  std::array<double, 1> y0{1.0};
  auto rhs = [](double t, std::span<const double> y, std::span<double> dy) {
    if (t > 0.5) throw std::domain_error("model left its domain");
    dy[0] = -y[0];
  };
  OdeSolver s(1, rhs, 0.0, y0, {});
  EXPECT_THROW(s.advance(1.0), std::domain_error);
}

TEST(OdeSolver, TooMuchWorkIsASolverErrorWithCvodesMessage) {
  SolverOptions opt;
  opt.max_steps = 5;
  std::array<double, 2> y0{1.0, 0.0};
  OdeSolver s(2, oscillator, 0.0, y0, opt);
  try {
    s.advance(1000.0);
    FAIL() << "expected SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
  }
}

TEST(OdeSolver, BadOptionsAreRejected) {
  std::array<double, 1> y0{1.0};
  SolverOptions opt;
  opt.rtol = 0.0;
  EXPECT_THROW(OdeSolver(1, decay, 0.0, y0, opt), std::invalid_argument);
  opt = {};
  opt.atol_per_component = {1e-10, 1e-10};
  EXPECT_THROW(OdeSolver(1, decay, 0.0, y0, opt), std::invalid_argument);
  EXPECT_THROW(OdeSolver(2, decay, 0.0, y0, {}), std::invalid_argument);
  opt = {};
  opt.method = Method::adams;
  OdeSolver adams(1, decay, 0.0, y0, opt);
  EXPECT_THROW(adams.set_jacobian([](double, std::span<const double>, std::span<double>) {}),
               std::invalid_argument);
}
