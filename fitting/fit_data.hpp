#pragma once
// The points a law is fitted to: x, y and, when known, one standard error per y.
#include <string>
#include <vector>

namespace hscell::fitting {

struct FitData {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> yerr;  // empty: errors unknown, estimated from the scatter
  std::string x_name = "x";
  std::string y_name = "y";
  std::string yerr_name;  // the error column's name, for reports

  std::size_t size() const { return x.size(); }
  bool has_errors() const { return !yerr.empty(); }
  // 1 / yerr_i, or 1 when errors are unknown.
  double weight(std::size_t i) const { return yerr.empty() ? 1.0 : 1.0 / yerr[i]; }
};

// Throws InputError for data no fit of `parameters` parameters can honestly use: sizes that
// disagree, fewer points than parameters (or no spare point to estimate the scatter when yerr is
// unknown), NaN or infinite values, errors <= 0, all x equal. Messages name the row (1-based).
void validate(const FitData& data, std::size_t parameters);

}  // namespace hscell::fitting
