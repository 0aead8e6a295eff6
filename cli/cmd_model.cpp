// hscell model MODEL: continuum predictions (continuum/) written as CSV under the DEM's names.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <algorithm>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "common/csv_table.hpp"
#include "common/did_you_mean.hpp"
#include "common/input_error.hpp"
#include "common/output_path.hpp"
#include "continuum/dem_run.hpp"
#include "continuum/depth_profile.hpp"
#include "continuum/heap_model.hpp"
#include "continuum/kappa_table.hpp"
#include "continuum/model_tables.hpp"
#include "continuum/parameters.hpp"

namespace hscell::cli {
namespace {

namespace fs = std::filesystem;
namespace hc = hscell::continuum;
constexpr double pi = 3.141592653589793;

// Mass per d^3 of a packing of grains of mass 1 and diameter 1.
double bulk_density(double packing_fraction) { return packing_fraction * 6.0 / pi; }

// Everything the flags hold; the callback reads it after parsing.
struct ModelArgs {
  std::string model;
  double kappa = 0.5, mu_w = 0.5, rho = 0, packing = 0.6, g = 1.0;
  double depth = 0;
  int points = 101;
  double a = 0, b = 0;                    // column
  double w = 6.0, length = 0;             // slab
  int spacers = 0;
  double z0 = 0;                          // hydrostatic layer
  double theta_deg = 0;                   // heap
  std::vector<double> N;
  double n_max = 40000;
  std::string from_run;
  bool calibrate_kappa = false;
  std::string kappa_table;
  std::string method = "bdf";
  double rtol = 1e-10, atol = 0;
  bool atol_given = false;
  std::string out;
  bool quiet = false;
};

const std::vector<std::string> models = {"column", "slab", "hydrostatic", "heap"};

// Flags that only some models read: giving one to another model is an error, not a no-op.
struct ModelFlag {
  const char* flag;
  std::vector<std::string> models;
};
const std::vector<ModelFlag> model_flags = {
    {"--a", {"column"}},
    {"--b", {"column"}},
    {"--w", {"slab", "hydrostatic", "heap"}},
    {"--length", {"slab", "hydrostatic"}},
    {"--spacers", {"slab", "hydrostatic"}},
    {"--z0", {"hydrostatic", "heap"}},
    {"--depth", {"column", "slab", "hydrostatic"}},
    {"--theta", {"heap"}},
    {"--N", {"heap"}},
    {"--n-max", {"heap"}},
    {"--from-run", {"slab", "hydrostatic", "heap"}},
    {"--calibrate-kappa", {"heap"}},
};

void check_flags_apply(const CLI::App& sub, const std::string& model) {
  for (const auto& f : model_flags) {
    if (sub.count(f.flag) == 0) continue;
    bool ok = false;
    for (const auto& m : f.models) ok = ok || m == model;
    if (!ok) {
      std::string list;
      for (const auto& m : f.models) list += (list.empty() ? "" : ", ") + m;
      throw_input_error(f.flag, "does not apply to model '" + model + "' (only to " + list + ")");
    }
  }
}

constexpr double kMaxAtolFraction = 1e-3;
// Friction coefficients and stress ratios are of order one; past this a value is a typo, and
// --mu_w 1e308 ended in a solver failure (exit 1) instead of a message.
constexpr double kMaxCoefficient = 100.0;
constexpr int kMaxPoints = 1000000;
// Lengths, densities, gravity and grain numbers: products of a few of them make the stresses, so
// each stays well inside the range of a double (--rho 1e308 overflowed to a solver failure).
constexpr double kMaxMagnitude = 1e100, kMinMagnitude = 1e-100;

void in_magnitude_range(const std::string& flag, double v) {
  hc::require_positive(flag, v);
  if (!(v >= kMinMagnitude && v <= kMaxMagnitude))
    throw_input_error(flag, "must be between " + format_double(kMinMagnitude) + " and " + format_double(kMaxMagnitude) + ", got " +
                                format_double(v));
}

// The flags every model reads, checked before any work as scene keys are.
void check_common_args(const CLI::App& sub, const ModelArgs& a) {
  if (!a.out.empty()) check_output_file(a.out, "--out");
  if (a.points < 1 || a.points > kMaxPoints)
    throw_input_error("--points", "must be between 1 and " + std::to_string(kMaxPoints) + ", got " + std::to_string(a.points));
  for (const auto& [flag, v] : {std::pair{"--mu_w", a.mu_w}, std::pair{"--kappa", a.kappa}})
    if (sub.count(flag) && !(v >= 0.0 && v <= kMaxCoefficient))
      throw_input_error(flag, "must be between 0 and " + format_double(kMaxCoefficient) + ", got " + format_double(v));
  for (const auto& [flag, v] : {std::pair{"--rho", a.rho}, std::pair{"--g", a.g}, std::pair{"--depth", a.depth},
                                std::pair{"--w", a.w}, std::pair{"--a", a.a}, std::pair{"--b", a.b},
                                std::pair{"--length", a.length}, std::pair{"--n-max", a.n_max}})
    if (sub.count(flag)) in_magnitude_range(flag, v);
  if (sub.count("--z0")) {
    hc::require_non_negative("--z0", a.z0);
    if (a.z0 > kMaxMagnitude) throw_input_error("--z0", "must be at most " + format_double(kMaxMagnitude) + ", got " + format_double(a.z0));
  }
  for (double n : a.N) in_magnitude_range("--N", n);
}

hc::SolverOptions solver_options(const ModelArgs& a, double stress_scale) {
  hc::SolverOptions opt;
  if (a.method == "bdf") opt.method = hc::Method::bdf;
  else if (a.method == "adams") opt.method = hc::Method::adams;
  else throw_input_error("--method", "must be bdf or adams, got '" + a.method + "'" +
                                          did_you_mean(a.method, {"bdf", "adams"}));
  if (!(a.rtol >= 1e-15 && a.rtol < 1.0)) throw_input_error("--rtol", "must be in [1e-15, 1), got " + format_double(a.rtol));
  opt.rtol = a.rtol;
  // An atol as large as the stresses lets the solver step over the whole profile: at 1e300 it
  // came out 13% wrong with exit 0.
  // What the flags' ranges cannot catch alone: their product overflowing or vanishing.
  if (!(std::isfinite(stress_scale) && stress_scale > 0.0))
    throw_input_error("model", "the stress scale rho g min(l, depth) is " + format_double(stress_scale) +
                                   ": --rho, --g, --w, --depth or the pile's size are out of range together");
  if (a.atol_given && !(a.atol > 0.0 && a.atol <= kMaxAtolFraction * stress_scale))
    throw_input_error("--atol", "must be positive and at most " + format_double(kMaxAtolFraction) +
                                    " of the model's stress scale (" + format_double(stress_scale) + "), got " +
                                    format_double(a.atol));
  // Default atol: a thousandth of rtol on the model's stress scale, so relative accuracy holds
  // down to small stresses near the free surface without chasing zero.
  opt.atol = a.atol_given ? a.atol : 1e-3 * a.rtol * stress_scale;
  return opt;
}

std::string method_summary(const hc::SolverOptions& opt, const hc::SolverStats& st) {
  std::ostringstream s;
  s << (opt.method == hc::Method::bdf ? "BDF" : "Adams") << ", rtol " << format_double(opt.rtol)
    << ": " << st.steps << " steps, " << st.total_rhs_evals() << " RHS evals, "
    << st.error_test_failures << " error test failures";
  return s.str();
}

void emit(const ModelArgs& a, const CsvTable& table, const std::string& summary) {
  if (a.out.empty()) {
    std::cout << table.to_string();
  } else {
    table.write_atomic(a.out);
  }
  if (!a.quiet) std::cerr << summary << (a.out.empty() ? "" : " -> " + a.out) << "\n";
}

double density(const CLI::App& sub, const ModelArgs& a) {
  if (sub.count("--rho") && sub.count("--packing"))
    throw_input_error("--rho", "give --rho or --packing, not both");
  if (sub.count("--rho")) return a.rho;
  hc::require_in_open_range("--packing", a.packing, 0.0, 1.0);
  return bulk_density(a.packing);
}

hc::KappaFn kappa_function(const ModelArgs& a) {
  if (a.kappa_table.empty()) return {};
  return hc::KappaTable::read_csv(a.kappa_table).function();
}

int run_depth_model(const CLI::App& sub, const ModelArgs& a) {
  hc::ColumnGeometry geometry;
  if (a.model == "column") {
    if (!sub.count("--a") || !sub.count("--b")) throw_input_error("column", "needs --a and --b (the sides)");
    geometry = hc::rectangular_column(a.a, a.b);
  } else if (sub.count("--length") || a.spacers != 0) {
    if (!sub.count("--length")) throw_input_error("--spacers", "needs --length (the slab's extent along x)");
    geometry = hc::hele_shaw_slab_with_spacers(a.w, a.length, a.spacers);
  } else {
    geometry = hc::hele_shaw_slab(a.w);
  }
  // From a DEM run: its cell, wall friction, measured kappa and bulk density; explicit flags win.
  double rho = density(sub, a), kappa = a.kappa, mu_w = a.mu_w;
  std::optional<double> run_depth;
  if (!a.from_run.empty()) {
    const hc::DemRun run = hc::read_dem_run(a.from_run);
    if (!sub.count("--w") && !sub.count("--length")) geometry = hc::hele_shaw_slab(run.w);
    if (!sub.count("--rho") && !sub.count("--packing")) rho = bulk_density(run.packing_fraction);
    if (!sub.count("--kappa")) kappa = run.kappa;
    if (!sub.count("--mu_w")) mu_w = run.mu_w;
    // As deep as the run's measured profile, so the two can be drawn together.
    const fs::path prof = fs::path(a.from_run) / "profile.csv";
    if (fs::exists(prof)) {
      const auto z = CsvTable::read(prof).column("z");
      if (!z.empty()) run_depth = *std::max_element(z.begin(), z.end());
    }
  }
  hc::JanssenLaw law = hc::JanssenLaw::for_geometry(geometry, rho, kappa, mu_w);
  law.g = a.g;
  law.kappa_fn = kappa_function(a);
  if (a.model == "hydrostatic") {
    if (!sub.count("--z0")) throw_input_error("hydrostatic", "needs --z0 (depth of the hydrostatic layer)");
    law.z0 = a.z0;
  }
  law.validate();
  const double l = law.constant_kappa() ? law.decay_length() : hc::infinite_length;
  const double depth = sub.count("--depth") ? a.depth
                       : run_depth && *run_depth > 0 ? *run_depth
                                                     : (std::isfinite(l) ? 10.0 * l + law.z0 : 100.0);
  const auto z = hc::depth_grid(depth, a.points);
  const double scale = law.rho * law.g * (std::isfinite(l) ? std::min(l, depth) : depth);
  const hc::SolverOptions opt = solver_options(a, scale);
  const hc::DepthProfile p = hc::solve_depth_profile(law, z, opt);

  std::ostringstream s;
  s << "model " << a.model << ": " << geometry.description << ", rho " << format_double(law.rho);
  if (law.constant_kappa()) s << ", kappa " << format_double(law.kappa) << ", mu_w " << format_double(law.mu_w)
                              << ", l = " << format_double(l);
  else s << ", kappa from " << a.kappa_table << ", mu_w " << format_double(law.mu_w);
  if (law.z0 > 0) s << ", z0 " << format_double(law.z0);
  s << "; " << z.size() << " depths to " << format_double(depth) << " (" << method_summary(opt, p.stats) << ")";
  emit(a, hc::depth_profile_table(law, p), s.str());
  return 0;
}

int run_heap(const CLI::App& sub, const ModelArgs& a) {
  hc::HeapParams p;
  std::ostringstream origin;
  std::optional<hc::DemRun> run;
  if (!a.from_run.empty()) {
    run = hc::read_dem_run(a.from_run);
    p.w = run->w;
    p.mu_w = run->mu_w;
    p.theta_deg = run->theta_deg;
    p.rho = bulk_density(run->packing_fraction);
    p.kappa = run->kappa;
    origin << " from " << a.from_run << " (w: " << run->w_source << ", mu_w: " << run->mu_w_source
           << "; theta_deg, packing_fraction, kappa: summary.json)";
  } else if (!sub.count("--theta")) {
    throw_input_error("heap", "needs --theta (angle of repose, degrees) or --from-run DIR");
  }
  // Explicit flags win over the run's values: "what if this pour had another mu_w".
  if (sub.count("--w") || !run) p.w = a.w;
  if (sub.count("--mu_w") || !run) p.mu_w = a.mu_w;
  if (sub.count("--theta")) p.theta_deg = a.theta_deg;
  if (sub.count("--rho") || sub.count("--packing") || !run) p.rho = density(sub, a);
  if (sub.count("--kappa") || !run) p.kappa = a.kappa;
  p.kappa_fn = kappa_function(a);
  p.z0 = a.z0;
  p.g = a.g;
  p.validate();

  std::vector<double> N;
  std::vector<std::size_t> batch_rows;
  if (sub.count("--N")) {
    N = a.N;
  } else if (run && !sub.count("--n-max")) {
    const auto col = run->batches.column("N");
    for (std::size_t i = 0; i < col.size(); ++i)
      if (col[i] > 0) {  // an empty cell has no pile to predict
        N.push_back(col[i]);
        batch_rows.push_back(i);
      }
    if (N.empty()) throw_input_error(a.from_run + "/batches.csv", "no row with N > 0");
  } else {
    if (a.points < 1) throw_input_error("--points", "must be >= 1");
    hc::require_positive("--n-max", a.n_max);
    for (int i = 1; i <= a.points; ++i) N.push_back(a.n_max * i / a.points);
  }

  const double l = p.kappa_fn ? hc::infinite_length : p.column_law().decay_length();
  const double h_max = hc::heap_height(p, *std::max_element(N.begin(), N.end()));
  const hc::SolverOptions opt = solver_options(a, p.rho * p.g * std::min(l, h_max));

  if (a.calibrate_kappa) {
    if (!run) throw_input_error("--calibrate-kappa", "needs --from-run DIR (the measured kappa to match)");
    if (sub.count("--kappa")) throw_input_error("--calibrate-kappa", "conflicts with --kappa");
    p.kappa = hc::local_kappa_for_global(p, run->N, run->kappa, opt);
    origin << "; local kappa " << format_double(p.kappa) << " calibrated so that sigma_v/sigma_b at N = "
           << format_double(run->N) << " is the measured " << format_double(run->kappa);
  }

  const hc::HeapCurve curve = hc::predict_heap(p, N, opt);
  const double l_used = p.kappa_fn ? hc::infinite_length : p.column_law().decay_length();
  std::ostringstream s;
  s << "model heap: w " << format_double(p.w) << ", theta_deg " << format_double(p.theta_deg) << ", rho "
    << format_double(p.rho) << ", mu_w " << format_double(p.mu_w);
  if (p.kappa_fn) s << ", kappa from " << a.kappa_table;
  else s << ", kappa " << format_double(p.kappa) << " (l = " << format_double(l_used) << ")";
  if (p.z0 > 0) s << ", z0 " << format_double(p.z0);
  s << origin.str() << "; " << N.size() << " piles (" << method_summary(opt, curve.stats) << ")";
  const CsvTable table = batch_rows.empty() ? hc::heap_table(curve)
                                            : hc::heap_table_with_dem(curve, run->batches, batch_rows);
  emit(a, table, s.str());
  return 0;
}

int run_model(const CLI::App& sub, const ModelArgs& a) {
  bool known = false;
  for (const auto& m : models) known = known || m == a.model;
  if (!known)
    throw_input_error("model", "unknown model '" + a.model + "'" + did_you_mean(a.model, models) +
                                   "; models are column, slab, hydrostatic, heap");
  check_flags_apply(sub, a.model);
  check_common_args(sub, a);
  if (a.model == "heap") return run_heap(sub, a);
  return run_depth_model(sub, a);
}

}  // namespace

void add_model_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ModelArgs>();
  auto* sub = app.add_subcommand(
      "model",
      "Continuum (Janssen) predictions integrated with CVODE. Depth profiles (column, slab, "
      "hydrostatic) are CSV z,sigma_zz,sigma_h; heap writes the batches.csv columns it predicts.");
  sub->add_option("MODEL", args->model, "column | slab | hydrostatic | heap")->required();
  sub->add_option("--kappa", args->kappa, "Janssen coefficient (local sigma_h / sigma_zz)")->capture_default_str();
  sub->add_option("--mu_w", args->mu_w, "wall-grain friction coefficient")->capture_default_str();
  sub->add_option("--rho", args->rho, "bulk density (m/d^3); default from --packing");
  sub->add_option("--packing", args->packing, "packing fraction (rho = packing * 6/pi)")->capture_default_str();
  sub->add_option("--g", args->g, "gravity")->capture_default_str();
  sub->add_option("--depth", args->depth, "deepest z of a profile (default 10 l + z0, or 100)");
  sub->add_option("--points", args->points, "profile depths, or heap sizes with --n-max")->capture_default_str();
  sub->add_option("--a", args->a, "column: first side");
  sub->add_option("--b", args->b, "column: second side");
  sub->add_option("--w", args->w, "cell thickness (front to rear wall)")->capture_default_str();
  sub->add_option("--length", args->length, "slab: extent along x (with --spacers)");
  sub->add_option("--spacers", args->spacers, "slab: spacer walls carrying friction (0, 1, 2)")->capture_default_str();
  sub->add_option("--z0", args->z0, "depth of the hydrostatic top layer");
  sub->add_option("--theta", args->theta_deg, "heap: angle of repose in degrees");
  sub->add_option("--N", args->N, "heap: grain numbers to predict")->delimiter(',');
  sub->add_option("--n-max", args->n_max, "heap: --points sizes evenly up to this N")->capture_default_str();
  sub->add_option("--from-run", args->from_run, "take w, mu_w, packing and kappa (heap: also theta and the N of batches.csv; slab, hydrostatic: the depth of profile.csv) from a DEM run folder");
  sub->add_flag("--calibrate-kappa", args->calibrate_kappa, "heap --from-run: choose the local kappa whose predicted sigma_v/sigma_b matches the run's");
  sub->add_option("--kappa-table", args->kappa_table, "CSV z,kappa or sigma_zz,kappa: kappa as a function (piecewise linear)");
  sub->add_option("--method", args->method, "bdf (stiff) or adams (non-stiff)")->capture_default_str();
  sub->add_option("--rtol", args->rtol, "relative tolerance")->capture_default_str();
  sub->add_option("--atol", args->atol, "absolute tolerance in stress units (default 1e-3 rtol rho g l)");
  sub->add_option("--out", args->out, "CSV file (default: standard output)");
  sub->add_flag("--quiet", args->quiet, "no summary line on standard error");
  sub->callback([sub, args, &exit_code] {
    args->atol_given = sub->count("--atol") > 0;
    exit_code = run_model(*sub, *args);
  });
}

}  // namespace hscell::cli
