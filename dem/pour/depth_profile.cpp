#include "dem/pour/depth_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/pour/pile_geometry.hpp"

namespace hscell::dem {
namespace {

// Beyond this many standard deviations the kernel is below 1e-7 of its peak: not summed.
constexpr double kReach = 6.0;

double gaussian(double u, double width) {
  return std::exp(-0.5 * u * u / (width * width)) / (std::sqrt(2.0 * std::numbers::pi) * width);
}

double normal_cdf(double u) { return 0.5 * std::erfc(-u / std::numbers::sqrt2); }

}  // namespace

double gaussian_along_segment(double h, double a, double b, double width) {
  const double d = b - a;
  // A nearly horizontal branch: the difference of CDFs would cancel; the midpoint rule is exact
  // to O(d^2).
  if (std::abs(d) < 1e-6 * width) return gaussian(h - 0.5 * (a + b), width);
  return (normal_cdf((h - a) / width) - normal_cdf((h - b) / width)) / d;
}

DepthProfile depth_profile(const World& world, const DepthProfileSpec& spec) {
  const Particles& p = world.particles();
  const auto in_slab = [&](double x) { return x >= spec.x0 && x <= spec.x1; };
  DepthProfile out;
  {
    std::vector<double> x, z, r;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.fixed[i]) x.push_back(p.x[i].x), z.push_back(p.x[i].z - spec.floor), r.push_back(p.radius[i]);
    const SurfaceProfile sp = surface_profile(x, z, r, 1.0);
    double sum = 0.0;
    int columns = 0;
    for (std::size_t k = 0; k < sp.h.size(); ++k)
      if (in_slab((static_cast<double>(k) + 0.5) * sp.bin)) sum += sp.h[k], ++columns;
    out.surface = columns ? sum / columns : 0.0;
  }
  const std::size_t n = out.surface > 0.0 ? static_cast<std::size_t>(std::floor(out.surface / spec.spacing)) + 1 : 0;
  for (std::size_t g = 0; g < n; ++g) {
    out.height.push_back(static_cast<double>(g) * spec.spacing);
    out.depth.push_back(out.surface - out.height.back());
  }
  out.sigma_zz.assign(n, 0.0);
  out.sigma_zz_kinetic.assign(n, 0.0);
  if (n == 0) return out;
  const double area = (spec.x1 - spec.x0) * spec.thickness;
  // The output heights a contribution reaches.
  auto reach = [&](double lo, double hi) {
    const double last = static_cast<double>(n);
    const double a = std::clamp(std::ceil((lo - kReach * spec.width) / spec.spacing), 0.0, last);
    const double b = std::clamp(std::floor((hi + kReach * spec.width) / spec.spacing) + 1.0, a, last);
    return std::pair<std::size_t, std::size_t>(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
  };
  const NeighborList& nl = world.neighbors();
  const auto& force = world.pair_forces().force;
  for (std::size_t k = 0; k < nl.pairs() && k < force.size(); ++k) {
    if (!nl.touching()[k]) continue;
    const std::uint32_t i = nl.owner()[k], j = nl.partner()[k];
    if (!in_slab(0.5 * (p.x[i].x + p.x[j].x))) continue;
    const double zi = p.x[i].z - spec.floor, zj = p.x[j].z - spec.floor;
    const double c = force[k].z * (zi - zj) / area;
    if (!std::isfinite(c) || !std::isfinite(zi) || !std::isfinite(zj)) continue;  // no index from a NaN
    const auto [g0, g1] = reach(std::min(zi, zj), std::max(zi, zj));
    for (std::size_t g = g0; g < g1; ++g) out.sigma_zz[g] += c * gaussian_along_segment(out.height[g], zj, zi, spec.width);
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i] || !in_slab(p.x[i].x)) continue;
    const double zi = p.x[i].z - spec.floor;
    const double c = p.mass[i] * p.v[i].z * p.v[i].z / area;
    if (!std::isfinite(c) || !std::isfinite(zi)) continue;
    const auto [g0, g1] = reach(zi, zi);
    for (std::size_t g = g0; g < g1; ++g) out.sigma_zz_kinetic[g] += c * gaussian(out.height[g] - zi, spec.width);
  }
  for (std::size_t g = 0; g < n; ++g) out.sigma_zz[g] += out.sigma_zz_kinetic[g];
  return out;
}

}  // namespace hscell::dem
