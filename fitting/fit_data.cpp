#include "fitting/fit_data.hpp"

#include <cmath>
#include <sstream>

#include "common/input_error.hpp"

namespace hscell::fitting {
namespace {

// Least squares squares the data, their errors' inverses and sums of both: beyond this
// magnitude those overflow, which no physical column in any sensible unit comes near.
constexpr double kMaxMagnitude = 1e100;

std::string shown(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_finite(const std::vector<double>& v, const std::string& name) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw InputError(name + " at point " + std::to_string(i + 1) + " is " + (std::isnan(v[i]) ? "NaN" : "infinite"));
    if (std::abs(v[i]) > kMaxMagnitude)
      throw InputError(name + " at point " + std::to_string(i + 1) + " is " + shown(v[i]) +
                       ": beyond 1e100 in magnitude, where the fit's squares overflow; rescale the column");
  }
}

}  // namespace

void validate(const FitData& d, std::size_t parameters) {
  const std::size_t n = d.x.size();
  if (d.y.size() != n) throw InputError("x has " + std::to_string(n) + " values but y has " + std::to_string(d.y.size()));
  if (!d.yerr.empty() && d.yerr.size() != n)
    throw InputError("x has " + std::to_string(n) + " values but yerr has " + std::to_string(d.yerr.size()));
  if (n < parameters)
    throw InputError(std::to_string(n) + " points for " + std::to_string(parameters) +
                     " parameters: need at least as many points as parameters");
  if (n == parameters && d.yerr.empty())
    throw InputError(std::to_string(n) + " points for " + std::to_string(parameters) +
                     " parameters leave no degree of freedom to estimate the scatter; give y errors or more points");
  check_finite(d.x, d.x_name);
  check_finite(d.y, d.y_name);
  check_finite(d.yerr, d.y_name + " error");
  for (std::size_t i = 0; i < d.yerr.size(); ++i)
    if (!(d.yerr[i] > 0.0))
      throw InputError(d.y_name + " error at point " + std::to_string(i + 1) + " is " + std::to_string(d.yerr[i]) +
                       ": errors must be > 0");
    else if (d.yerr[i] < 1.0 / kMaxMagnitude)
      throw InputError(d.y_name + " error at point " + std::to_string(i + 1) + " is " + shown(d.yerr[i]) +
                       ": below 1e-100, where the weight 1/error^2 overflows; rescale the column");
  bool all_equal = true;
  for (std::size_t i = 1; i < n; ++i)
    if (d.x[i] != d.x[0]) all_equal = false;
  if (all_equal) throw InputError("all " + std::to_string(n) + " values of " + d.x_name + " are equal: nothing to fit a law of " + d.x_name + " to");
}

}  // namespace hscell::fitting
