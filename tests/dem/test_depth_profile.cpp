// The coarse-grained sigma_zz(depth) against what it must be: the kernel's line integral
// against brute-force quadrature, a settled column of grains (each contact carries the weight
// above it, so sigma_zz between two centres is that weight over the slab's area), and the
// virial identity (the profile integrated over height is sum f_z dz / area, whatever the
// kernel's width).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/pour/depth_profile.hpp"
#include "dem/world.hpp"

using namespace hscell::dem;

namespace {

World settled_column(int n) {
  WorldConfig cfg;
  cfg.dt = 0.002;
  Wall floor;
  floor.name = "floor";
  floor.point = {0, 0, 0};
  floor.normal = {0, 0, 1};
  floor.params = cfg.pair;
  World w(cfg, {floor});
  for (int i = 0; i < n; ++i) w.add_particle({{0.5, 0.5, 0.5 + i}, {}, {}, 1.0, 1.0});
  for (int s = 0; s < 20000; ++s) w.step();
  return w;
}

DepthProfileSpec slab(double x0, double x1, double thickness, double width, double spacing) {
  DepthProfileSpec spec;
  spec.x0 = x0;
  spec.x1 = x1;
  spec.thickness = thickness;
  spec.width = width;
  spec.spacing = spacing;
  return spec;
}

}  // namespace

TEST(DepthProfile, KernelAlongASegmentMatchesQuadrature) {
  for (double width : {0.05, 0.3, 1.0})
    for (auto [a, b] : {std::pair{0.2, 1.1}, std::pair{3.0, 2.4}, std::pair{1.0, 1.0 + 1e-9}})
      for (double h : {-0.5, 0.7, 1.0, 2.0, 2.9}) {
        const int m = 200000;
        double sum = 0.0;
        for (int k = 0; k < m; ++k) {
          const double s = (k + 0.5) / m, u = h - (a + s * (b - a));
          sum += std::exp(-0.5 * u * u / (width * width)) / (std::sqrt(2.0 * M_PI) * width);
        }
        EXPECT_NEAR(gaussian_along_segment(h, a, b, width), sum / m, 1e-8 + 1e-7 * sum / m)
            << "width " << width << " a " << a << " b " << b << " h " << h;
      }
}

TEST(DepthProfile, AColumnCarriesTheWeightAboveEachContact) {
  const int n = 8;
  World w = settled_column(n);
  ASSERT_LT(w.kinetic_energy(), 1e-12);
  const DepthProfileSpec spec = slab(0.0, 1.0, 1.0, 0.02, 0.01);
  const DepthProfile prof = depth_profile(w, spec);
  const Particles& p = w.particles();
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.x[i].z + p.radius[i]);
  EXPECT_NEAR(prof.surface, top, 1e-12);
  // Midway between the centres of grains k and k+1 the stress is the weight of n - 1 - k grains
  // (m = g = 1) over an area of 1, up to the kernel's tails (none at 25 widths from the ends).
  for (int k = 0; k + 1 < n; ++k) {
    const double mid = 0.5 + k + 0.5;  // the centres sit ~1e-3 lower, overlaps included
    const auto g = static_cast<std::size_t>(std::lround(mid / spec.spacing));
    EXPECT_NEAR(prof.sigma_zz[g], n - 1 - k, 1e-6 * n) << "contact " << k << " at height " << prof.height[g];
    EXPECT_NEAR(prof.depth[g], prof.surface - prof.height[g], 1e-12);
  }
  // The kinetic part of a column at rest is nothing.
  for (double s : prof.sigma_zz_kinetic) EXPECT_LT(s, 1e-12);
}

TEST(DepthProfile, IntegratedOverHeightItIsTheContactVirial) {
  World w = settled_column(6);
  double virial = 0.0;
  const NeighborList& nl = w.neighbors();
  for (std::size_t k = 0; k < nl.pairs(); ++k)
    if (nl.touching()[k])
      virial += w.pair_forces().force[k].z * (w.particles().x[nl.owner()[k]].z - w.particles().x[nl.partner()[k]].z);
  ASSERT_GT(virial, 14.0);  // 5 + 4 + 3 + 2 + 1 times a centre distance just under 1
  // (Narrow kernels: the output heights stop at the surface, half a diameter above the top contact.)
  for (double width : {0.03, 0.08}) {
    const DepthProfileSpec spec = slab(0.0, 2.0, 1.5, width, 0.005);
    const DepthProfile prof = depth_profile(w, spec);
    double integral = 0.0;
    for (double s : prof.sigma_zz) integral += s * spec.spacing;
    EXPECT_NEAR(integral * (spec.x1 - spec.x0) * spec.thickness, virial, 1e-4 * virial) << "width " << width;
  }
  // A slab that holds no grain has no surface and no profile.
  const DepthProfile away = depth_profile(w, slab(3.0, 5.0, 6.0, 1.0, 0.25));
  EXPECT_EQ(away.surface, 0.0);
  EXPECT_TRUE(away.sigma_zz.empty());
}

TEST(DepthProfile, AMovingGrainAddsItsMomentumFlux) {
  // One grain, no contact, falling at v_z = -2: its m v_z^2, spread by the kernel, over the
  // slab's area; integrated over height, exactly m v_z^2 / area, and all of it kinetic.
  WorldConfig cfg;
  World w(cfg, {});
  w.add_particle({{0.5, 0.5, 5.0}, {0.0, 0.0, -2.0}, {}, 1.0, 3.0});
  w.setup();
  const DepthProfileSpec spec = slab(0.0, 2.0, 1.0, 0.1, 0.01);
  const DepthProfile prof = depth_profile(w, spec);
  double integral = 0.0;
  for (std::size_t g = 0; g < prof.sigma_zz.size(); ++g) {
    integral += prof.sigma_zz[g] * spec.spacing;
    EXPECT_EQ(prof.sigma_zz[g], prof.sigma_zz_kinetic[g]);
  }
  EXPECT_NEAR(integral, 3.0 * 4.0 / 2.0, 1e-5);  // (a Riemann sum of the kernel, 0.1 of a width apart)
}
