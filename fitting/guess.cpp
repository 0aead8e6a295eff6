#include "fitting/guess.hpp"

#include <cmath>
#include <stdexcept>

namespace hscell::fitting {

std::vector<double> log_grid(double lo, double hi, std::size_t n) {
  if (n < 2) throw std::invalid_argument("log_grid: need n >= 2");
  // Data of extreme magnitude (x ~ 1e-322: 1e-3 x underflows to 0) give no range to span: no
  // grid, and the caller's fallback guess stands.
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi)) return {};
  std::vector<double> g(n);
  double a = std::log(lo), b = std::log(hi);
  for (std::size_t i = 0; i < n; ++i) g[i] = std::exp(a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1));
  return g;
}

double x_scale(const FitData& data) {
  double s = 0.0;
  for (double v : data.x) s = std::max(s, std::abs(v));
  return s;
}

double chi2_of(const FitData& data, const std::function<double(double)>& y) {
  double c = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    double r = (y(data.x[i]) - data.y[i]) * data.weight(i);
    c += r * r;
  }
  return c;
}

LinearFit fit_scale(const FitData& data, const std::function<double(double)>& phi) {
  double spp = 0.0, spy = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    double w = data.weight(i) * data.weight(i), f = phi(data.x[i]);
    spp += w * f * f;
    spy += w * f * data.y[i];
  }
  LinearFit out;
  if (!(spp > 0.0) || !std::isfinite(spp)) return out;
  out.b = spy / spp;
  out.chi2 = chi2_of(data, [&](double x) { return out.b * phi(x); });
  out.ok = std::isfinite(out.chi2);
  return out;
}

LinearFit fit_affine(const FitData& data, const std::function<double(double)>& phi) {
  // Centred normal equations: better conditioned than the raw 2x2 system.
  double sw = 0.0, sf = 0.0, sy = 0.0;
  std::vector<double> f(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    double w = data.weight(i) * data.weight(i);
    f[i] = phi(data.x[i]);
    sw += w;
    sf += w * f[i];
    sy += w * data.y[i];
  }
  double fm = sf / sw, ym = sy / sw, sff = 0.0, sfy = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    double w = data.weight(i) * data.weight(i);
    sff += w * (f[i] - fm) * (f[i] - fm);
    sfy += w * (f[i] - fm) * (data.y[i] - ym);
  }
  LinearFit out;
  if (!(sff > 1e-300) || !std::isfinite(sff)) return out;
  out.b = sfy / sff;
  out.a = ym - out.b * fm;
  out.chi2 = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    double r = (out.a + out.b * f[i] - data.y[i]) * data.weight(i);
    out.chi2 += r * r;
  }
  out.ok = std::isfinite(out.chi2) && std::isfinite(out.a) && std::isfinite(out.b);
  return out;
}

}  // namespace hscell::fitting
