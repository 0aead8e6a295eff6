#include "fitting/courrech_law.hpp"

#include <cmath>
#include <numbers>

namespace hscell::fitting::courrech_law {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Below this t the closed forms lose digits to cancellation (about log10(2/t) of them); the
// series, truncated after t^8, is then exact to rounding.
constexpr double kSeriesBelow = 0.1;

}  // namespace

double g_of_t(double t) {
  if (t < kSeriesBelow) {
    // sum_{k>=1} (-1)^{k+1} t^k / (k+1)!
    double term = 1.0, sum = 0.0, fact = 1.0;
    for (int k = 1; k <= 9; ++k) {
      term *= t;
      fact *= (k + 1);
      sum += ((k % 2) ? 1.0 : -1.0) * term / fact;
    }
    return sum;
  }
  return 1.0 + std::expm1(-t) / t;
}

double dg_dt(double t) {
  if (t < kSeriesBelow) {
    // sum_{k>=2} (-1)^k (k - 1) t^{k-2} / k!
    double pw = 1.0, sum = 0.0, fact = 1.0;
    for (int k = 2; k <= 11; ++k) {
      fact *= k;
      sum += ((k % 2) ? -1.0 : 1.0) * (k - 1) * pw / fact;
      pw *= t;
    }
    return sum;
  }
  return (-std::expm1(-t) - t * std::exp(-t)) / (t * t);
}

double theta_deg(double w, double theta_inf_deg, double B) {
  double g = g_of_t(B / w);
  double s = std::sin(theta_inf_deg * kDeg);
  return (std::atan(g) + std::asin(s / std::sqrt(1.0 + g * g))) / kDeg;
}

void theta_gradient(double w, double theta_inf_deg, double B, double& d_theta_inf, double& d_B) {
  double t = B / w;
  double g = g_of_t(t);
  double th = theta_inf_deg * kDeg;
  double s = std::sin(th), c = std::cos(th);
  double r2 = 1.0 + g * g;
  double root = std::sqrt(g * g + c * c);  // sqrt(1 + g^2 - sin^2)
  d_theta_inf = c / root;
  double dtheta_dg = 1.0 / r2 - s * g / (r2 * root);  // radians per unit g
  d_B = dtheta_dg * dg_dt(t) / w / kDeg;
}

}  // namespace hscell::fitting::courrech_law
