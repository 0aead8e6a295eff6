// The pour's measurements on hand-made inputs: stresses from wall forces, the surface profile
// and the angle of repose from grains laid on a known slope.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/pour/pile_geometry.hpp"
#include "dem/pour/pile_stresses.hpp"
#include "dem/pour/flat_plate_rollers.hpp"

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

namespace {

// The profile of a triangle h = H0 (1 - x / L0) sampled at the column centres, as surface_profile
// gives it when each column's top grain sits on the line.
SurfaceProfile triangle_profile(double H0, double L0) {
  SurfaceProfile p;
  for (double xc = 0.5; xc < L0; xc += 1.0) p.h.push_back(H0 * (1.0 - xc / L0));
  return p;
}

}  // namespace

TEST(SurfaceLine, ATriangleGivesItsOwnIntercepts) {
  for (double L0 : {12.5, 40.0, 151.3}) {
    const double H0 = 0.45 * L0;
    SurfaceLine s = fit_surface_line(triangle_profile(H0, L0));
    EXPECT_NEAR(s.H_fit, H0, 1e-9 * H0) << L0;
    EXPECT_NEAR(s.L_fit, L0, 1e-9 * L0) << L0;
    // The window is its own answer: the middle 60% of the fitted length.
    EXPECT_NEAR(s.x0, 0.2 * L0, 1e-9 * L0);
    EXPECT_NEAR(s.x1, 0.8 * L0, 1e-9 * L0);
    EXPECT_GE(s.points, static_cast<int>(0.6 * L0) - 1);
  }
}

// Grains landing at the spacer dig a crater there: the height at the spacer (H) falls by a
// quarter, the fitted intercept does not move.
TEST(SurfaceLine, ACraterAtTheSpacerDoesNotMoveIt) {
  const double H0 = 30.0, L0 = 70.0;
  SurfaceProfile p = triangle_profile(H0, L0);
  for (std::size_t k = 0; k < 8; ++k) p.h[k] -= 0.25 * H0 * (1.0 - static_cast<double>(k) / 8.0);
  SurfaceLine s = fit_surface_line(p);
  EXPECT_NEAR(s.H_fit, H0, 1e-9 * H0);
  EXPECT_NEAR(s.L_fit, L0, 1e-9 * L0);
}

// A rounded top (a parabola tangent to the slope over the first 15% of the length) and a foot
// that ends in a monolayer of rolled-out grains (one diameter high, as far again as the pile).
TEST(SurfaceLine, ARoundedTopAndARolledOutFootDoNotMoveIt) {
  const double H0 = 30.0, L0 = 70.0, a = 0.15 * L0, slope = H0 / L0;
  SurfaceProfile p = triangle_profile(H0, L0);
  for (std::size_t k = 0; k < p.h.size(); ++k) {
    const double x = static_cast<double>(k) + 0.5;
    if (x < a) p.h[k] = H0 - slope * a / 2.0 - slope * x * x / (2.0 * a);
  }
  for (double x = std::ceil(L0) + 0.5; x < 2.0 * L0; x += 1.0) p.h.push_back(1.0);
  SurfaceLine s = fit_surface_line(p);
  EXPECT_NEAR(s.H_fit, H0, 1e-9 * H0);
  EXPECT_NEAR(s.L_fit, L0, 1e-9 * L0);
  // The window that starts from the whole profile, monolayer included, would not: the line
  // through [0.2, 0.8] of the furthest grain is flatter.
  std::vector<double> xs, hs;
  for (std::size_t k = 0; k < p.h.size(); ++k) {
    const double x = static_cast<double>(k) + 0.5;
    if (x >= 0.2 * 2.0 * L0 && x <= 0.8 * 2.0 * L0) xs.push_back(x), hs.push_back(p.h[k]);
  }
  EXPECT_GT(-fit_line(xs, hs).intercept / fit_line(xs, hs).slope, 1.3 * L0);
}

TEST(SurfaceLine, NoLineOnAFlatLayerOrNothing) {
  SurfaceProfile flat;
  flat.h.assign(30, 1.0);
  EXPECT_TRUE(std::isnan(fit_surface_line(flat).H_fit));
  EXPECT_TRUE(std::isnan(fit_surface_line(SurfaceProfile{}).L_fit));
  // and the stresses on it are NaN, not numbers
  WallForces f;
  f.F_b = 10.0;
  EXPECT_TRUE(std::isnan(pile_stresses(f, fit_surface_line(flat).L_fit, fit_surface_line(flat).H_fit, 6.0).kappa));
}

// Grains on a slope with a crater at the spacer: kappa (from H, the top at the spacer) rises by
// the crater's share, kappa_fit (from the fitted intercept) is the triangle's.
TEST(SurfaceLine, KappaFitIsTheTrianglesWhereKappaIsBiased) {
  const double H0 = 20.0, L0 = 44.0, t = H0 / L0;
  std::vector<double> x, z, r;
  for (double xc = 0.5; xc < L0; xc += 1.0) {
    double top = H0 - xc * t;
    if (xc < 4.0) top -= 3.0;  // the crater
    for (double zc = 0.5; zc + 0.5 <= top + 1e-9; zc += 1.0) x.push_back(xc), z.push_back(zc), r.push_back(0.5);
    if (top > 1.0) x.push_back(xc), z.push_back(top - 0.5), r.push_back(0.5);
  }
  PileShape shape = pile_shape(x, z, r);
  SurfaceLine line = fit_surface_line(surface_profile(x, z, r));
  WallForces f;
  f.F_b = 500.0, f.F_v_front = f.F_v_rear = 60.0, f.F_s = 40.0;
  const double w = 6.0;
  PileStresses biased = pile_stresses(f, shape.L, shape.H, w);
  PileStresses fitted = pile_stresses(f, line.L_fit, line.H_fit, w);
  EXPECT_NEAR(line.H_fit, H0, 1e-9);
  EXPECT_NEAR(fitted.kappa, 2.0 * w * 60.0 / (H0 * 500.0), 1e-12);
  EXPECT_GT(biased.kappa, fitted.kappa * 1.15);  // H at the spacer is 3 + 0.5 t lower
}

// The flat plate's roller rule on hand-made grains: only the lone grain lying on the plate far
// enough beyond the foot goes.
TEST(FlatPlateRollers, OnlyALoneGrainOnThePlateFarBeyondTheFootGoes) {
  Particles p;
  const double foot = 10.0, distance = 5.0;
  p.add({{16.0, 3.0, 0.5}, {}, {}, 1.0, 1.0});          // 0: lone, on the plate, 6 beyond: goes
  p.add({{16.0, 3.0, 0.9}, {}, {}, 1.0, 1.0});          // 1: bouncing over the plate
  p.add({{14.0, 3.0, 0.5}, {}, {}, 1.0, 1.0});          // 2: only 4 beyond the foot
  p.add({{20.0, 3.0, 0.5}, {}, {}, 1.0, 1.0});          // 3: touches grain 4
  p.add({{21.0, 3.0, 0.5}, {}, {}, 1.0, 1.0});          // 4: touches grain 3
  p.add({{30.0, 3.0, 0.5}, {}, {}, 1.0, 1.0, true});    // 5: fixed
  const std::vector<std::uint32_t> contacts = {0, 0, 0, 1, 1, 0};
  const std::vector<std::uint8_t> gone = rolled_away(p, contacts, 0.0, foot, distance);
  EXPECT_EQ(gone, (std::vector<std::uint8_t>{1, 0, 0, 0, 0, 0}));
  // Over a floor one diameter up (the top of a layer), heights count from there.
  for (auto& x : p.x) x.z += 1.0;
  EXPECT_EQ(rolled_away(p, contacts, 1.0, foot, distance), gone);
}
