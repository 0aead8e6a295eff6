#pragma once
// Model 4: the heap in the Hele-Shaw cell, predicted from continuum theory alone.
//
// A pile of repose angle theta leans on the spacer (x = 0); its surface is h(x) = H - x tan(theta)
// for 0 <= x <= L = H / tan(theta). Each vertical column is a Janssen slab (friction on the front
// and rear walls, U/A = 2/w) of its own height h(x), so the stress at depth s below the local
// surface is the same function sigma(s) in every column. Because h is linear in x, the x
// integrals become depth integrals (dx = ds / tan(theta)) and one CVODE system in s carries the
// column ODE and all the quadratures; its dense output at s = H(N) gives the whole curve at once.
// README.md has the derivation.
#include <span>
#include <vector>

#include "continuum/janssen_law.hpp"
#include "continuum/ode_solver.hpp"

namespace hscell::continuum {

struct HeapParams {
  double w = 6.0;                 // cell thickness (front to rear wall)
  double theta_deg = 0.0;         // angle of repose, 0 < theta < 90
  double rho = 0.6 * 6.0 / 3.141592653589793;  // bulk density = packing fraction x 6/pi
  double kappa = 0.5;             // local Janssen coefficient sigma_yy / sigma_zz
  KappaFn kappa_fn;               // kappa(depth, sigma_zz); overrides kappa when set
  double mu_w = 0.5;              // wall-grain friction, fully mobilised
  double z0 = 0.0;                // hydrostatic top layer of every column
  double g = 1.0;
  double grain_mass = 1.0;        // so that the pile's mass is N m

  void validate() const;          // InputError naming the parameter
  JanssenLaw column_law() const;  // the law of one column
};

// The predicted state of the pile of N grains, in the quantities (and under the names) of the
// DEM's batches.csv.
struct HeapState {
  double N = 0, L = 0, H = 0, theta_deg = 0;
  double F_b = 0;              // bottom normal force
  double F_v = 0;              // normal force of ONE of the front/rear walls
  double F_s = 0;              // spacer normal force
  double sigma_b = 0;          // F_b / (L w)
  double sigma_v = 0;          // 2 F_v / (L H)
  double sigma_s = 0;          // F_s / (H w)
  double kappa = 0;            // sigma_v / sigma_b, the DEM's global estimate (not the local kappa)
  double weight = 0;           // N m g
  double wall_friction_z = 0;  // upward friction of front + rear walls, from the stress field
};

struct HeapCurve {
  std::vector<HeapState> states;  // in the order of the requested N
  SolverStats stats;
};

// H and L of a triangular pile of N grains: N m = rho w H L / 2 with L = H / tan(theta).
double heap_height(const HeapParams& p, double N);

// Predicts the pile for every N > 0 (any order) from one integration in depth up to the
// largest H. `options.atol` is in stress units; the quadrature states get it scaled by their
// own length scales.
HeapCurve predict_heap(const HeapParams& p, std::span<const double> N, const SolverOptions& options);

// The local kappa for which the predicted global kappa (sigma_v / sigma_b) at N equals
// `global_kappa`: how a DEM's measured ratio is turned into the model's parameter.
double local_kappa_for_global(HeapParams p, double N, double global_kappa, const SolverOptions& options);

}  // namespace hscell::continuum
