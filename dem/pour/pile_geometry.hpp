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

struct LineFit {
  double intercept = 0, slope = 0, slope_err = 0;
  int n = 0;
};
// Ordinary least squares; slope_err from the residual variance (n > 2).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace hscell::dem
