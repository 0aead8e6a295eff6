#include "continuum/work_precision.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "continuum/depth_profile.hpp"

namespace hscell::continuum {

JanssenLaw work_precision_law() {
  return JanssenLaw::for_geometry(hele_shaw_slab(6.0), 0.6 * 6.0 / 3.141592653589793, 0.51, 0.5);
}

WorkPrecisionRow measure_work_precision(Method method, double rtol, int repeats) {
  const JanssenLaw law = work_precision_law();
  const double l = law.decay_length();
  const auto z = depth_grid(10.0 * l, 101);
  SolverOptions opt;
  opt.method = method;
  opt.rtol = rtol;
  opt.atol = 1e-3 * rtol * law.rho * law.g * l;

  WorkPrecisionRow row;
  row.method = method;
  row.rtol = rtol;
  row.seconds = INFINITY;
  DepthProfile p;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    auto t0 = std::chrono::steady_clock::now();
    p = solve_depth_profile(law, z, opt);
    auto t1 = std::chrono::steady_clock::now();
    row.seconds = std::min(row.seconds, std::chrono::duration<double>(t1 - t0).count());
  }
  row.stats = p.stats;
  for (std::size_t k = 1; k < z.size(); ++k) {
    double exact = analytic_sigma(law, z[k]);
    row.max_relative_error = std::max(row.max_relative_error, std::abs(p.sigma_zz[k] - exact) / exact);
  }
  return row;
}

}  // namespace hscell::continuum
