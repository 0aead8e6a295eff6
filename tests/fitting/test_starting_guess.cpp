// The automatic starting guess: convergence to the truth over a wide range of true parameters,
// with no user guess.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fitting/fit.hpp"
#include "fitting/models.hpp"
#include "synthetic.hpp"

namespace hscell::fitting {
namespace {

using testing::exact_data;
using testing::linspace;

// Fits noise-free data for every truth and returns how many recovered it to 1e-8 relative.
int recovered(const Model& m, const std::vector<double>& x, const std::vector<std::vector<double>>& truths) {
  int ok = 0;
  for (const auto& t : truths) {
    FitOutcome f = fit(m, exact_data(m, x, t));
    bool good = f.ok();
    for (std::size_t j = 0; good && j < t.size(); ++j) good = std::abs(f.result->values[j] - t[j]) <= 1e-8 * std::abs(t[j]);
    if (good) {
      ++ok;
    } else {
      ADD_FAILURE() << m.name << " from its own guess missed truth (" << t[0] << ", " << t[1]
                    << (t.size() > 2 ? ", " + std::to_string(t[2]) : std::string()) << "): "
                    << (f.ok() ? "wrong minimum " + std::to_string(f.result->values[0]) + ", " + std::to_string(f.result->values[1]) + " " + f.solver.brief_report() : f.failure);
    }
  }
  std::printf("    %-12s %d / %zu truths recovered\n", m.name.c_str(), ok, truths.size());
  return ok;
}

TEST(StartingGuess, JanssenOverFourDecadesOfDecayLengthAndAnySaturation) {
  // l from 1/50 to 10 times the largest x: from saturated within the first points to barely
  // curved; y_sat of either sign and any magnitude.
  std::vector<std::vector<double>> truths;
  for (double l : {20.0, 50.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0})
    for (double ysat : {1e-3, 0.8, 250.0, 4e4, -3.0}) truths.push_back({ysat, l});
  std::vector<double> x = linspace(10.0, 1000.0, 30);
  recovered(janssen(), x, truths);
  recovered(janssen_sqrt(), linspace(50.0, 40000.0, 30), truths);
}

TEST(StartingGuess, HydrostaticOverLayerDepthsAndDecayLengths) {
  std::vector<std::vector<double>> truths;
  for (double z0 : {3.0, 10.0, 25.0})
    for (double l : {5.0, 20.0, 80.0})
      for (double ysat : {1.0, 60.0}) truths.push_back({ysat, l, z0});
  recovered(hydrostatic(), linspace(0.5, 100.0, 50), truths);
}

TEST(StartingGuess, ExponentialOverTheStudysRangeOfAngles) {
  std::vector<std::vector<double>> truths;
  for (double theta_inf : {12.0, 22.0, 35.0, 50.0})
    for (double alpha : {0.1, 0.5, 1.5})
      for (double delta : {1.0, 3.0, 8.0}) truths.push_back({theta_inf, alpha, delta});
  recovered(exponential(), linspace(2.0, 18.0, 9), truths);
}

TEST(StartingGuess, CourrechOverAnglesAndLengthsB) {
  std::vector<std::vector<double>> truths;
  for (double theta_inf : {8.0, 20.0, 30.0, 45.0, 65.0})
    for (double B : {0.5, 2.0, 6.0, 20.0, 60.0}) truths.push_back({theta_inf, B});
  recovered(courrech(), linspace(2.0, 18.0, 9), truths);
}

}  // namespace
}  // namespace hscell::fitting
