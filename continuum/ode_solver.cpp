#include "continuum/ode_solver.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>

static_assert(sizeof(realtype) == sizeof(double), "hscell needs SUNDIALS built in double precision");

namespace hscell::continuum {
namespace {

// Deleters, so that each SUNDIALS handle is owned by exactly one unique_ptr.
struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinSolDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter>;
using NonlinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinSolDeleter>;
using CvodePtr = std::unique_ptr<void, CvodeDeleter>;

ContextPtr make_context() {
  SUNContext ctx = nullptr;
  // SUNDIALS 6.x signature; 7.x takes SUN_COMM_NULL here. The only such call in hscell.
  if (SUNContext_Create(nullptr, &ctx) != 0 || ctx == nullptr)
    throw SolverError("SUNContext_Create failed");
  return ContextPtr(ctx);
}

std::span<const double> view(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<std::size_t>(N_VGetLength(v))};
}
std::span<double> view_mut(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<std::size_t>(N_VGetLength(v))};
}

}  // namespace

void SolverOptions::validate(std::size_t n) const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("solver options: " + what); };
  if (!(rtol > 0.0) || !std::isfinite(rtol)) bad("rtol must be > 0, got " + std::to_string(rtol));
  if (rtol < 1e-15) bad("rtol below 1e-15 is beyond double precision");
  if (atol_per_component.empty()) {
    if (!(atol >= 0.0) || !std::isfinite(atol)) bad("atol must be >= 0");
  } else {
    if (atol_per_component.size() != n) bad("atol_per_component needs one entry per state");
    for (double a : atol_per_component)
      if (!(a >= 0.0) || !std::isfinite(a)) bad("atol_per_component entries must be >= 0");
  }
  if (max_steps <= 0) bad("max_steps must be > 0");
  if (!(max_step >= 0.0)) bad("max_step must be >= 0");
  if (!(initial_step >= 0.0)) bad("initial_step must be >= 0");
  if (max_order < 0 || max_order > (method == Method::bdf ? 5 : 12)) bad("max_order out of range");
}

SolverStats& operator+=(SolverStats& a, const SolverStats& b) {
  a.steps += b.steps;
  a.rhs_evals += b.rhs_evals;
  a.linear_solver_rhs_evals += b.linear_solver_rhs_evals;
  a.error_test_failures += b.error_test_failures;
  a.nonlinear_iterations += b.nonlinear_iterations;
  a.nonlinear_convergence_failures += b.nonlinear_convergence_failures;
  a.jacobian_evals += b.jacobian_evals;
  a.event_function_evals += b.event_function_evals;
  a.last_order = b.last_order;
  a.last_step = b.last_step;
  return a;
}

struct OdeSolver::Impl {
  // Declaration order is destruction order reversed: the context outlives every object in it.
  ContextPtr ctx;
  VectorPtr y;
  VectorPtr atol_vec;
  MatrixPtr matrix;
  LinSolPtr linsol;
  NonlinSolPtr nonlinsol;
  CvodePtr mem;

  std::size_t n = 0;
  SolverOptions options;
  RhsFn rhs;
  JacobianFn jac;
  EventFn events;
  std::size_t event_count = 0;
  double t = 0.0;

  std::exception_ptr callback_error;   // thrown inside a callback, rethrown after CVode
  std::string last_message;            // CVODE's most recent error text

  void check(int flag, const char* call) {
    if (callback_error) {
      auto e = callback_error;
      callback_error = nullptr;
      std::rethrow_exception(e);
    }
    if (flag < 0) {
      // CVodeGetReturnFlagName hands over a malloc'd string.
      char* name = CVodeGetReturnFlagName(flag);
      std::string msg = std::string(call) + " failed (" + (name ? name : "?") + ")";
      std::free(name);
      if (!last_message.empty()) msg += ": " + last_message;
      last_message.clear();
      throw SolverError(msg);
    }
  }

  static int rhs_trampoline(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->rhs(t, view(y), view_mut(ydot));
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;  // unrecoverable: CVODE stops and we rethrow
    }
  }

  static int jac_trampoline(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* data,
                            N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    try {
      std::vector<double> rowmajor(self->n * self->n, 0.0);
      self->jac(t, view(y), rowmajor);
      for (std::size_t i = 0; i < self->n; ++i)
        for (std::size_t j = 0; j < self->n; ++j)
          SM_ELEMENT_D(J, static_cast<sunindextype>(i), static_cast<sunindextype>(j)) =
              rowmajor[i * self->n + j];
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static int root_trampoline(realtype t, N_Vector y, realtype* gout, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->events(t, view(y), std::span<double>(gout, self->event_count));
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }

  static void error_handler(int /*code*/, const char* module, const char* function, char* msg,
                            void* data) {
    // Keep the text for the exception instead of letting CVODE print to stderr.
    auto* self = static_cast<Impl*>(data);
    self->last_message = std::string(module) + "::" + function + ": " + msg;
  }

  void apply_tolerances() {
    if (options.atol_per_component.empty()) {
      check(CVodeSStolerances(mem.get(), options.rtol, options.atol), "CVodeSStolerances");
    } else {
      atol_vec.reset(N_VNew_Serial(static_cast<sunindextype>(n), ctx.get()));
      for (std::size_t i = 0; i < n; ++i) N_VGetArrayPointer(atol_vec.get())[i] = options.atol_per_component[i];
      check(CVodeSVtolerances(mem.get(), options.rtol, atol_vec.get()), "CVodeSVtolerances");
    }
  }
};

OdeSolver::OdeSolver(std::size_t n, RhsFn rhs, double t0, std::span<const double> y0,
                     SolverOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (n == 0) throw std::invalid_argument("OdeSolver: the system needs at least one state");
  if (y0.size() != n) throw std::invalid_argument("OdeSolver: y0 has the wrong size");
  if (!rhs) throw std::invalid_argument("OdeSolver: no right-hand side");
  options.validate(n);
  Impl& s = *impl_;
  s.n = n;
  s.options = std::move(options);
  s.rhs = std::move(rhs);
  s.t = t0;
  s.ctx = make_context();
  const auto len = static_cast<sunindextype>(n);
  s.y.reset(N_VNew_Serial(len, s.ctx.get()));
  if (!s.y) throw SolverError("N_VNew_Serial failed");
  for (std::size_t i = 0; i < n; ++i) N_VGetArrayPointer(s.y.get())[i] = y0[i];

  const bool bdf = s.options.method == Method::bdf;
  s.mem.reset(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, s.ctx.get()));
  if (!s.mem) throw SolverError("CVodeCreate failed");
  void* mem = s.mem.get();
  s.check(CVodeSetErrHandlerFn(mem, &Impl::error_handler, &s), "CVodeSetErrHandlerFn");
  s.check(CVodeInit(mem, &Impl::rhs_trampoline, t0, s.y.get()), "CVodeInit");
  s.check(CVodeSetUserData(mem, &s), "CVodeSetUserData");
  s.apply_tolerances();
  s.check(CVodeSetMaxNumSteps(mem, s.options.max_steps), "CVodeSetMaxNumSteps");
  if (s.options.max_step > 0) s.check(CVodeSetMaxStep(mem, s.options.max_step), "CVodeSetMaxStep");
  if (s.options.initial_step > 0) s.check(CVodeSetInitStep(mem, s.options.initial_step), "CVodeSetInitStep");
  if (s.options.max_order > 0) s.check(CVodeSetMaxOrd(mem, s.options.max_order), "CVodeSetMaxOrd");

  if (bdf) {
    s.matrix.reset(SUNDenseMatrix(len, len, s.ctx.get()));
    s.linsol.reset(SUNLinSol_Dense(s.y.get(), s.matrix.get(), s.ctx.get()));
    if (!s.matrix || !s.linsol) throw SolverError("dense matrix or linear solver creation failed");
    s.check(CVodeSetLinearSolver(mem, s.linsol.get(), s.matrix.get()), "CVodeSetLinearSolver");
  } else {
    // Adams is for non-stiff problems, where functional iteration converges without a Jacobian.
    s.nonlinsol.reset(SUNNonlinSol_FixedPoint(s.y.get(), 0, s.ctx.get()));
    if (!s.nonlinsol) throw SolverError("SUNNonlinSol_FixedPoint failed");
    s.check(CVodeSetNonlinearSolver(mem, s.nonlinsol.get()), "CVodeSetNonlinearSolver");
  }
}

OdeSolver::~OdeSolver() = default;

std::size_t OdeSolver::size() const { return impl_->n; }
const SolverOptions& OdeSolver::options() const { return impl_->options; }

void OdeSolver::set_jacobian(JacobianFn jac) {
  if (impl_->options.method != Method::bdf)
    throw std::invalid_argument("OdeSolver: a Jacobian is only used by BDF (Newton iteration)");
  impl_->jac = std::move(jac);
  impl_->check(CVodeSetJacFn(impl_->mem.get(), impl_->jac ? &Impl::jac_trampoline : nullptr),
               "CVodeSetJacFn");
}

void OdeSolver::set_events(std::size_t count, EventFn g) {
  if (count > 0 && !g) throw std::invalid_argument("OdeSolver: events without an event function");
  impl_->events = std::move(g);
  impl_->event_count = count;
  impl_->check(CVodeRootInit(impl_->mem.get(), static_cast<int>(count),
                             count > 0 ? &Impl::root_trampoline : nullptr),
               "CVodeRootInit");
}

void OdeSolver::set_stop_time(double t_stop) {
  impl_->check(CVodeSetStopTime(impl_->mem.get(), t_stop), "CVodeSetStopTime");
}

void OdeSolver::clear_stop_time() {
  // SUNDIALS 6.4 has no CVodeClearStopTime; a stop time at infinity never binds.
  impl_->check(CVodeSetStopTime(impl_->mem.get(), INFINITY), "CVodeSetStopTime");
}

void OdeSolver::reinit(double t0, std::span<const double> y0) {
  Impl& s = *impl_;
  if (y0.size() != s.n) throw std::invalid_argument("OdeSolver::reinit: y0 has the wrong size");
  for (std::size_t i = 0; i < s.n; ++i) N_VGetArrayPointer(s.y.get())[i] = y0[i];
  s.t = t0;
  s.check(CVodeReInit(s.mem.get(), t0, s.y.get()), "CVodeReInit");
}

AdvanceResult OdeSolver::advance(double tout) {
  Impl& s = *impl_;
  AdvanceResult r;
  if (tout == s.t) {
    r.t = s.t;
    return r;
  }
  realtype treached = s.t;
  int flag = CVode(s.mem.get(), tout, s.y.get(), &treached, CV_NORMAL);
  s.check(flag, "CVode");
  s.t = treached;
  r.t = treached;
  if (flag == CV_ROOT_RETURN) {
    r.event = true;
    r.events_found.assign(s.event_count, 0);
    s.check(CVodeGetRootInfo(s.mem.get(), r.events_found.data()), "CVodeGetRootInfo");
  }
  return r;
}

std::span<const double> OdeSolver::state() const { return view(impl_->y.get()); }
double OdeSolver::time() const { return impl_->t; }

std::vector<std::vector<double>> OdeSolver::solve_at(std::span<const double> t) {
  std::vector<std::vector<double>> out;
  out.reserve(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k > 0 && !(t[k] >= t[k - 1]))
      throw std::invalid_argument("OdeSolver::solve_at: output points must increase");
    // An event stops CVode early; step on until the output point itself.
    while (advance(t[k]).t != t[k]) {
    }
    auto y = state();
    out.emplace_back(y.begin(), y.end());
  }
  return out;
}

SolverStats OdeSolver::stats() const {
  Impl& s = *impl_;
  void* mem = s.mem.get();
  SolverStats st;
  CVodeGetNumSteps(mem, &st.steps);
  CVodeGetNumRhsEvals(mem, &st.rhs_evals);
  CVodeGetNumErrTestFails(mem, &st.error_test_failures);
  CVodeGetNumNonlinSolvIters(mem, &st.nonlinear_iterations);
  CVodeGetNumNonlinSolvConvFails(mem, &st.nonlinear_convergence_failures);
  if (s.options.method == Method::bdf) {
    CVodeGetNumLinRhsEvals(mem, &st.linear_solver_rhs_evals);
    CVodeGetNumJacEvals(mem, &st.jacobian_evals);
  }
  if (s.event_count > 0) CVodeGetNumGEvals(mem, &st.event_function_evals);
  CVodeGetLastOrder(mem, &st.last_order);
  realtype h = 0;
  CVodeGetLastStep(mem, &h);
  st.last_step = h;
  return st;
}

}  // namespace hscell::continuum
