#pragma once
// Fitting a Model to FitData: the result carries values with honest standard errors, or no
// numbers at all when the solver did not converge to a minimum the data determine.
#include <optional>
#include <string>
#include <vector>

#include "fitting/fit_data.hpp"
#include "fitting/model.hpp"
#include "fitting/nlinear_solver.hpp"

namespace hscell::fitting {

struct FitOptions {
  SolverOptions solver;
  std::vector<double> start;  // empty: the model's guess from the data
};

struct FitResult {
  std::vector<double> values;
  std::vector<double> standard_errors;
  std::vector<double> covariance;  // p x p, row-major, in the parameters' order
  double chi2 = 0.0;               // sum of squared residuals, divided by yerr^2 when given
  std::size_t n = 0;
  std::size_t dof = 0;
  // Without y errors the covariance is (J^T J)^{-1} chi2/dof (the scatter estimates the
  // errors); with them it is (J^T J)^{-1} of the weighted Jacobian, unscaled.
  bool errors_scaled = false;
  // AIC = -2 ln L + 2K with the Gaussian likelihood at the fit, constants included:
  //   y errors given:  -2 ln L = chi2 + sum ln(2 pi yerr_i^2),      K = p;
  //   no y errors:     -2 ln L = n (ln(2 pi chi2 / n) + 1),          K = p + 1 (the variance).
  // Both theta(w) laws fitted to the same data are thus compared on the same footing.
  double aic = 0.0;
  std::optional<double> aicc;  // AIC + 2K(K+1)/(n-K-1), when n > K + 1
  std::vector<std::string> warnings;

  double correlation(std::size_t i, std::size_t j) const;
};

struct FitOutcome {
  std::string model;
  std::vector<std::string> parameters;
  std::vector<double> start;  // where the solver started (physical parameters)
  SolverSummary solver;
  std::optional<FitResult> result;  // only for a converged, identifiable fit
  std::string failure;              // why `result` is empty

  bool ok() const { return result.has_value(); }
  // The value of a named parameter; throws std::logic_error when the fit failed.
  double value(const std::string& parameter) const;
  double standard_error(const std::string& parameter) const;
};

// Throws InputError for bad data (fitting/fit_data.hpp, and the model's domain).
FitOutcome fit(const Model& model, const FitData& data, const FitOptions& options = {});

// The fitted curve at x with its standard error from the covariance (delta method).
struct Prediction {
  double y = 0.0;
  double standard_error = 0.0;
};
Prediction predict(const Model& model, const FitResult& result, double x);

}  // namespace hscell::fitting
