#include "continuum/heap_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "common/csv_table.hpp"
#include "common/input_error.hpp"
#include "continuum/parameters.hpp"

namespace hscell::continuum {
namespace {

constexpr double pi = 3.141592653589793;

// State of the depth integration: the column's stress and the depth integrals that the x
// integration over the pile turns into forces.
enum : std::size_t {
  kSigma,     // sigma_zz(s)
  kI1,        // int_0^s sigma                       -> F_b
  kJ1,        // int_0^s kappa sigma                 -> F_s (horizontal thrust of one column)
  kJ2,        // int_0^s J1                          -> F_v
  kM1,        // int_0^s kappa sigma [s > z0]         (the part that mobilises friction)
  kM2,        // int_0^s M1                          -> wall friction
  kStates
};

}  // namespace

void HeapParams::validate() const {
  require_positive("w", w);
  require_in_open_range("theta_deg", theta_deg, 0.0, 90.0);
  require_positive("rho", rho);
  if (!kappa_fn) require_non_negative("kappa", kappa);
  require_non_negative("mu_w", mu_w);
  require_non_negative("z0", z0);
  require_positive("g", g);
  require_positive("grain_mass", grain_mass);
}

JanssenLaw HeapParams::column_law() const {
  JanssenLaw law = JanssenLaw::for_geometry(hele_shaw_slab(w), rho, kappa, mu_w);
  law.kappa_fn = kappa_fn;
  law.z0 = z0;
  law.g = g;
  return law;
}

double heap_height(const HeapParams& p, double N) {
  const double tan_t = std::tan(p.theta_deg * pi / 180.0);
  return std::sqrt(2.0 * N * p.grain_mass * tan_t / (p.rho * p.w));
}

HeapCurve predict_heap(const HeapParams& p, std::span<const double> N, const SolverOptions& options) {
  p.validate();
  for (double n : N) require_positive("N", n);
  HeapCurve curve;
  curve.states.resize(N.size());
  if (N.empty()) return curve;

  const JanssenLaw law = p.column_law();
  const double tan_t = std::tan(p.theta_deg * pi / 180.0);

  // Heights in increasing order for the dense output; remember where each came from.
  std::vector<std::size_t> order(N.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return N[a] < N[b]; });
  std::vector<double> heights(N.size());
  for (std::size_t k = 0; k < N.size(); ++k) heights[k] = heap_height(p, N[order[k]]);

  const double h_max = heights.back();
  SolverOptions opt = options;
  if (opt.atol_per_component.empty()) {
    const double a = opt.atol;
    opt.atol_per_component = {a, a * h_max, a * h_max, a * h_max * h_max, a * h_max, a * h_max * h_max};
  }

  auto rhs = [&law](double s, std::span<const double> y, std::span<double> dy) {
    const double k = law.kappa_at(s, y[kSigma]);
    const double horizontal = k * y[kSigma];
    dy[kSigma] = law.dsigma_dz(s, y[kSigma]);
    dy[kI1] = y[kSigma];
    dy[kJ1] = horizontal;
    dy[kJ2] = y[kJ1];
    dy[kM1] = s < law.z0 ? 0.0 : horizontal;
    dy[kM2] = y[kM1];
  };
  std::array<double, kStates> y0{};
  OdeSolver solver(kStates, rhs, 0.0, y0, opt);
  if (opt.method == Method::bdf && law.constant_kappa()) {
    solver.set_jacobian([&law](double s, std::span<const double>, std::span<double> J) {
      auto at = [&J](std::size_t i, std::size_t j) -> double& { return J[i * kStates + j]; };
      const bool below = s >= law.z0;
      at(kSigma, kSigma) = below ? -law.loss_rate(s, 0.0) : 0.0;
      at(kI1, kSigma) = 1.0;
      at(kJ1, kSigma) = law.kappa;
      at(kJ2, kJ1) = 1.0;
      at(kM1, kSigma) = below ? law.kappa : 0.0;
      at(kM2, kM1) = 1.0;
    });
  }

  // Heights below z0 need no restart; the first one beyond it does (kink of sigma at z0).
  const bool layered = law.z0 > 0.0 && law.z0 < h_max;
  if (layered) solver.set_stop_time(law.z0);
  bool in_layer = layered;
  for (std::size_t k = 0; k < heights.size(); ++k) {
    const double H = heights[k];
    if (in_layer && H > law.z0) {
      solver.advance(law.z0);
      std::array<double, kStates> at_z0{};
      std::copy(solver.state().begin(), solver.state().end(), at_z0.begin());
      curve.stats = solver.stats();
      solver.reinit(law.z0, at_z0);
      solver.clear_stop_time();
      in_layer = false;
    }
    solver.advance(H);
    auto y = solver.state();

    HeapState& st = curve.states[order[k]];
    st.N = N[order[k]];
    st.H = H;
    st.L = H / tan_t;
    st.theta_deg = p.theta_deg;
    st.F_b = p.w * y[kI1] / tan_t;
    st.F_v = y[kJ2] / tan_t;
    st.F_s = p.w * y[kJ1];
    st.sigma_b = st.F_b / (st.L * p.w);
    st.sigma_v = 2.0 * st.F_v / (st.L * st.H);
    st.sigma_s = st.F_s / (st.H * p.w);
    st.kappa = st.sigma_b > 0.0 ? st.sigma_v / st.sigma_b : 0.0;
    st.weight = st.N * p.grain_mass * p.g;
    st.wall_friction_z = 2.0 * p.mu_w * y[kM2] / tan_t;
  }
  curve.stats += solver.stats();
  return curve;
}

double local_kappa_for_global(HeapParams p, double N, double global_kappa, const SolverOptions& options) {
  require_positive("kappa (measured sigma_v / sigma_b)", global_kappa);
  if (p.kappa_fn) throw_input_error("kappa", "calibration needs a constant kappa, not a function");
  const std::array<double, 1> n{N};
  auto predicted = [&](double k) {
    p.kappa = k;
    return predict_heap(p, n, options).states[0].kappa;
  };
  // The global ratio grows monotonically with the local kappa (more horizontal stress, less
  // load on the bottom), from 0 at kappa = 0: bracket, then bisect.
  double lo = 0.0, hi = 1.0;
  while (predicted(hi) < global_kappa) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e4)
      throw_input_error("kappa", "measured sigma_v / sigma_b = " + format_double(global_kappa) +
                                     " is out of reach of the heap model for any local kappa");
  }
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    double mid = 0.5 * (lo + hi);
    (predicted(mid) < global_kappa ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace hscell::continuum
