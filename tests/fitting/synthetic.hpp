#pragma once
// Synthetic data from a model with known parameters, optionally with Gaussian noise.
#include <random>
#include <vector>

#include "fitting/fit_data.hpp"
#include "fitting/model.hpp"

namespace hscell::fitting::testing {

inline std::vector<double> linspace(double a, double b, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
  return v;
}

inline FitData exact_data(const Model& m, const std::vector<double>& x, const std::vector<double>& p) {
  FitData d;
  d.x = x;
  for (double xi : x) d.y.push_back(m.value(xi, p));
  return d;
}

// y_i + N(0, sigma_i), with yerr = sigma when `give_errors`.
inline FitData noisy_data(const Model& m, const std::vector<double>& x, const std::vector<double>& p,
                          const std::vector<double>& sigma, bool give_errors, std::mt19937_64& rng) {
  FitData d = exact_data(m, x, p);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t i = 0; i < x.size(); ++i) d.y[i] += sigma[i] * normal(rng);
  if (give_errors) d.yerr = sigma;
  return d;
}

}  // namespace hscell::fitting::testing
