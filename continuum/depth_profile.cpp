#include "continuum/depth_profile.hpp"

#include <algorithm>
#include <array>

#include "continuum/parameters.hpp"
#include "common/input_error.hpp"

namespace hscell::continuum {

std::vector<double> depth_grid(double depth, int points) {
  require_positive("depth", depth);
  if (points < 2) throw_input_error("points", "must be >= 2, got " + std::to_string(points));
  std::vector<double> z(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) z[i] = depth * i / (points - 1);
  z.back() = depth;
  return z;
}

DepthProfile solve_depth_profile(const JanssenLaw& law, std::span<const double> z,
                                 const SolverOptions& options) {
  law.validate();
  for (std::size_t k = 0; k < z.size(); ++k) {
    require_non_negative("z", z[k]);
    if (k > 0 && z[k] < z[k - 1]) throw_input_error("z", "depths must increase");
  }
  DepthProfile out;
  out.z.assign(z.begin(), z.end());
  out.sigma_zz.resize(z.size());
  if (z.empty()) return out;

  auto rhs = [&law](double t, std::span<const double> y, std::span<double> dy) {
    dy[0] = law.dsigma_dz(t, y[0]);
  };
  std::array<double, 1> y0{0.0};
  OdeSolver solver(1, rhs, 0.0, y0, options);
  if (options.method == Method::bdf && law.constant_kappa()) {
    solver.set_jacobian([&law](double t, std::span<const double> y, std::span<double> J) {
      J[0] = -law.loss_rate(t, y[0]);
    });
  }

  // Segment 1 (hydrostatic layer) ends at z0; segment 2 restarts from the state there.
  const bool layered = law.z0 > 0.0 && law.z0 < z.back();
  if (layered) solver.set_stop_time(law.z0);
  bool in_first_segment = layered;
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (in_first_segment && z[k] > law.z0) {
      solver.advance(law.z0);
      std::array<double, 1> at_z0{solver.state()[0]};
      out.stats = solver.stats();
      solver.reinit(law.z0, at_z0);
      solver.clear_stop_time();
      in_first_segment = false;
    }
    solver.advance(z[k]);
    out.sigma_zz[k] = solver.state()[0];
  }
  out.stats += solver.stats();
  return out;
}

}  // namespace hscell::continuum
