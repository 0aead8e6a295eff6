// Model 4, the heap in the cell: force balance, geometry, an independent x-integration of the
// analytic columns, and the limits of no wall friction and of a very wide cell.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/input_error.hpp"
#include "continuum/heap_model.hpp"

using namespace hscell::continuum;

namespace {

constexpr double rho = 0.6 * 6.0 / M_PI;

HeapParams base() {
  HeapParams p;
  p.w = 6.0;
  p.theta_deg = 28.0;
  p.rho = rho;
  p.kappa = 0.51;
  p.mu_w = 0.5;
  return p;
}

SolverOptions tight(double rtol = 1e-11) {
  SolverOptions o;
  o.rtol = rtol;
  o.atol = 1e-3 * rtol;
  return o;
}

double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  double h = (b - a) / n, s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

}  // namespace

TEST(HeapModel, GeometryHoldsTheGrains) {
  HeapParams p = base();
  std::vector<double> N{500.0, 40000.0};
  HeapCurve c = predict_heap(p, N, tight());
  for (const HeapState& s : c.states) {
    EXPECT_NEAR(rho * p.w * s.H * s.L / 2.0, s.N, 1e-10 * s.N);
    EXPECT_NEAR(s.H / s.L, std::tan(28.0 * M_PI / 180.0), 1e-12);
    EXPECT_DOUBLE_EQ(s.weight, s.N);
    EXPECT_NEAR(s.sigma_b, s.F_b / (s.L * p.w), 1e-12 * s.sigma_b);
    EXPECT_NEAR(s.sigma_v, 2 * s.F_v / (s.L * s.H), 1e-12 * s.sigma_v);
    EXPECT_NEAR(s.sigma_s, s.F_s / (s.H * p.w), 1e-12 * s.sigma_s);
  }
}

TEST(HeapModel, BottomPlusWallFrictionCarriesTheWeightToSolverTolerance) {
  std::vector<double> N{50.0, 1000.0, 10000.0, 40000.0, 1e6};
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    for (double z0 : {0.0, 4.0}) {
      HeapParams p = base();
      p.z0 = z0;
      HeapCurve c = predict_heap(p, N, tight(rtol));
      for (const HeapState& s : c.states) {
        if (s.H > z0) EXPECT_GT(s.wall_friction_z, 0.0);
        else EXPECT_EQ(s.wall_friction_z, 0.0);  // all of it in the hydrostatic layer
        EXPECT_NEAR((s.F_b + s.wall_friction_z) / s.weight, 1.0, 20 * rtol)
            << "N=" << s.N << " rtol=" << rtol << " z0=" << z0;
      }
    }
  }
  // And with a depth-dependent kappa (model 5 inside model 4).
  HeapParams p = base();
  p.kappa_fn = [](double z, double) { return 0.3 + 0.2 * z / (z + 10.0); };
  HeapCurve c = predict_heap(p, N, tight(1e-9));
  for (const HeapState& s : c.states) EXPECT_NEAR((s.F_b + s.wall_friction_z) / s.weight, 1.0, 2e-8);
}

TEST(HeapModel, AgreesWithBruteForceXIntegrationOfAnalyticColumns) {
  HeapParams p = base();
  const double l = p.w / (2 * p.kappa * p.mu_w), rg = rho;
  auto sigma = [&](double s) { return janssen_sigma(s, rg, l); };
  auto column_integral = [&](double h) { return rg * l * (h + l * std::expm1(-h / l)); };  // int_0^h sigma
  std::vector<double> N{300.0, 40000.0};
  HeapCurve c = predict_heap(p, N, tight());
  for (const HeapState& s : c.states) {
    const double tan_t = std::tan(p.theta_deg * M_PI / 180.0);
    auto h = [&](double x) { return s.H - x * tan_t; };
    double F_b = p.w * simpson([&](double x) { return sigma(h(x)); }, 0.0, s.L, 2000);
    double F_v = p.kappa * simpson([&](double x) { return column_integral(h(x)); }, 0.0, s.L, 2000);
    double F_s = p.w * p.kappa * column_integral(s.H);
    EXPECT_NEAR(s.F_b, F_b, 1e-8 * F_b) << "N=" << s.N;
    EXPECT_NEAR(s.F_v, F_v, 1e-8 * F_v) << "N=" << s.N;
    EXPECT_NEAR(s.F_s, F_s, 1e-8 * F_s) << "N=" << s.N;
  }
}

TEST(HeapModel, NoWallFrictionIsHydrostatic) {
  HeapParams p = base();
  p.mu_w = 0.0;
  std::vector<double> N{1000.0, 40000.0};
  HeapCurve c = predict_heap(p, N, tight());
  for (const HeapState& s : c.states) {
    EXPECT_NEAR(s.F_b, s.weight, 1e-9 * s.weight);
    EXPECT_EQ(s.wall_friction_z, 0.0);
    EXPECT_NEAR(s.sigma_b, rho * s.H / 2, 1e-9 * s.sigma_b);
    EXPECT_NEAR(s.F_v, p.kappa * rho * s.H * s.H * s.L / 6, 1e-9 * s.F_v);
    EXPECT_NEAR(s.kappa, 2 * p.kappa / 3, 1e-9);  // the DEM's sigma_v/sigma_b is not kappa here
  }
  // mu_w -> 0 approaches it continuously: the load on the walls is O(mu_w).
  p.mu_w = 1e-6;
  HeapState s = predict_heap(p, std::vector<double>{40000.0}, tight()).states[0];
  EXPECT_GT(1.0 - s.F_b / s.weight, 0.0);
  EXPECT_LT(1.0 - s.F_b / s.weight, 1e-5);
}

TEST(HeapModel, VeryWideCellRecoversTheWallFreeHeap) {
  // At fixed height H, widening the cell removes the walls' share as 2 kappa mu_w H / (3 w).
  HeapParams p = base();
  const double H = 20.0, tan_t = std::tan(p.theta_deg * M_PI / 180.0);
  double previous = 1.0;
  for (double w : {1e2, 1e3, 1e4, 1e5}) {
    p.w = w;
    const double N = rho * w * H * H / (2 * tan_t);
    HeapState s = predict_heap(p, std::vector<double>{N}, tight()).states[0];
    ASSERT_NEAR(s.H, H, 1e-9 * H);
    const double deficit = 1.0 - s.F_b / s.weight;
    const double leading = 2 * p.kappa * p.mu_w * H / (3 * w);
    EXPECT_NEAR(deficit / leading, 1.0, 3.0 * H / (p.w / (2 * p.kappa * p.mu_w))) << "w=" << w;
    EXPECT_LT(deficit, previous);
    previous = deficit;
    EXPECT_NEAR(s.sigma_b / (rho * H / 2), 1.0, 2 * leading);
    EXPECT_NEAR(s.sigma_v / (p.kappa * rho * H / 3), 1.0, 4 * leading);
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(HeapModel, StressesSaturateLikeJanssenForLargePiles) {
  HeapParams p = base();
  const double l = p.w / (2 * p.kappa * p.mu_w);
  std::vector<double> N{100.0, 1000.0, 10000.0, 40000.0, 1e6, 1e8};
  HeapCurve c = predict_heap(p, N, tight());
  for (std::size_t k = 1; k < N.size(); ++k) {
    EXPECT_GT(c.states[k].sigma_b, c.states[k - 1].sigma_b);
    EXPECT_LT(c.states[k].sigma_b, rho * l);
  }
  const HeapState& big = c.states.back();
  // sigma_b = rho g l (1 - (l/H)(1 - exp(-H/l))), sigma_v / sigma_b -> kappa as H >> l.
  EXPECT_NEAR(big.sigma_b, rho * l * (1 - l / big.H * (1 - std::exp(-big.H / l))), 1e-8 * big.sigma_b);
  EXPECT_NEAR(big.kappa / p.kappa, 1.0, 2 * l / big.H);
  EXPECT_NEAR(big.sigma_s / big.sigma_v, 1.0, 2 * l / big.H);  // isotropic far from the top
}

TEST(HeapModel, OrderOfNDoesNotMatter) {
  HeapParams p = base();
  std::vector<double> up{100.0, 2000.0, 30000.0}, shuffled{30000.0, 100.0, 2000.0};
  HeapCurve a = predict_heap(p, up, tight()), b = predict_heap(p, shuffled, tight());
  EXPECT_DOUBLE_EQ(a.states[0].F_b, b.states[1].F_b);
  EXPECT_DOUBLE_EQ(a.states[2].F_v, b.states[0].F_v);
  EXPECT_EQ(b.states[0].N, 30000.0);
}

TEST(HeapModel, LocalKappaCalibrationInvertsTheGlobalRatio) {
  HeapParams p = base();
  p.kappa = 0.62;
  const double N = 40000.0;
  const double global = predict_heap(p, std::vector<double>{N}, tight()).states[0].kappa;
  EXPECT_LT(global, p.kappa);  // the top of the pile is hydrostatic-like
  EXPECT_NEAR(local_kappa_for_global(base(), N, global, tight()), 0.62, 1e-8);
  EXPECT_THROW(local_kappa_for_global(base(), N, -0.5, tight()), hscell::InputError);
  HeapParams f = base();
  f.kappa_fn = [](double, double) { return 0.5; };
  EXPECT_THROW(local_kappa_for_global(f, N, 0.5, tight()), hscell::InputError);
}

TEST(HeapModel, BadParametersAreInputErrors) {
  std::vector<double> N{100.0};
  HeapParams p = base();
  p.theta_deg = 90.0;
  EXPECT_THROW(predict_heap(p, N, {}), hscell::InputError);
  p = base();
  p.w = -1;
  EXPECT_THROW(predict_heap(p, N, {}), hscell::InputError);
  p = base();
  p.mu_w = -0.1;
  EXPECT_THROW(predict_heap(p, N, {}), hscell::InputError);
  p = base();
  EXPECT_THROW(predict_heap(p, std::vector<double>{0.0}, {}), hscell::InputError);
}
