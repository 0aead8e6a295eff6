#include "fitting/fit.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "fitting/bound_transform.hpp"

namespace hscell::fitting {
namespace {

std::vector<double> external(const Model& m, std::span<const double> u) {
  std::vector<double> p(u.size());
  for (std::size_t j = 0; j < u.size(); ++j) p[j] = to_external(m.bounds[j], u[j]);
  return p;
}

// Weighted Jacobian in the physical parameters: d r_i / d p_j with r_i = (y(x_i) - y_i) / yerr_i.
std::vector<double> physical_jacobian(const Model& m, const FitData& d, std::span<const double> p) {
  const std::size_t n = d.size(), k = m.size();
  std::vector<double> J(n * k);
  for (std::size_t i = 0; i < n; ++i) {
    m.gradient(d.x[i], p, std::span<double>(J.data() + i * k, k));
    for (std::size_t j = 0; j < k; ++j) J[i * k + j] *= d.weight(i);
  }
  return J;
}

double chi2_at(const Model& m, const FitData& d, std::span<const double> p) {
  double c = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    double r = (m.value(d.x[i], p) - d.y[i]) * d.weight(i);
    c += r * r;
  }
  return c;
}

void add_information_criteria(FitResult& r, const FitData& d, std::size_t k) {
  const double n = static_cast<double>(d.size());
  double minus2lnL;
  double K;
  if (d.has_errors()) {
    minus2lnL = r.chi2;
    for (double e : d.yerr) minus2lnL += std::log(2.0 * std::numbers::pi * e * e);
    K = static_cast<double>(k);
  } else {
    minus2lnL = n * (std::log(2.0 * std::numbers::pi * r.chi2 / n) + 1.0);
    K = static_cast<double>(k + 1);
  }
  r.aic = minus2lnL + 2.0 * K;
  if (n - K - 1.0 > 0.0) r.aicc = r.aic + 2.0 * K * (K + 1.0) / (n - K - 1.0);
}

// A parameter pressed against a bound: for an open bound (a decay length that must stay > 0)
// the minimum lies outside the model's domain, which is a failed fit; for a closed one (a layer
// depth that may vanish) the fit is fine but the parameter's error bar is not.
std::string bound_message(const Model& m, std::span<const double> values, bool& open_bound_hit) {
  std::string msg;
  open_bound_hit = false;
  for (std::size_t j = 0; j < m.size(); ++j) {
    const Bound& b = m.bounds[j];
    double v = values[j];
    double scale = std::max(1.0, std::abs(v));
    bool at_lower = std::isfinite(b.lower) && v - b.lower <= 1e-6 * scale;
    bool at_upper = std::isfinite(b.upper) && b.upper - v <= 1e-6 * scale;
    if (!at_lower && !at_upper) continue;
    std::ostringstream s;
    s << m.parameters[j] << " ran to its bound " << (at_lower ? b.lower : b.upper);
    if (at_lower && b.closed_lower) {
      s << " (allowed): the minimum is constrained and its standard error is not meaningful";
    } else {
      s << ": the law has no minimum inside its domain for these data";
      open_bound_hit = true;
    }
    msg += (msg.empty() ? "" : "; ") + s.str();
  }
  return msg;
}

void add_warnings(FitResult& r, const Model& m) {
  const std::size_t k = m.size();
  bool open_hit = false;
  std::string at_bound = bound_message(m, r.values, open_hit);
  if (!at_bound.empty()) r.warnings.push_back(at_bound);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      double c = r.correlation(i, j);
      if (std::abs(c) > 0.999) {
        std::ostringstream s;
        s << m.parameters[i] << " and " << m.parameters[j] << " are correlated at " << c
          << ": the data barely separate them";
        r.warnings.push_back(s.str());
      }
    }
}

}  // namespace

double FitResult::correlation(std::size_t i, std::size_t j) const {
  const std::size_t k = values.size();
  return covariance[i * k + j] / std::sqrt(covariance[i * k + i] * covariance[j * k + j]);
}

double FitOutcome::value(const std::string& parameter) const {
  if (!result) throw std::logic_error("fit of " + model + " failed: " + failure);
  for (std::size_t j = 0; j < parameters.size(); ++j)
    if (parameters[j] == parameter) return result->values[j];
  throw std::out_of_range("model " + model + " has no parameter '" + parameter + "'");
}

double FitOutcome::standard_error(const std::string& parameter) const {
  if (!result) throw std::logic_error("fit of " + model + " failed: " + failure);
  for (std::size_t j = 0; j < parameters.size(); ++j)
    if (parameters[j] == parameter) return result->standard_errors[j];
  throw std::out_of_range("model " + model + " has no parameter '" + parameter + "'");
}

FitOutcome fit(const Model& m, const FitData& d, const FitOptions& options) {
  const std::size_t k = m.size(), n = d.size();
  if (m.bounds.size() != k || !m.value || !m.gradient) throw std::invalid_argument("model " + m.name + " is incomplete");
  validate(d, k);
  if (m.check_domain) m.check_domain(d);

  FitOutcome out;
  out.model = m.name;
  out.parameters = m.parameters;
  out.start = options.start.empty() ? m.initial_guess(d) : options.start;
  if (out.start.size() != k) throw std::invalid_argument("start has " + std::to_string(out.start.size()) + " values for " + std::to_string(k) + " parameters");
  std::vector<double> u0(k);
  for (std::size_t j = 0; j < k; ++j) {
    if (!std::isfinite(out.start[j]) || !m.bounds[j].contains(out.start[j])) {
      if (!options.start.empty()) throw std::invalid_argument("start value of " + m.parameters[j] + " is outside its bounds");
      // The guess is a heuristic of the data; on data it cannot read it says so, not aborts.
      std::ostringstream msg;
      msg << "no starting guess from these data: the guess of " << m.parameters[j] << " is " << out.start[j]
          << ", outside the law's domain; give a start";
      out.failure = msg.str();
      return out;
    }
    u0[j] = to_internal(m.bounds[j], out.start[j]);
  }

  // Without y errors the residuals are in the data's units, and GSL's gradient test (absolute
  // below a cost of 1) would stop early on data of small magnitude; the solver therefore sees
  // them divided by the RMS of y, which moves neither the minimum nor the scaled errors.
  double solver_scale = 1.0;
  if (!d.has_errors()) {
    double ss = 0.0;
    for (double v : d.y) ss += v * v;
    double rms = std::sqrt(ss / static_cast<double>(n));
    if (rms > 0.0 && std::isfinite(rms)) solver_scale = 1.0 / rms;
  }
  LeastSquaresProblem problem;
  problem.residuals = n;
  problem.parameters = k;
  problem.evaluate = [&](std::span<const double> u, std::span<double> r) {
    std::vector<double> p = external(m, u);
    for (std::size_t i = 0; i < n; ++i) r[i] = (m.value(d.x[i], p) - d.y[i]) * d.weight(i) * solver_scale;
  };
  problem.jacobian = [&](std::span<const double> u, std::span<double> J) {
    std::vector<double> p = external(m, u);
    std::vector<double> grad(k), dpdu(k);
    for (std::size_t j = 0; j < k; ++j) dpdu[j] = external_derivative(m.bounds[j], u[j]);
    for (std::size_t i = 0; i < n; ++i) {
      m.gradient(d.x[i], p, grad);
      for (std::size_t j = 0; j < k; ++j) J[i * k + j] = grad[j] * d.weight(i) * solver_scale * dpdu[j];
    }
  };

  // Data of extreme magnitude (|y| near the double range, or a y error near zero) can make
  // the law or its weighted residual overflow although every value is finite: that is a fit
  // that cannot start, said with the point that does it, not an error of the solver.
  {
    std::vector<double> r0(n);
    problem.evaluate(u0, r0);
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(r0[i])) {
        std::ostringstream msg;
        msg << "the law cannot be evaluated at its starting guess: the weighted residual at point " << i + 1 << " ("
            << d.x_name << " = " << d.x[i] << ", " << d.y_name << " = " << d.y[i]
            << ") is not finite; rescale the data or give a start";
        out.failure = msg.str();
        return out;
      }
  }
  NlinearSolver solver(n, k, options.solver);
  out.solver = solver.solve(problem, u0);
  // Report costs as chi2 in the data's units, not in the solver's scaled ones.
  out.solver.initial_cost /= solver_scale * solver_scale;
  out.solver.final_cost /= solver_scale * solver_scale;
  auto hint = [&](std::span<const double> p) { return m.explain ? m.explain(d, p) : std::string(); };
  if (!out.solver.converged) {
    const std::vector<double> last = external(m, out.solver.parameters);
    std::ostringstream msg;
    msg << "the fit did not converge: " << out.solver.stop_reason << "; it stopped at";
    for (std::size_t j = 0; j < k; ++j) msg << (j ? ", " : " ") << m.parameters[j] << " = " << last[j];
    if (const std::string h = hint(last); !h.empty()) msg << ": " << h;
    out.failure = msg.str();
    return out;
  }

  FitResult r;
  r.values = external(m, out.solver.parameters);
  out.solver.parameters = r.values;
  bool open_hit = false;
  std::string at_bound = bound_message(m, r.values, open_hit);
  if (open_hit) {
    out.failure = "the fit ran out of the law's domain: " + at_bound;
    if (const std::string h = hint(r.values); !h.empty()) out.failure += "; " + h;
    return out;
  }
  r.n = n;
  r.dof = n - k;
  r.chi2 = chi2_at(m, d, r.values);
  r.errors_scaled = !d.has_errors();
  std::vector<double> J = physical_jacobian(m, d, r.values);
  r.covariance = inverse_normal_matrix(J, n, k);
  if (r.covariance.empty()) {
    out.failure = "the data do not determine every parameter (the Jacobian at the solution is singular)";
    return out;
  }
  if (r.errors_scaled) {
    // dof > 0 here: validate() refuses n == k without y errors.
    double s2 = r.chi2 / static_cast<double>(r.dof);
    for (double& c : r.covariance) c *= s2;
  }
  r.standard_errors.resize(k);
  for (std::size_t j = 0; j < k; ++j) r.standard_errors[j] = std::sqrt(r.covariance[j * k + j]);
  add_information_criteria(r, d, k);
  add_warnings(r, m);
  if (const std::string h = hint(r.values); !h.empty()) r.warnings.push_back(h);
  out.result = std::move(r);
  return out;
}

Prediction predict(const Model& m, const FitResult& r, double x) {
  const std::size_t k = m.size();
  std::vector<double> g(k);
  m.gradient(x, r.values, g);
  double var = 0.0;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) var += g[i] * r.covariance[i * k + j] * g[j];
  return {m.value(x, r.values), std::sqrt(std::max(var, 0.0))};
}

}  // namespace hscell::fitting
