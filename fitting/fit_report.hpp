#pragma once
// What `hscell fit` shows and writes: a readable table, the JSON of the contract (fitting/README.md),
// and the fitted curve as a CSV table for plotting.
#include <nlohmann/json.hpp>
#include <string>

#include "common/csv_table.hpp"
#include "fitting/fit.hpp"

namespace hscell::fitting {

// JSON keys: model, formula, x, y, yerr, n, param_names, params (name -> value), stderr
// (name -> one standard error), covariance (rows in param_names order), chi2, dof,
// reduced_chi2, errors_scaled, aic, aicc, converged, iterations, stop_reason, start, warnings,
// failure. When the fit failed: converged is false and params, stderr, covariance, chi2, aic
// and aicc are null - no numbers dressed as results.
nlohmann::ordered_json to_json(const FitOutcome& outcome, const Model& model, const FitData& data);

// A few lines for a terminal: the law, a parameter table, the fit statistics.
std::string format_report(const FitOutcome& outcome, const Model& model, const FitData& data,
                          const std::string& source);

// The fitted curve at `points` evenly spaced x over the data's range: columns <x>, <y> and
// <y>_stderr (the curve's standard error from the covariance).
CsvTable curve_table(const Model& model, const FitResult& result, const FitData& data, std::size_t points);

}  // namespace hscell::fitting
