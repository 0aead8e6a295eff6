// Work-precision table of the CVODE-integrated Hele-Shaw slab against its closed form, for BDF
// and Adams at rtol 1e-3 ... 1e-12, and the stiff column (decay length 1e-6 over depth 1e4).
// Prints Markdown, so the table in bench/continuum/README.md is this program's output.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "continuum/depth_profile.hpp"
#include "continuum/heap_model.hpp"
#include "continuum/work_precision.hpp"

using namespace hscell::continuum;

namespace {

const char* name(Method m) { return m == Method::bdf ? "BDF" : "Adams"; }

void stiff_row(Method m) {
  JanssenLaw law;
  law.perimeter_over_area = 4e6;  // l = 1 / (4e6 * 0.5 * 0.5) = 1e-6
  law.kappa = 0.5;
  law.mu_w = 0.5;
  SolverOptions opt;
  opt.method = m;
  opt.rtol = 1e-8;
  opt.atol = 1e-3 * opt.rtol * law.rho * law.decay_length();
  opt.max_steps = 2000000;
  std::array<double, 3> z{1e-6, 1.0, 1e4};
  try {
    DepthProfile p = solve_depth_profile(law, z, opt);
    double err = std::abs(p.sigma_zz[2] / analytic_sigma(law, 1e4) - 1.0);
    std::printf("| %s | %.1e | %ld | %ld | %ld |\n", name(m), err, p.stats.steps,
                p.stats.total_rhs_evals(), p.stats.error_test_failures);
  } catch (const std::exception& e) {
    std::printf("| %s | failed: %s | | | |\n", name(m), e.what());
  }
}

// The heap system (6 states) with l = 6e-6 against piles up to 4000 grains high.
void stiff_heap_row() {
  HeapParams p;
  p.theta_deg = 25.0;
  p.kappa = 1e6;
  std::array<double, 3> N{1e3, 1e6, 1e8};
  SolverOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-14;
  HeapCurve c = predict_heap(p, N, opt);
  double worst = 0.0;
  for (const HeapState& s : c.states)
    worst = std::max(worst, std::abs((s.F_b + s.wall_friction_z) / s.weight - 1.0));
  std::printf("| BDF, heap (l = 6e-6, H up to %.0f) | force balance %.1e | %ld | %ld | %ld |\n",
              c.states.back().H, worst, c.stats.steps, c.stats.total_rhs_evals(), c.stats.error_test_failures);
}

}  // namespace

int main() {
  std::printf("Slab w = 6, kappa = 0.51, mu_w = 0.5 (l = %.4g), depth 10 l, 101 output depths, "
              "atol = 1e-3 rtol rho g l; time: best of 20 runs.\n\n",
              work_precision_law().decay_length());
  std::printf("| method | rtol | max rel. error | error / rtol | steps | RHS evals | err. test fails | time (us) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (Method m : {Method::bdf, Method::adams}) {
    for (int e = 3; e <= 12; ++e) {
      const double rtol = std::pow(10.0, -e);
      WorkPrecisionRow r = measure_work_precision(m, rtol, 20);
      std::printf("| %s | 1e-%d | %.2e | %.2f | %ld | %ld | %ld | %.1f |\n", name(m), e,
                  r.max_relative_error, r.max_relative_error / rtol, r.stats.steps,
                  r.stats.total_rhs_evals(), r.stats.error_test_failures, r.seconds * 1e6);
    }
  }
  std::printf("\nStiff column: l = 1e-6 over depth 1e4 (1e10 decay lengths), rtol 1e-8.\n\n");
  std::printf("| method | rel. error at the bottom | steps | RHS evals | err. test fails |\n");
  std::printf("|---|---|---|---|---|\n");
  stiff_row(Method::bdf);
  stiff_row(Method::adams);
  stiff_heap_row();
  return 0;
}
