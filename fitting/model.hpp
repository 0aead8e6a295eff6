#pragma once
// A law to fit: a small value type holding its parameter names, y(x; p), the analytic gradient
// dy/dp, the bounds physics puts on the parameters, and a starting guess computed from the data.
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "fitting/fit_data.hpp"

namespace hscell::fitting {

// lower < p < upper; `closed_lower` allows p == lower (a layer depth may vanish, a decay length
// may not).
struct Bound {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool closed_lower = false;

  bool contains(double p) const;
  static Bound positive() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Bound non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Bound open(double lo, double hi) { return {lo, hi, false}; }
};

struct Model {
  std::string name;
  std::string formula;  // human-readable, for reports
  std::vector<std::string> parameters;
  std::vector<Bound> bounds;  // one per parameter
  std::function<double(double x, std::span<const double> p)> value;
  std::function<void(double x, std::span<const double> p, std::span<double> grad)> gradient;
  std::function<std::vector<double>(const FitData&)> initial_guess;
  // Model-specific domain check on the data (e.g. x >= 0 under a square root); throws InputError.
  std::function<void(const FitData&)> check_domain;
  // What the parameters say about the data, when they are where the data cannot pin them (e.g.
  // a saturation length far beyond the data: no saturation seen); empty when nothing is
  // wrong. Optional. Added to a failed fit's message and to a converged fit's warnings.
  std::function<std::string(const FitData&, std::span<const double> p)> explain;

  std::size_t size() const { return parameters.size(); }
  std::size_t index_of(const std::string& parameter) const;  // throws std::out_of_range
};

}  // namespace hscell::fitting
