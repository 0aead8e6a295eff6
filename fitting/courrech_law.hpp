#pragma once
// Courrech du Pont et al.'s law  (sin theta - sin theta_inf) / cos theta = g,
//   g = 1 - (w/B)(1 - exp(-B/w)),
// solved for theta in closed form instead of by a root finder: sin theta - g cos theta =
// sqrt(1 + g^2) sin(theta - atan g), so
//   theta = atan(g) + asin(sin theta_inf / sqrt(1 + g^2)).
// The left side is strictly increasing on [0, 90 deg] (derivative cos + g sin > 0), from -g <= 0
// to 1 >= sin theta_inf, so this is the law's only root there; being explicit, it is exact to
// rounding, smooth in the parameters and has an analytic Jacobian, and the fit stays in theta,
// the measured variable with the errors (the implicit form would weight residuals by a
// w-dependent factor and give errors in the wrong variable).
namespace hscell::fitting::courrech_law {

// g as a function of t = B / w: 1 - (1 - e^{-t}) / t, accurate for small t.
double g_of_t(double t);
// dg/dt = (1 - e^{-t}(1 + t)) / t^2, accurate for small t.
double dg_dt(double t);
// theta_w in degrees for w, theta_inf in degrees, B.
double theta_deg(double w, double theta_inf_deg, double B);
// d theta_w / d theta_inf and d theta_w / d B (degrees per degree, degrees per length).
void theta_gradient(double w, double theta_inf_deg, double B, double& d_theta_inf, double& d_B);

}  // namespace hscell::fitting::courrech_law
