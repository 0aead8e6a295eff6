// The two competing laws for the angle of repose against the cell thickness, in degrees.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/input_error.hpp"
#include "fitting/courrech_law.hpp"
#include "fitting/guess.hpp"
#include "fitting/models.hpp"

namespace hscell::fitting {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check_angles(const FitData& d) {
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!(d.y[i] > 0.0 && d.y[i] < 90.0))
      throw InputError(d.y_name + " at point " + std::to_string(i + 1) + " is " + std::to_string(d.y[i]) +
                       ": angles of repose are fitted in degrees, in (0, 90)");
}

void check_widths(const FitData& d) {
  for (std::size_t i = 0; i < d.size(); ++i)
    // Thicknesses are a few to a few hundred diameters; far outside that the starting-guess
    // grid (which spans 1e-3 to 1e3 times the data's scale) leaves the doubles.
    if (!(d.x[i] >= 1e-100 && d.x[i] <= 1e100))
      throw InputError(d.x_name + " at point " + std::to_string(i + 1) + " is " + std::to_string(d.x[i]) +
                       ": cell thicknesses must be > 0 (and between 1e-100 and 1e100)");
}

}  // namespace

Model exponential() {
  Model m;
  m.name = "exponential";
  m.formula = "theta_w = theta_inf (1 + alpha exp(-w / Delta))   [degrees]";
  m.parameters = {"theta_inf", "alpha", "Delta"};
  m.bounds = {Bound::open(0.0, 90.0), Bound{}, Bound::positive()};
  m.value = [](double w, std::span<const double> p) { return p[0] * (1.0 + p[1] * std::exp(-w / p[2])); };
  m.gradient = [](double w, std::span<const double> p, std::span<double> g) {
    double e = std::exp(-w / p[2]);
    g[0] = 1.0 + p[1] * e;
    g[1] = p[0] * e;
    g[2] = p[0] * p[1] * e * w / (p[2] * p[2]);
  };
  m.initial_guess = [](const FitData& d) {
    // For each Delta the law is affine in exp(-w/Delta): theta_inf and theta_inf*alpha follow.
    double s = x_scale(d);
    std::vector<double> best = {std::clamp(d.y.back(), 1.0, 89.0), 0.0, s};
    double best_chi2 = std::numeric_limits<double>::infinity();
    for (double delta : log_grid(1e-2 * s, 1e2 * s, 81)) {
      LinearFit f = fit_affine(d, [delta](double w) { return std::exp(-w / delta); });
      if (!f.ok || !(f.a > 0.0 && f.a < 90.0)) continue;
      if (f.chi2 < best_chi2) {
        best_chi2 = f.chi2;
        best = {f.a, f.b / f.a, delta};
      }
    }
    return best;
  };
  m.check_domain = [](const FitData&) {};
  return m;
}

Model courrech() {
  Model m;
  m.name = "courrech";
  m.formula = "(sin theta_w - sin theta_inf) / cos theta_w = 1 - (w/B)(1 - exp(-B/w))   [degrees]";
  m.parameters = {"theta_inf", "B"};
  m.bounds = {Bound::open(0.0, 90.0), Bound::positive()};
  m.value = [](double w, std::span<const double> p) { return courrech_law::theta_deg(w, p[0], p[1]); };
  m.gradient = [](double w, std::span<const double> p, std::span<double> g) {
    courrech_law::theta_gradient(w, p[0], p[1], g[0], g[1]);
  };
  m.initial_guess = [](const FitData& d) {
    // For each B every point gives sin theta_inf = sin theta - g cos theta (the implicit law);
    // their weighted mean is the guess for theta_inf, and chi2 in theta picks B.
    double wmin = *std::min_element(d.x.begin(), d.x.end());
    double wmax = *std::max_element(d.x.begin(), d.x.end());
    std::vector<double> best = {std::clamp(d.y.back(), 1.0, 89.0), wmax};
    double best_chi2 = std::numeric_limits<double>::infinity();
    for (double B : log_grid(1e-2 * wmin, 1e3 * wmax, 101)) {
      double sw = 0.0, ss = 0.0;
      for (std::size_t i = 0; i < d.size(); ++i) {
        double g = courrech_law::g_of_t(B / d.x[i]), th = d.y[i] * kDeg;
        double w = d.weight(i) * d.weight(i);
        sw += w;
        ss += w * std::clamp(std::sin(th) - g * std::cos(th), -1.0, 1.0);
      }
      double theta_inf = std::asin(ss / sw) / kDeg;
      if (!(theta_inf > 0.0 && theta_inf < 90.0)) continue;
      double c = chi2_of(d, [&](double w) { return courrech_law::theta_deg(w, theta_inf, B); });
      if (c < best_chi2) {
        best_chi2 = c;
        best = {theta_inf, B};
      }
    }
    return best;
  };
  m.check_domain = [](const FitData& d) {
    check_widths(d);
    check_angles(d);
  };
  return m;
}

}  // namespace hscell::fitting
