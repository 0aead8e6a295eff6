#include "fitting/nlinear_solver.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/input_error.hpp"

namespace hscell::fitting {
namespace {

struct VectorDeleter {
  void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct PermutationDeleter {
  void operator()(gsl_permutation* p) const { gsl_permutation_free(p); }
};
using PermutationPtr = std::unique_ptr<gsl_permutation, PermutationDeleter>;
using VectorPtr = std::unique_ptr<gsl_vector, VectorDeleter>;
using MatrixPtr = std::unique_ptr<gsl_matrix, MatrixDeleter>;
using WorkspacePtr = std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter>;

VectorPtr make_vector(std::size_t n) {
  VectorPtr v(gsl_vector_alloc(n));
  if (!v) throw std::bad_alloc();
  return v;
}
MatrixPtr make_matrix(std::size_t n, std::size_t p) {
  MatrixPtr m(gsl_matrix_alloc(n, p));
  if (!m) throw std::bad_alloc();
  return m;
}

const gsl_multifit_nlinear_trs* gsl_trs(TrustRegion t) {
  switch (t) {
    case TrustRegion::LevenbergMarquardt: return gsl_multifit_nlinear_trs_lm;
    case TrustRegion::LevenbergMarquardtGeodesic: return gsl_multifit_nlinear_trs_lmaccel;
    case TrustRegion::Dogleg: return gsl_multifit_nlinear_trs_dogleg;
    case TrustRegion::DoubleDogleg: return gsl_multifit_nlinear_trs_ddogleg;
    case TrustRegion::Subspace2D: return gsl_multifit_nlinear_trs_subspace2D;
  }
  throw std::logic_error("unknown trust region");
}
const gsl_multifit_nlinear_scale* gsl_scale(Scaling s) {
  switch (s) {
    case Scaling::More: return gsl_multifit_nlinear_scale_more;
    case Scaling::Levenberg: return gsl_multifit_nlinear_scale_levenberg;
    case Scaling::Marquardt: return gsl_multifit_nlinear_scale_marquardt;
  }
  throw std::logic_error("unknown scaling");
}
const gsl_multifit_nlinear_solver* gsl_solver(LinearSolver s) {
  switch (s) {
    case LinearSolver::QR: return gsl_multifit_nlinear_solver_qr;
    case LinearSolver::Cholesky: return gsl_multifit_nlinear_solver_cholesky;
    case LinearSolver::SVD: return gsl_multifit_nlinear_solver_svd;
  }
  throw std::logic_error("unknown linear solver");
}

// What GSL's C callbacks see: the problem, plus a place to park a C++ exception, since one
// must never unwind through GSL's C frames.
struct CallbackContext {
  const LeastSquaresProblem* problem;
  std::exception_ptr error;
  std::size_t f_evals = 0;
  std::size_t df_evals = 0;
};

int f_callback(const gsl_vector* x, void* params, gsl_vector* f) {
  auto* ctx = static_cast<CallbackContext*>(params);
  try {
    ++ctx->f_evals;
    std::span<const double> p(x->data, x->size);
    std::span<double> r(f->data, f->size);
    ctx->problem->evaluate(p, r);
    // GSL's step test is "rho <= 0 rejects"; a NaN rho would be accepted, so a trial point
    // where the model is not finite is made infinitely bad instead (rejected, radius shrinks).
    for (double& v : r)
      if (!std::isfinite(v)) v = std::numeric_limits<double>::infinity();
    return GSL_SUCCESS;
  } catch (...) {
    ctx->error = std::current_exception();
    return GSL_EBADFUNC;
  }
}

int df_callback(const gsl_vector* x, void* params, gsl_matrix* J) {
  auto* ctx = static_cast<CallbackContext*>(params);
  try {
    ++ctx->df_evals;
    std::span<const double> p(x->data, x->size);
    // gsl_matrix rows are contiguous with stride tda; the solver allocates J with tda == p.
    if (J->tda != J->size2) throw std::logic_error("unexpected Jacobian layout");
    std::span<double> jac(J->data, J->size1 * J->size2);
    ctx->problem->jacobian(p, jac);
    return GSL_SUCCESS;
  } catch (...) {
    ctx->error = std::current_exception();
    return GSL_EBADFUNC;
  }
}

double sum_of_squares(std::span<const double> r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

// The trust region accepts a step only when the cost drops, but within ~1e-8 of the minimum
// the drop is below the rounding of the cost, so it stops a few digits short. Gauss-Newton
// steps dx = -J^+ r aim at J^T r = 0 instead and converge quadratically there; they are taken
// only while they are small (the trust region has already brought x into GN's basin) and do
// not make the cost meaningfully worse. Returns the number of steps taken; `last_step` is the
// relative size of the last Gauss-Newton step computed (taken or not).
std::size_t polish_gauss_newton(const LeastSquaresProblem& prob, std::vector<double>& x, std::size_t& f_evals,
                                std::size_t& df_evals, double& last_step) {
  last_step = std::numeric_limits<double>::infinity();
  const std::size_t n = prob.residuals, p = prob.parameters;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  MatrixPtr J = make_matrix(n, p);
  VectorPtr r = make_vector(n), dx = make_vector(p), tau = make_vector(std::min(n, p)), norm = make_vector(p),
            res = make_vector(n);
  PermutationPtr perm(gsl_permutation_alloc(p));
  if (!perm) throw std::bad_alloc();
  std::vector<double> rv(n), jv(n * p), trial(p), rt(n);
  prob.evaluate(x, rv);
  ++f_evals;
  double cost = sum_of_squares(rv);
  std::size_t steps = 0;
  for (int k = 0; k < 20; ++k) {
    prob.jacobian(x, jv);
    ++df_evals;
    for (std::size_t i = 0; i < n; ++i) {
      gsl_vector_set(r.get(), i, -rv[i]);
      for (std::size_t j = 0; j < p; ++j) gsl_matrix_set(J.get(), i, j, jv[i * p + j]);
    }
    int signum = 0;
    if (gsl_linalg_QRPT_decomp(J.get(), tau.get(), perm.get(), &signum, norm.get()) != GSL_SUCCESS) break;
    if (gsl_linalg_QRPT_lssolve(J.get(), tau.get(), perm.get(), r.get(), dx.get(), res.get()) != GSL_SUCCESS) break;
    double rel = 0.0;
    for (std::size_t j = 0; j < p; ++j) {
      double d = gsl_vector_get(dx.get(), j);
      if (!std::isfinite(d)) {
        last_step = std::numeric_limits<double>::infinity();
        return steps;
      }
      trial[j] = x[j] + d;
      double scale = std::max(std::abs(x[j]), std::abs(trial[j]));
      if (scale > 0.0) rel = std::max(rel, std::abs(d) / scale);
    }
    last_step = rel;
    if (rel > 1e-6) break;  // not in the quadratic basin: leave x where the trust region put it
    prob.evaluate(trial, rt);
    ++f_evals;
    double c = sum_of_squares(rt);
    if (!std::isfinite(c) || c > cost * (1.0 + 64 * eps * static_cast<double>(n))) break;
    x = trial;
    rv = rt;
    cost = std::min(cost, c);
    ++steps;
    if (rel <= 4 * eps) break;
  }
  return steps;
}

}  // namespace

void SolverOptions::validate() const {
  auto positive_or_zero = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string("SolverOptions.") + name + " must be finite and >= 0");
  };
  positive_or_zero(xtol, "xtol");
  positive_or_zero(gtol, "gtol");
  positive_or_zero(ftol, "ftol");
  if (max_iterations == 0) throw std::invalid_argument("SolverOptions.max_iterations must be > 0");
  if (!(avmax > 0.0)) throw std::invalid_argument("SolverOptions.avmax must be > 0");
}

const char* to_string(TrustRegion t) {
  switch (t) {
    case TrustRegion::LevenbergMarquardt: return "lm";
    case TrustRegion::LevenbergMarquardtGeodesic: return "lmaccel";
    case TrustRegion::Dogleg: return "dogleg";
    case TrustRegion::DoubleDogleg: return "ddogleg";
    case TrustRegion::Subspace2D: return "subspace2D";
  }
  return "?";
}

TrustRegion parse_trust_region(const std::string& name) {
  for (auto t : {TrustRegion::LevenbergMarquardt, TrustRegion::LevenbergMarquardtGeodesic, TrustRegion::Dogleg,
                 TrustRegion::DoubleDogleg, TrustRegion::Subspace2D})
    if (name == to_string(t)) return t;
  throw InputError("unknown method '" + name + "'; methods are: lm, lmaccel, dogleg, ddogleg, subspace2D");
}

std::string SolverSummary::brief_report() const {
  std::ostringstream s;
  s << (converged ? "converged" : "did NOT converge") << " (" << stop_reason << ") after " << iterations
    << " iterations, " << residual_evaluations << " residual and " << jacobian_evaluations
    << " Jacobian evaluations; cost " << initial_cost << " -> " << final_cost;
  return s.str();
}

struct NlinearSolver::Impl {
  std::size_t n, p;
  SolverOptions options;
  WorkspacePtr workspace;
  VectorPtr x0;
};

NlinearSolver::NlinearSolver(std::size_t n, std::size_t p, SolverOptions options) {
  options.validate();
  if (p == 0) throw std::invalid_argument("NlinearSolver: no parameters");
  if (n < p) throw std::invalid_argument("NlinearSolver: fewer residuals than parameters");
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = gsl_trs(options.trust_region);
  params.scale = gsl_scale(options.scaling);
  params.solver = gsl_solver(options.linear_solver);
  params.avmax = options.avmax;
  // Geodesic acceleration needs second directional derivatives; GSL estimates them by finite
  // differences of the residuals (fvv = NULL), which is all the acceleration needs.
  WorkspacePtr w(gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p));
  if (!w) throw std::bad_alloc();
  impl_ = std::make_unique<Impl>(Impl{n, p, options, std::move(w), make_vector(p)});
}

NlinearSolver::~NlinearSolver() = default;
NlinearSolver::NlinearSolver(NlinearSolver&&) noexcept = default;
NlinearSolver& NlinearSolver::operator=(NlinearSolver&&) noexcept = default;

SolverSummary NlinearSolver::solve(const LeastSquaresProblem& problem, std::span<const double> start) {
  Impl& s = *impl_;
  if (problem.residuals != s.n || problem.parameters != s.p || start.size() != s.p)
    throw std::invalid_argument("NlinearSolver::solve: problem size does not match the workspace");
  if (!problem.evaluate || !problem.jacobian) throw std::invalid_argument("NlinearSolver::solve: missing callback");

  SolverSummary summary;
  {
    std::vector<double> r0(s.n);
    problem.evaluate(start, r0);
    for (double v : r0)
      if (!std::isfinite(v)) throw std::invalid_argument("residuals are not finite at the starting point");
    summary.initial_cost = sum_of_squares(r0);
  }

  CallbackContext ctx{&problem, nullptr};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = f_callback;
  fdf.df = df_callback;
  fdf.fvv = nullptr;
  fdf.n = s.n;
  fdf.p = s.p;
  fdf.params = &ctx;

  const SolverOptions& o = s.options;
  for (std::size_t j = 0; j < s.p; ++j) gsl_vector_set(s.x0.get(), j, start[j]);
  int status = gsl_multifit_nlinear_init(s.x0.get(), &fdf, s.workspace.get());
  if (ctx.error) std::rethrow_exception(ctx.error);
  if (status != GSL_SUCCESS) throw std::runtime_error(std::string("gsl_multifit_nlinear_init: ") + gsl_strerror(status));
  int info = 0;
  status = gsl_multifit_nlinear_driver(o.max_iterations, o.xtol, o.gtol, o.ftol, nullptr, nullptr, &info,
                                       s.workspace.get());
  if (ctx.error) std::rethrow_exception(ctx.error);
  summary.iterations = gsl_multifit_nlinear_niter(s.workspace.get());
  const gsl_vector* x = gsl_multifit_nlinear_position(s.workspace.get());
  summary.parameters.assign(x->data, x->data + s.p);
  double last_step = 0.0;
  bool at_start_minimum = false;
  if (status == GSL_SUCCESS && o.polish) {
    summary.polish_steps = polish_gauss_newton(problem, summary.parameters, ctx.f_evals, ctx.df_evals, last_step);
  } else if (status == GSL_EMAXITER && info == GSL_ENOPROG) {
    // No trust-region step from the start lowers the cost: either the start is hopeless or it
    // already is the minimum (an exact guess on exact data). Gauss-Newton tells them apart: at a
    // minimum its step vanishes.
    summary.polish_steps = polish_gauss_newton(problem, summary.parameters, ctx.f_evals, ctx.df_evals, last_step);
    at_start_minimum = last_step <= 1e-10;
  }

  summary.residual_evaluations = ctx.f_evals;
  summary.jacobian_evaluations = ctx.df_evals;
  {
    std::vector<double> r(s.n);
    problem.evaluate(summary.parameters, r);
    summary.final_cost = sum_of_squares(r);
  }
  double rcond = 0.0;
  if (gsl_multifit_nlinear_rcond(&rcond, s.workspace.get()) == GSL_SUCCESS) summary.rcond = rcond;

  if (at_start_minimum) {
    summary.converged = true;
    summary.stop_reason = "the start is already the minimum";
  } else if (status == GSL_SUCCESS) {
    summary.converged = true;
    summary.stop_reason = info == 1 ? "small step" : info == 2 ? "small gradient" : "small change in cost";
  } else if (status == GSL_EMAXITER && info == GSL_ENOPROG) {
    summary.stop_reason = "no step from the start reduces the cost";
  } else if (status == GSL_EMAXITER) {
    summary.stop_reason = "iteration limit (" + std::to_string(o.max_iterations) + ") reached";
  } else {
    summary.stop_reason = std::string("GSL: ") + gsl_strerror(status);
  }
  for (double v : summary.parameters)
    if (!std::isfinite(v)) {
      summary.converged = false;
      summary.stop_reason = "parameters became non-finite";
    }
  return summary;
}

std::vector<double> inverse_normal_matrix(std::span<const double> jacobian, std::size_t n, std::size_t p) {
  if (jacobian.size() != n * p || n < p || p == 0) throw std::invalid_argument("inverse_normal_matrix: bad sizes");
  // Columns scaled to unit norm first, so the rank test below measures dependence between
  // parameters and not the units they happen to be in.
  std::vector<double> scale(p, 0.0);
  for (std::size_t j = 0; j < p; ++j) {
    for (std::size_t i = 0; i < n; ++i) scale[j] += jacobian[i * p + j] * jacobian[i * p + j];
    scale[j] = std::sqrt(scale[j]);
    if (!(scale[j] > 0.0) || !std::isfinite(scale[j])) return {};  // a parameter the data do not see
  }
  MatrixPtr J = make_matrix(n, p);
  MatrixPtr C = make_matrix(p, p);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < p; ++j) gsl_matrix_set(J.get(), i, j, jacobian[i * p + j] / scale[j]);
  // A scaled column whose pivot falls below kRankTol of the largest is dependent on the others
  // to within what double precision can separate: GSL zeroes its variance and we refuse.
  constexpr double kRankTol = 1e-11;
  int status = gsl_multifit_nlinear_covar(J.get(), kRankTol, C.get());
  if (status != GSL_SUCCESS) return {};
  std::vector<double> out(p * p);
  for (std::size_t i = 0; i < p; ++i)
    for (std::size_t j = 0; j < p; ++j) out[i * p + j] = gsl_matrix_get(C.get(), i, j) / (scale[i] * scale[j]);
  for (std::size_t i = 0; i < p; ++i)
    if (!(out[i * p + i] > 0.0) || !std::isfinite(out[i * p + i])) return {};
  return out;
}

}  // namespace hscell::fitting
