#pragma once
// The only door to GSL's gsl_multifit_nlinear: a trust-region nonlinear least-squares solver
// over plain std::vector/std::span, so no gsl_* type or call leaks into model code.
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace hscell::fitting {

enum class TrustRegion { LevenbergMarquardt, LevenbergMarquardtGeodesic, Dogleg, DoubleDogleg, Subspace2D };
enum class Scaling { More, Levenberg, Marquardt };
enum class LinearSolver { QR, Cholesky, SVD };

// Tolerances follow GSL's tests: a step is small when |dx_i| <= xtol (|x_i| + xtol) for all i;
// the gradient is small when max_i |g_i| max(x_i, 1) <= gtol max(cost, 1).
struct SolverOptions {
  TrustRegion trust_region = TrustRegion::LevenbergMarquardt;
  Scaling scaling = Scaling::More;
  LinearSolver linear_solver = LinearSolver::QR;
  double xtol = 1e-13;
  double gtol = 1e-13;
  double ftol = 0.0;
  std::size_t max_iterations = 2000;
  double avmax = 0.75;  // geodesic acceleration: largest accepted |a|/|v|
  // Finish with Gauss-Newton steps once the trust region has converged (see the .cpp): they
  // bring the last digits the trust region's cost test cannot resolve.
  bool polish = true;

  void validate() const;  // throws std::invalid_argument naming the bad field
};

const char* to_string(TrustRegion t);
// Parses "lm", "lmaccel", "dogleg", "ddogleg", "subspace2D"; throws InputError otherwise.
TrustRegion parse_trust_region(const std::string& name);

// n residuals r_i(p) of p parameters and their Jacobian J_ij = d r_i / d p_j (row-major n x p).
struct LeastSquaresProblem {
  std::size_t residuals = 0;
  std::size_t parameters = 0;
  std::function<void(std::span<const double> p, std::span<double> r)> evaluate;
  std::function<void(std::span<const double> p, std::span<double> jacobian)> jacobian;
};

struct SolverSummary {
  bool converged = false;
  std::string stop_reason;  // "small step", "small gradient", "iteration limit", ...
  std::size_t iterations = 0;
  std::size_t residual_evaluations = 0;
  std::size_t jacobian_evaluations = 0;
  std::size_t polish_steps = 0;  // Gauss-Newton steps after the trust region
  double initial_cost = 0.0;  // sum of squared residuals at the start
  double final_cost = 0.0;
  double rcond = 0.0;  // reciprocal condition number of J at the end
  std::vector<double> parameters;

  std::string brief_report() const;
};

// Owns one GSL workspace for problems of a fixed size (n residuals, p parameters).
class NlinearSolver {
 public:
  NlinearSolver(std::size_t n, std::size_t p, SolverOptions options = {});
  ~NlinearSolver();
  NlinearSolver(NlinearSolver&&) noexcept;
  NlinearSolver& operator=(NlinearSolver&&) noexcept;
  NlinearSolver(const NlinearSolver&) = delete;
  NlinearSolver& operator=(const NlinearSolver&) = delete;

  // Minimises sum r_i^2 from `start`. An exception thrown by the problem's callbacks is
  // rethrown here after GSL has unwound; residuals that are not finite at a trial point make
  // the solver reject that step; at the start they are an std::invalid_argument.
  SolverSummary solve(const LeastSquaresProblem& problem, std::span<const double> start);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// (J^T J)^{-1} for a row-major n x p Jacobian, by GSL's QR with column pivoting. Returns an empty
// vector when J is rank deficient to double precision (a parameter the data cannot determine:
// with columns scaled to unit norm, a pivot below 1e-11 of the largest).
std::vector<double> inverse_normal_matrix(std::span<const double> jacobian, std::size_t n, std::size_t p);

}  // namespace hscell::fitting
