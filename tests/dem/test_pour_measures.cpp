// The pour's measurements on hand-made inputs: stresses from wall forces, the surface profile
// and the angle of repose from grains laid on a known slope.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/pour/pile_geometry.hpp"
#include "dem/pour/pile_stresses.hpp"

using namespace hscell::dem;

TEST(PileStresses, DefinitionsOfTheStudy) {
  WallForces f;
  f.F_b = 120.0;
  f.F_v_front = 30.0;
  f.F_v_rear = 34.0;
  f.F_s = 18.0;
  PileStresses s = pile_stresses(f, 20.0, 8.0, 6.0);
  EXPECT_DOUBLE_EQ(s.sigma_b, 120.0 / (20.0 * 6.0));
  EXPECT_DOUBLE_EQ(s.sigma_s, 18.0 / (8.0 * 6.0));
  EXPECT_DOUBLE_EQ(s.sigma_v, 2.0 * 32.0 / (20.0 * 8.0));
  EXPECT_DOUBLE_EQ(s.kappa, s.sigma_v / s.sigma_b);
  EXPECT_TRUE(std::isnan(pile_stresses(f, 0.0, 8.0, 6.0).sigma_b));
}

// Grains stacked in columns on a straight slope z_top(x) = H0 - x tan(theta), in a layer
// that fills each column from the bottom: the profile, L, H and theta must come back.
TEST(PileGeometry, RecoversAKnownSlope) {
  for (double theta_deg : {15.0, 24.0, 33.0}) {
    const double t = std::tan(theta_deg * std::numbers::pi / 180.0);
    const double H0 = 12.0, L0 = H0 / t;
    std::vector<double> x, z, r;
    for (double xc = 0.5; xc < L0; xc += 1.0) {
      double top = H0 - xc * t;
      for (double zc = 0.5; zc + 0.5 <= top + 1e-9; zc += 1.0) {
        x.push_back(xc);
        z.push_back(zc);
        r.push_back(0.5);
      }
      // The top grain of each column sits exactly at the surface.
      if (top > 1.0) {
        x.push_back(xc);
        z.push_back(top - 0.5);
        r.push_back(0.5);
      }
    }
    PileShape s = pile_shape(x, z, r);
    EXPECT_NEAR(s.theta_deg, theta_deg, 0.05) << theta_deg;
    EXPECT_LT(s.theta_err_deg, 0.05);
    EXPECT_GT(s.fit_points, 5);
    EXPECT_NEAR(s.H, H0 - 0.5 * t, 1e-9);  // the first column's top, at x = 0.5
    // The last column with a bottom grain is the last whose surface is at least a diameter up.
    EXPECT_NEAR(s.L, std::floor((H0 - 1.0) / t - 0.5) + 1.0, 1e-9);
    // Area under the profile: the triangle, to the column discretisation.
    EXPECT_NEAR(s.area, 0.5 * H0 * L0, 0.08 * 0.5 * H0 * L0);
  }
}

TEST(PileGeometry, LineFitErrorsFollowTheScatter) {
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) {
    x.push_back(i);
    y.push_back(2.0 - 0.5 * i + (i % 2 ? 0.1 : -0.1));
  }
  LineFit f = fit_line(x, y);
  EXPECT_NEAR(f.slope, -0.5, 0.02);
  // Alternating +-0.1 residuals: s^2 = 0.1^2 n/(n-2) roughly, slope error s/sqrt(Sxx).
  double sxx = 82.5;
  EXPECT_NEAR(f.slope_err, std::sqrt(0.01 * 10 / 8.0 / sxx), 0.003);
}
