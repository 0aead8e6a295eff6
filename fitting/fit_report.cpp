#include "fitting/fit_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hscell::fitting {
namespace {

// nlohmann writes NaN and infinities as null; say so explicitly for AIC of an exact fit.
nlohmann::ordered_json number_or_null(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

nlohmann::ordered_json to_json(const FitOutcome& o, const Model& m, const FitData& d) {
  using json = nlohmann::ordered_json;
  json j;
  j["model"] = m.name;
  j["formula"] = m.formula;
  j["x"] = d.x_name;
  j["y"] = d.y_name;
  j["yerr"] = d.has_errors() ? json(d.yerr_name.empty() ? d.y_name + " error" : d.yerr_name) : json();
  j["n"] = d.size();
  j["param_names"] = m.parameters;
  const FitResult* r = o.result ? &*o.result : nullptr;
  json params = json::object(), stderrs = json::object(), cov = json::array(), start = json::object();
  for (std::size_t a = 0; a < m.size(); ++a) start[m.parameters[a]] = o.start[a];
  if (r) {
    for (std::size_t a = 0; a < m.size(); ++a) {
      params[m.parameters[a]] = r->values[a];
      stderrs[m.parameters[a]] = r->standard_errors[a];
      json row = json::array();
      for (std::size_t b = 0; b < m.size(); ++b) row.push_back(r->covariance[a * m.size() + b]);
      cov.push_back(row);
    }
  }
  j["params"] = r ? params : json();
  j["stderr"] = r ? stderrs : json();
  j["covariance"] = r ? cov : json();
  j["chi2"] = r ? json(r->chi2) : json();
  j["dof"] = d.size() - m.size();
  j["reduced_chi2"] = r ? number_or_null(r->chi2 / static_cast<double>(r->dof)) : json();
  j["errors_scaled"] = !d.has_errors();
  j["aic"] = r ? number_or_null(r->aic) : json();
  j["aicc"] = (r && r->aicc) ? number_or_null(*r->aicc) : json();
  j["converged"] = r != nullptr;
  j["iterations"] = o.solver.iterations;
  j["stop_reason"] = o.solver.stop_reason;
  j["start"] = start;
  j["warnings"] = r ? json(r->warnings) : json::array();
  j["failure"] = r ? json() : json(o.failure);
  return j;
}

std::string format_report(const FitOutcome& o, const Model& m, const FitData& d, const std::string& source) {
  std::ostringstream s;
  s << "hscell fit " << m.name << ": " << d.y_name << " against " << d.x_name << ", " << d.size() << " points from "
    << source << "\n";
  s << "  law: " << m.formula << "\n";
  if (!o.result) {
    s << "  FAILED: " << o.failure << "\n";
    s << "  solver: " << o.solver.brief_report() << "\n";
    return s.str();
  }
  const FitResult& r = *o.result;
  std::size_t w = 9;
  for (const auto& p : m.parameters) w = std::max(w, p.size());
  s << "\n  " << std::string(w - 9, ' ') << "parameter          value     std. error\n";
  for (std::size_t j = 0; j < m.size(); ++j) {
    s << "  " << std::string(w - m.parameters[j].size(), ' ') << m.parameters[j] << "  " << fmt("%13.7g", r.values[j])
      << "  " << fmt("%13.4g", r.standard_errors[j]) << "\n";
  }
  s << "\n  chi2 = " << fmt("%.6g", r.chi2) << "   dof = " << r.dof
    << "   chi2/dof = " << fmt("%.4g", r.chi2 / static_cast<double>(r.dof)) << "   AIC = " << fmt("%.6g", r.aic);
  if (r.aicc) s << "   AICc = " << fmt("%.6g", *r.aicc);
  s << "\n  errors: "
    << (r.errors_scaled ? "from the scatter (covariance scaled by chi2/dof; no --yerr)"
                        : "from the given y errors" + (d.yerr_name.empty() ? std::string() : " (" + d.yerr_name + ")") +
                              ", covariance not scaled")
    << "\n";
  if (m.size() > 1) {
    s << "  correlations:";
    for (std::size_t a = 0; a < m.size(); ++a)
      for (std::size_t b = a + 1; b < m.size(); ++b)
        s << " " << m.parameters[a] << "/" << m.parameters[b] << " " << fmt("%.3f", r.correlation(a, b));
    s << "\n";
  }
  s << "  solver: " << o.solver.brief_report() << "\n";
  for (const auto& warn : r.warnings) s << "  warning: " << warn << "\n";
  return s.str();
}

CsvTable curve_table(const Model& m, const FitResult& r, const FitData& d, std::size_t points) {
  auto [lo, hi] = std::minmax_element(d.x.begin(), d.x.end());
  CsvTable t({d.x_name, d.y_name, d.y_name + "_stderr"});
  points = std::max<std::size_t>(points, 2);
  for (std::size_t i = 0; i < points; ++i) {
    double x = *lo + (*hi - *lo) * static_cast<double>(i) / static_cast<double>(points - 1);
    Prediction p = predict(m, r, x);
    t.add_row({x, p.y, p.standard_error});
  }
  return t;
}

}  // namespace hscell::fitting
