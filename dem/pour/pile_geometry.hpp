#pragma once
// The shape of a pile from its grains: the free-surface profile h(x), the length L along the
// bottom, the height H at the spacer and the angle of repose theta.
//
// Definitions (also in the README):
//  - h(x): the cell is cut into columns of width `bin` (one diameter) along x from the spacer;
//    h of a column is the highest top (z + r) of a pile grain whose centre lies in it, 0 if none.
//  - L: the furthest reach along x (x + r) of a pile grain in the bottom layer (z < 1.5 r_max).
//  - H: the highest top of a pile grain within one diameter of the spacer (x - r < 1).
//  - theta: from a least-squares straight line through h(x) over the columns whose centres lie
//    between 0.2 L and 0.8 L (away from the rounded top and the foot), theta = atan(-slope);
//    its uncertainty is the slope's standard error carried through atan.
//  - H_fit, L_fit: the intercepts of a least-squares line through the straight part of h(x),
//    with the spacer (x = 0) and with the floor (h = 0): the triangle of area L H / 2 that the
//    study's sigma_v = 2 F_v / (L H) assumes (fit_surface_line below). A crater at the spacer,
//    a rounded top or a monolayer of grains rolled out beyond the foot move H and L, not these.
#include <limits>
#include <vector>

namespace hscell::dem {

struct SurfaceProfile {
  double bin = 1.0;
  std::vector<double> h;  // column k spans [k bin, (k+1) bin)
};

struct PileShape {
  double L = 0, H = 0;
  double theta_deg = 0, theta_err_deg = 0;
  double area = 0;  // integral of h(x) dx: the pile's cross-section in the x-z plane
  int fit_points = 0;
};

SurfaceProfile surface_profile(const std::vector<double>& x, const std::vector<double>& z, const std::vector<double>& r,
                               double bin = 1.0);
PileShape pile_shape(const std::vector<double>& x, const std::vector<double>& z, const std::vector<double>& r,
                     double bin = 1.0);

// The straight part of the surface as h = H_fit (1 - x / L_fit), over the columns whose centres
// lie in [x0, x1] = [0.2, 0.8] L_fit: a window that is its own answer. It starts from the bulk of
// the pile (the columns from the spacer on that are at least two diameters high, so that a
// rolled-out monolayer does not count) and moves with L_fit until the columns in it no longer
// change. NaN where no line falling away from the spacer fits (fewer than 3 columns).
struct SurfaceLine {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double H_fit = kNaN, L_fit = kNaN;
  double x0 = kNaN, x1 = kNaN;  // the fitting window
  int points = 0;
};
SurfaceLine fit_surface_line(const SurfaceProfile& p);

struct LineFit {
  double intercept = 0, slope = 0, slope_err = 0;
  int n = 0;
};
// Ordinary least squares; slope_err from the residual variance (n > 2).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace hscell::dem
