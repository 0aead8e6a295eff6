// Models 1-3 against their analytic solutions, model 5 against independent quadratures, and the
// parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/input_error.hpp"
#include "continuum/depth_profile.hpp"
#include "continuum/kappa_table.hpp"

using namespace hscell::continuum;

namespace {

constexpr double rho = 0.6 * 6.0 / M_PI;

struct Case {
  const char* name;
  JanssenLaw law;
};

std::vector<Case> analytic_cases() {
  JanssenLaw column = JanssenLaw::for_geometry(rectangular_column(3.0, 5.0), rho, 0.5, 0.5);
  JanssenLaw slab = JanssenLaw::for_geometry(hele_shaw_slab(6.0), rho, 0.51, 0.5);
  JanssenLaw spacer = JanssenLaw::for_geometry(hele_shaw_slab_with_spacers(6.0, 20.0, 1), rho, 0.51, 0.5);
  JanssenLaw hydro = slab;
  hydro.z0 = 7.3;  // deliberately between output points
  return {{"column", column}, {"slab", slab}, {"slab+spacer", spacer}, {"hydrostatic", hydro}};
}

// Relative error of the integrated profile against the closed form, worst over the depths.
double max_relative_error(const JanssenLaw& law, const SolverOptions& opt, double depth) {
  auto z = depth_grid(depth, 201);
  DepthProfile p = solve_depth_profile(law, z, opt);
  double worst = 0.0;
  for (std::size_t k = 1; k < z.size(); ++k) {
    double exact = analytic_sigma(law, z[k]);
    worst = std::max(worst, std::abs(p.sigma_zz[k] - exact) / exact);
  }
  EXPECT_EQ(p.sigma_zz[0], 0.0);
  return worst;
}

// Composite 8-point Gauss-Legendre quadrature: an integrator independent of CVODE.
double gauss_legendre(const std::function<double(double)>& f, double a, double b, int panels) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                              0.1012285362903763};
  double h = (b - a) / panels, sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    double c = a + (p + 0.5) * h;
    for (int i = 0; i < 4; ++i)
      sum += w[i] * (f(c - 0.5 * h * x[i]) + f(c + 0.5 * h * x[i]));
  }
  return 0.5 * h * sum;
}

}  // namespace

TEST(DepthModels, DecayLengthsOfTheGeometries) {
  // l = A / (U kappa mu_w): 15 / (16 * 0.25) for 3 x 5; w / (2 kappa mu_w) for the slab.
  EXPECT_DOUBLE_EQ(JanssenLaw::for_geometry(rectangular_column(3, 5), rho, 0.5, 0.5).decay_length(), 3.75);
  EXPECT_DOUBLE_EQ(JanssenLaw::for_geometry(hele_shaw_slab(6), rho, 0.5, 0.5).decay_length(), 12.0);
  EXPECT_NEAR(JanssenLaw::for_geometry(hele_shaw_slab_with_spacers(6, 20, 1), rho, 0.5, 0.5).decay_length(),
              6.0 * 20.0 / (46.0 * 0.25), 1e-12);
  // No spacers: the slab's own length drops out.
  EXPECT_NEAR(hele_shaw_slab_with_spacers(6, 20, 0).perimeter_over_area, hele_shaw_slab(6).perimeter_over_area, 1e-15);
  EXPECT_TRUE(std::isinf(JanssenLaw::for_geometry(hele_shaw_slab(6), rho, 0.5, 0.0).decay_length()));
}

TEST(DepthModels, AnalyticSolutionsTo1e8AcrossTolerancesAndMethods) {
  for (const Case& c : analytic_cases()) {
    const double l = c.law.decay_length();
    for (Method m : {Method::bdf, Method::adams}) {
      for (double rtol : {1e-10, 1e-11, 1e-12}) {
        SolverOptions opt;
        opt.method = m;
        opt.rtol = rtol;
        opt.atol = rtol * 1e-3 * rho * l;
        double err = max_relative_error(c.law, opt, 8.0 * l);
        EXPECT_LT(err, 1e-8) << c.name << " rtol " << rtol << (m == Method::bdf ? " BDF" : " Adams");
      }
    }
  }
}

TEST(DepthModels, SaturatesAtRhoGLAndStartsHydrostatic) {
  JanssenLaw law = JanssenLaw::for_geometry(hele_shaw_slab(6.0), rho, 0.5, 0.5);
  SolverOptions opt;
  opt.atol = 1e-14;
  std::vector<double> z{1e-3, 30.0 * law.decay_length()};
  DepthProfile p = solve_depth_profile(law, z, opt);
  EXPECT_NEAR(p.sigma_zz[0] / (rho * 1e-3), 1.0, 1e-4);       // sigma ~ rho g z near the top
  EXPECT_NEAR(p.sigma_zz[1] / (rho * law.decay_length()), 1.0, 1e-9);  // Janssen's plateau
}

TEST(DepthModels, HydrostaticLayerIsExactlyHydrostaticAboveZ0) {
  JanssenLaw law = JanssenLaw::for_geometry(hele_shaw_slab(6.0), rho, 0.5, 0.5);
  law.z0 = 10.0;
  std::vector<double> z{2.0, 5.0, 10.0, 10.5, 40.0};
  DepthProfile p = solve_depth_profile(law, z, {});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.sigma_zz[k], rho * z[k], 1e-9 * rho * z[k]);
  EXPECT_LT(p.sigma_zz[4], rho * 40.0 * 0.9);  // below z0 the walls take load
  EXPECT_NEAR(p.sigma_zz[4], analytic_sigma(law, 40.0), 1e-8 * p.sigma_zz[4]);
}

TEST(DepthModels, ConstantKappaFunctionReproducesTheAnalyticSlab) {
  JanssenLaw law = JanssenLaw::for_geometry(hele_shaw_slab(6.0), rho, 0.51, 0.5);
  JanssenLaw fn = law;
  fn.kappa_fn = [](double, double) { return 0.51; };
  SolverOptions opt;
  opt.atol = 1e-16;
  auto z = depth_grid(60.0, 61);
  DepthProfile p = solve_depth_profile(fn, z, opt);
  for (std::size_t k = 1; k < z.size(); ++k)
    EXPECT_NEAR(p.sigma_zz[k], analytic_sigma(law, z[k]), 1e-8 * p.sigma_zz[k]);
}

TEST(DepthModels, KappaOfDepthMatchesQuadratureOfTheIntegratingFactor) {
  // kappa = k1 z: sigma(z) = rho g int_0^z exp(-a (z^2 - s^2)) ds with a = (U/A) mu_w k1 / 2.
  const double k1 = 0.02, mu = 0.5;
  JanssenLaw law = JanssenLaw::for_geometry(hele_shaw_slab(6.0), rho, 0.0, mu);
  law.kappa_fn = [k1](double z, double) { return k1 * z; };
  const double a = law.perimeter_over_area * mu * k1 / 2.0;
  std::vector<double> z{1.0, 5.0, 10.0, 20.0, 40.0};
  SolverOptions opt;
  opt.atol = 1e-15;
  DepthProfile p = solve_depth_profile(law, z, opt);
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double zk = z[k];
    double exact = rho * gauss_legendre([&](double s) { return std::exp(-a * (zk * zk - s * s)); }, 0.0, zk, 200);
    EXPECT_NEAR(p.sigma_zz[k], exact, 1e-8 * exact) << "z=" << zk;
  }
}

TEST(DepthModels, KappaOfStressMatchesQuadratureOfTheInverseProfile) {
  // Autonomous law: the depth at which sigma is reached is z(sigma) = int_0^sigma ds / f(s).
  const double k0 = 0.8, sc = 3.0;
  JanssenLaw law = JanssenLaw::for_geometry(hele_shaw_slab(6.0), rho, 0.0, 0.5);
  law.kappa_fn = [=](double, double s) { return k0 / (1.0 + s / sc); };
  std::vector<double> z{2.0, 8.0, 15.0};
  SolverOptions opt;
  opt.atol = 1e-15;
  DepthProfile p = solve_depth_profile(law, z, opt);
  for (std::size_t k = 0; k < z.size(); ++k) {
    double depth = gauss_legendre([&](double s) { return 1.0 / law.dsigma_dz(0.0, s); }, 0.0, p.sigma_zz[k], 400);
    EXPECT_NEAR(depth, z[k], 1e-8 * z[k]);
  }
}

TEST(DepthModels, KappaTableInterpolatesAndDrivesTheLaw) {
  KappaTable t(KappaArgument::depth, {0.0, 10.0, 20.0}, {0.2, 0.4, 0.4});
  EXPECT_DOUBLE_EQ(t(-1.0, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(t(5.0, 99.0), 0.3);
  EXPECT_DOUBLE_EQ(t(25.0, 0.0), 0.4);
  KappaTable s(KappaArgument::stress, {1.0, 3.0}, {0.5, 0.7});
  EXPECT_DOUBLE_EQ(s(100.0, 2.0), 0.6);
  // A flat table is the constant-kappa law.
  JanssenLaw law = JanssenLaw::for_geometry(hele_shaw_slab(6.0), rho, 0.45, 0.5);
  JanssenLaw tabled = law;
  tabled.kappa_fn = KappaTable(KappaArgument::depth, {0.0, 100.0}, {0.45, 0.45}).function();
  std::vector<double> z{50.0};
  EXPECT_NEAR(solve_depth_profile(tabled, z, {}).sigma_zz[0], analytic_sigma(law, 50.0), 1e-8 * rho * 50);
  EXPECT_THROW(KappaTable(KappaArgument::depth, {0.0, 0.0}, {0.1, 0.1}), hscell::InputError);
  EXPECT_THROW(KappaTable(KappaArgument::depth, {0.0}, {-0.1}), hscell::InputError);
}

TEST(DepthModels, BadParametersAreInputErrorsNamingTheParameter) {
  auto message = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const hscell::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  std::vector<double> z{1.0};
  JanssenLaw law;
  law.kappa = -0.1;
  EXPECT_NE(message([&] { solve_depth_profile(law, z, {}); }).find("kappa"), std::string::npos);
  law = {};
  law.mu_w = -1;
  EXPECT_NE(message([&] { solve_depth_profile(law, z, {}); }).find("mu_w"), std::string::npos);
  law = {};
  law.rho = 0;
  EXPECT_NE(message([&] { solve_depth_profile(law, z, {}); }).find("rho"), std::string::npos);
  law = {};
  law.kappa_fn = [](double, double) { return -1.0; };
  EXPECT_NE(message([&] { solve_depth_profile(law, z, {}); }).find("kappa(z, sigma_zz)"), std::string::npos);
  EXPECT_NE(message([] { hele_shaw_slab(0.0); }).find("w"), std::string::npos);
  EXPECT_NE(message([] { rectangular_column(1.0, -2.0); }).find("b"), std::string::npos);
  EXPECT_NE(message([] { hele_shaw_slab_with_spacers(6, 10, 3); }).find("spacers"), std::string::npos);
  EXPECT_NE(message([] { depth_grid(10.0, 1); }).find("points"), std::string::npos);
  EXPECT_NE(message([] { depth_grid(-1.0, 10); }).find("depth"), std::string::npos);
}
