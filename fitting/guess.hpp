#pragma once
// Starting guesses by variable projection on a grid: for each trial value of the nonlinear
// parameter(s) the linear ones follow from weighted linear least squares, and the grid point
// with the smallest chi2 wins. No user guess is needed and no local minimum is preferred by
// where a guess happened to be put.
#include <functional>
#include <vector>

#include "fitting/fit_data.hpp"

namespace hscell::fitting {

// n values spaced evenly in log between lo and hi; none when there is no such range (lo not
// above 0, hi not above lo or not finite), so a guess over it keeps its fallback.
std::vector<double> log_grid(double lo, double hi, std::size_t n);

// max_i |x_i|: the scale a decay length in x is measured against.
double x_scale(const FitData& data);

struct LinearFit {
  double a = 0.0;  // constant term (0 for a pure scale fit)
  double b = 0.0;  // coefficient of phi
  double chi2 = 0.0;
  bool ok = false;
};

// y ~ b phi(x), weighted by 1/yerr^2.
LinearFit fit_scale(const FitData& data, const std::function<double(double)>& phi);
// y ~ a + b phi(x), weighted by 1/yerr^2.
LinearFit fit_affine(const FitData& data, const std::function<double(double)>& phi);

// chi2 of y(x) against the data, weighted by 1/yerr^2.
double chi2_of(const FitData& data, const std::function<double(double)>& y);

}  // namespace hscell::fitting
