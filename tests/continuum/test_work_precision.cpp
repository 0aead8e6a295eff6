// Error follows tolerance: for rtol = 1e-3 ... 1e-12 the measured error against the closed
// form stays within a small factor of rtol, falls about one decade per decade, and the work
// (right-hand-side evaluations) grows steadily but far slower than 1/rtol.
#include <gtest/gtest.h>

#include <cmath>

#include "continuum/work_precision.hpp"

using namespace hscell::continuum;

namespace {

// Least-squares slope of log(y) against log(x).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += std::log(x[i]);
    my += std::log(y[i]);
  }
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxy / sxx;
}

}  // namespace

class WorkPrecision : public ::testing::TestWithParam<Method> {};

TEST_P(WorkPrecision, ErrorFollowsToleranceAndWorkGrowsModestly) {
  std::vector<double> rtol, err, work;
  long previous_work = 0;
  for (int e = 3; e <= 12; ++e) {
    WorkPrecisionRow r = measure_work_precision(GetParam(), std::pow(10.0, -e));
    rtol.push_back(r.rtol);
    err.push_back(r.max_relative_error);
    work.push_back(static_cast<double>(r.stats.total_rhs_evals()));
    EXPECT_LT(r.max_relative_error, 20.0 * r.rtol) << "rtol " << r.rtol;
    EXPECT_GT(r.max_relative_error, 1e-3 * r.rtol) << "rtol " << r.rtol << ": far tighter than asked";
    EXPECT_GE(r.stats.total_rhs_evals(), previous_work) << "rtol " << r.rtol;
    previous_work = r.stats.total_rhs_evals();
  }
  const double error_slope = loglog_slope(rtol, err);
  EXPECT_GT(error_slope, 0.8);
  EXPECT_LT(error_slope, 1.1);
  // A method of order q needs ~ rtol^(-1/q) steps: between order 2 and 12 over nine decades.
  const double growth = work.back() / work.front();
  EXPECT_GT(growth, 3.0);
  EXPECT_LT(growth, 1000.0);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, WorkPrecision, ::testing::Values(Method::bdf, Method::adams),
                         [](const auto& info) { return info.param == Method::bdf ? "BDF" : "Adams"; });
