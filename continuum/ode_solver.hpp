#pragma once
// The one door to SUNDIALS CVODE. Everything about N_Vector, SUNMatrix, linear and nonlinear
// solvers and cvode_mem stays in ode_solver.cpp, so models read as mathematics and a move to
// SUNDIALS 7 (whose SUNContext_Create changed) touches one file.
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace hscell::continuum {

// BDF (Newton iteration, dense direct linear solver) for stiff problems; Adams-Moulton
// (fixed-point iteration, no Jacobian) for non-stiff ones.
enum class Method { bdf, adams };

struct SolverOptions {
  Method method = Method::bdf;
  double rtol = 1e-10;
  double atol = 1e-14;                      // used when atol_per_component is empty
  std::vector<double> atol_per_component;   // one per state, for states of different scale
  long max_steps = 500000;                  // per call of advance()
  double max_step = 0.0;                    // 0: no limit
  double initial_step = 0.0;                // 0: CVODE estimates it
  int max_order = 0;                        // 0: the method's default (BDF 5, Adams 12)

  // Throws std::invalid_argument naming the bad field.
  void validate(std::size_t n) const;
};

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;                  // by the integrator itself
  long linear_solver_rhs_evals = 0;    // spent on difference-quotient Jacobians
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long jacobian_evals = 0;
  long event_function_evals = 0;
  int last_order = 0;
  double last_step = 0.0;
  long total_rhs_evals() const { return rhs_evals + linear_solver_rhs_evals; }
};

// Sums the counters (for integrations made of restarted segments); order and step are b's.
SolverStats& operator+=(SolverStats& a, const SolverStats& b);

// A CVODE failure (too much work, repeated error test failures, ...): CVODE's own message.
class SolverError : public std::runtime_error {
 public:
  explicit SolverError(const std::string& what) : std::runtime_error(what) {}
};

// dy/dt = f(t, y). Callbacks may throw; the exception is carried across CVODE and rethrown
// from the call that triggered it.
using RhsFn = std::function<void(double t, std::span<const double> y, std::span<double> ydot)>;
// J[i * n + j] = d f_i / d y_j (row-major).
using JacobianFn = std::function<void(double t, std::span<const double> y, std::span<double> J)>;
// Event functions g_k(t, y); an event is a sign change of any g_k.
using EventFn = std::function<void(double t, std::span<const double> y, std::span<double> g)>;

struct AdvanceResult {
  double t = 0.0;                 // where the state is: tout, or the event location
  bool event = false;
  std::vector<int> events_found;  // per event function: 0 none, +1 rising, -1 falling
};

class OdeSolver {
 public:
  OdeSolver(std::size_t n, RhsFn rhs, double t0, std::span<const double> y0,
            SolverOptions options = {});
  ~OdeSolver();
  OdeSolver(const OdeSolver&) = delete;
  OdeSolver& operator=(const OdeSolver&) = delete;

  std::size_t size() const;
  const SolverOptions& options() const;

  // An analytic Jacobian for BDF (otherwise CVODE builds one by difference quotients).
  void set_jacobian(JacobianFn jac);
  // Root finding on `count` event functions; advance() stops at the first sign change.
  void set_events(std::size_t count, EventFn g);
  // Never step past t_stop (a discontinuity of the right-hand side lies there).
  void set_stop_time(double t_stop);
  void clear_stop_time();
  // Restart from (t0, y0) keeping options, Jacobian and events; statistics restart too.
  void reinit(double t0, std::span<const double> y0);

  // Integrates towards tout; the state at tout comes from CVODE's interpolant (dense output,
  // CVODE steps past tout as it likes unless a stop time forbids it). Stops early at an event.
  AdvanceResult advance(double tout);
  std::span<const double> state() const;
  double time() const;

  // Dense output at increasing points: row k is the state at t[k]. Events are not reported.
  std::vector<std::vector<double>> solve_at(std::span<const double> t);

  SolverStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hscell::continuum
