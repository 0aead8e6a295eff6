#include "dem/pour/pile_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hscell::dem {

SurfaceProfile surface_profile(const std::vector<double>& x, const std::vector<double>& z, const std::vector<double>& r,
                               double bin) {
  SurfaceProfile p;
  p.bin = bin;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < 0) continue;
    auto k = static_cast<std::size_t>(x[i] / bin);
    if (k >= p.h.size()) p.h.resize(k + 1, 0.0);
    p.h[k] = std::max(p.h[k], z[i] + r[i]);
  }
  return p;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.n = static_cast<int>(x.size());
  if (f.n < 2) return f;
  double mx = 0, my = 0;
  for (int i = 0; i < f.n; ++i) mx += x[i], my += y[i];
  mx /= f.n;
  my /= f.n;
  double sxx = 0, sxy = 0;
  for (int i = 0; i < f.n; ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  if (sxx <= 0) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  if (f.n > 2) {
    double ss = 0;
    for (int i = 0; i < f.n; ++i) {
      double e = y[i] - f.intercept - f.slope * x[i];
      ss += e * e;
    }
    f.slope_err = std::sqrt(ss / (f.n - 2) / sxx);
  }
  return f;
}

SurfaceLine fit_surface_line(const SurfaceProfile& p) {
  constexpr double kBulkHeight = 2.0;  // diameters: thicker than a monolayer
  constexpr double kLo = 0.2, kHi = 0.8;
  constexpr int kMaxMoves = 50;
  SurfaceLine out;
  std::size_t bulk = 0;
  while (bulk < p.h.size() && p.h[bulk] >= kBulkHeight) ++bulk;
  double length = static_cast<double>(bulk) * p.bin;
  std::vector<std::size_t> window, last;
  for (int move = 0; move < kMaxMoves && length > 0; ++move) {
    window.clear();
    for (std::size_t k = 0; k < p.h.size(); ++k) {
      const double xc = (static_cast<double>(k) + 0.5) * p.bin;
      if (xc >= kLo * length && xc <= kHi * length && p.h[k] > 0) window.push_back(k);
    }
    if (window == last) break;
    std::vector<double> xs, hs;
    for (std::size_t k : window) xs.push_back((static_cast<double>(k) + 0.5) * p.bin), hs.push_back(p.h[k]);
    const LineFit f = fit_line(xs, hs);
    if (f.n < 3 || !(f.slope < 0) || !(f.intercept > 0)) return SurfaceLine{};
    out.H_fit = f.intercept;
    out.L_fit = -f.intercept / f.slope;
    out.x0 = kLo * length;
    out.x1 = kHi * length;
    out.points = f.n;
    last = window;
    length = out.L_fit;
  }
  return out;
}

PileShape pile_shape(const std::vector<double>& x, const std::vector<double>& z, const std::vector<double>& r,
                     double bin) {
  PileShape s;
  if (x.empty()) return s;
  const double rmax = *std::max_element(r.begin(), r.end());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (z[i] < 1.5 * rmax) s.L = std::max(s.L, x[i] + r[i]);
    if (x[i] - r[i] < 1.0) s.H = std::max(s.H, z[i] + r[i]);
  }
  SurfaceProfile p = surface_profile(x, z, r, bin);
  for (double h : p.h) s.area += h * bin;
  std::vector<double> xs, hs;
  for (std::size_t k = 0; k < p.h.size(); ++k) {
    double xc = (k + 0.5) * bin;
    if (xc >= 0.2 * s.L && xc <= 0.8 * s.L && p.h[k] > 0) {
      xs.push_back(xc);
      hs.push_back(p.h[k]);
    }
  }
  LineFit f = fit_line(xs, hs);
  s.fit_points = f.n;
  if (f.n >= 3) {
    const double deg = 180.0 / std::numbers::pi;
    s.theta_deg = std::atan(-f.slope) * deg;
    s.theta_err_deg = f.slope_err / (1.0 + f.slope * f.slope) * deg;
  }
  return s;
}

}  // namespace hscell::dem
