// The Janssen family: saturation of a stress with depth (or with mass, or with sqrt(N)).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <limits>

#include "common/input_error.hpp"
#include "fitting/guess.hpp"
#include "fitting/models.hpp"

namespace hscell::fitting {
namespace {

// Decay lengths from 1/1000 to 1000 times the largest |x|, about 12 points per factor of 10:
// the true l lies in this range for any data that show a measurable saturation, and the next
// grid point is within 21% of it, well inside the basin of Gauss-Newton.
std::vector<double> length_grid(const FitData& d) {
  double s = x_scale(d);
  return log_grid(1e-3 * s, 1e3 * s, 73);
}

// Saturation in a depth variable x: y_sat (1 - e^{-x/l}). `depth` maps the data's x to it.
double saturation(double x, double y_sat, double l) { return -y_sat * std::expm1(-x / l); }

std::vector<double> guess_saturation(const FitData& d, double (*depth)(double)) {
  FitData in_depth = d;
  for (double& x : in_depth.x) x = depth(x);
  LinearFit best;
  double best_l = 0.0;
  for (double l : length_grid(in_depth)) {
    LinearFit f = fit_scale(in_depth, [l](double x) { return -std::expm1(-x / l); });
    if (f.ok && (!best.ok || f.chi2 < best.chi2)) {
      best = f;
      best_l = l;
    }
  }
  if (!best.ok) return {d.y.back(), x_scale(in_depth)};
  return {best.b, best_l};
}

double identity(double x) { return x; }
double square_root(double x) { return std::sqrt(x); }

// A decay length many times the deepest point means the data rise almost linearly: y_sat and
// l then only enter as their ratio, and neither is measured.
constexpr double kUnseenSaturation = 10.0;

std::string explain_saturation(const FitData& d, std::span<const double> p, double (*depth)(double),
                               const std::string& depth_name) {
  double deepest = 0.0;
  for (double x : d.x) deepest = std::max(deepest, depth(x));
  if (!(p[1] > kUnseenSaturation * deepest)) return {};
  std::ostringstream s;
  s << "no saturation in the data: the decay length l = " << p[1] << " is more than " << kUnseenSaturation
    << " times the largest " << depth_name << " (" << deepest << "): over the data the law is a straight line, so y_sat and l"
    << " are not determined separately; data at larger " << d.x_name << " are needed";
  return s.str();
}

// `in_depth` names the depth variable in terms of the data's x ("x", "sqrt(x)").
Model saturation_model(std::string name, std::string formula, double (*depth)(double), std::string in_depth) {
  Model m;
  m.name = std::move(name);
  m.formula = std::move(formula);
  m.parameters = {"y_sat", "l"};
  m.bounds = {Bound{}, Bound::positive()};
  m.value = [depth](double x, std::span<const double> p) { return saturation(depth(x), p[0], p[1]); };
  m.gradient = [depth](double x, std::span<const double> p, std::span<double> g) {
    double z = depth(x), e = std::exp(-z / p[1]);
    g[0] = -std::expm1(-z / p[1]);
    g[1] = -p[0] * e * z / (p[1] * p[1]);
  };
  m.initial_guess = [depth](const FitData& d) { return guess_saturation(d, depth); };
  m.explain = [depth, in_depth](const FitData& d, std::span<const double> p) {
    std::string name = in_depth;
    name.replace(name.find('x'), 1, d.x_name);
    return explain_saturation(d, p, depth, name);
  };
  return m;
}

}  // namespace

Model janssen() {
  Model m = saturation_model("janssen", "y = y_sat (1 - exp(-x / l))", identity, "x");
  m.check_domain = [](const FitData&) {};
  return m;
}

Model janssen_sqrt() {
  Model m = saturation_model("janssen-sqrt", "y = y_sat (1 - exp(-sqrt(x) / l))", square_root, "sqrt(x)");
  m.check_domain = [](const FitData& d) {
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d.x[i] < 0.0)
        throw InputError(d.x_name + " at point " + std::to_string(i + 1) + " is negative: janssen-sqrt takes sqrt(" +
                         d.x_name + ")");
  };
  return m;
}

Model hydrostatic() {
  Model m;
  m.name = "hydrostatic";
  m.formula = "y = y_sat x/(l+z0) for x <= z0, y_sat (1 - l/(l+z0) exp(-(x-z0)/l)) below";
  m.parameters = {"y_sat", "l", "z0"};
  m.bounds = {Bound{}, Bound::positive(), Bound::non_negative()};
  m.value = [](double x, std::span<const double> p) {
    double Y = p[0], l = p[1], z0 = p[2];
    if (x <= z0) return Y * x / (l + z0);
    return Y * (1.0 - l / (l + z0) * std::exp(-(x - z0) / l));
  };
  m.gradient = [](double x, std::span<const double> p, std::span<double> g) {
    double Y = p[0], l = p[1], z0 = p[2], L = l + z0;
    if (x <= z0) {
      g[0] = x / L;
      g[1] = -Y * x / (L * L);
      g[2] = -Y * x / (L * L);
      return;
    }
    double e = std::exp(-(x - z0) / l);
    g[0] = 1.0 - l / L * e;
    g[1] = -Y * e * (z0 / (L * L) + (x - z0) / (l * L));
    g[2] = -Y * e * z0 / (L * L);
  };
  m.initial_guess = [](const FitData& d) {
    // Grid over (l, z0) with y_sat linear; z0 starts above 0 because at the closed bound the
    // transformed parameter has zero slope and the solver could not move it.
    double s = x_scale(d);
    std::vector<double> best = {d.y.back(), s, 0.1 * s};
    double best_chi2 = std::numeric_limits<double>::infinity();
    for (double l : log_grid(1e-3 * s, 1e3 * s, 49))
      for (double frac : {0.01, 0.03, 0.06, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.65, 0.8}) {
        double z0 = frac * s;
        LinearFit f = fit_scale(d, [l, z0](double x) {
          return x <= z0 ? x / (l + z0) : 1.0 - l / (l + z0) * std::exp(-(x - z0) / l);
        });
        if (f.ok && f.chi2 < best_chi2) {
          best_chi2 = f.chi2;
          best = {f.b, l, z0};
        }
      }
    return best;
  };
  m.check_domain = [](const FitData&) {};
  return m;
}

}  // namespace hscell::fitting
