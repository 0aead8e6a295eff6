// hscell fit MODEL --data FILE.csv --x COL --y COL [--yerr COL] [--out FILE.json] [--curve FILE.csv]
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "common/build_info.hpp"
#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "common/input_error.hpp"
#include "common/output_path.hpp"
#include "fitting/fit.hpp"
#include "fitting/fit_report.hpp"
#include "fitting/models.hpp"

namespace hscell::cli {
namespace {

struct FitArgs {
  std::string model;
  std::string data;
  std::string x, y, yerr;
  std::string out, curve;
  std::size_t curve_points = 200;
  std::string method = "lm";
  std::size_t max_iterations = 2000;
  bool quiet = false;
};

std::vector<double> column_of(const CsvTable& t, const std::string& name, const std::string& file) {
  try {
    return t.column(name);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
}

int run_fit(const FitArgs& a) {
  fitting::Model model = fitting::model_by_name(a.model);  // InputError names an unknown model
  if (!a.out.empty()) check_output_file(a.out, "--out");
  if (!a.curve.empty()) check_output_file(a.curve, "--curve");
  fitting::FitOptions options;
  options.solver.trust_region = fitting::parse_trust_region(a.method);
  options.solver.max_iterations = a.max_iterations;

  CsvTable table = CsvTable::read(a.data);
  fitting::FitData data;
  data.x = column_of(table, a.x, a.data);
  data.y = column_of(table, a.y, a.data);
  if (!a.yerr.empty()) data.yerr = column_of(table, a.yerr, a.data);
  data.x_name = a.x;
  data.y_name = a.y;
  data.yerr_name = a.yerr;

  fitting::FitOutcome outcome;
  try {
    outcome = fitting::fit(model, data, options);
  } catch (const InputError& e) {
    throw InputError(a.data + ": " + e.what());
  }
  if (!a.quiet) std::cout << fitting::format_report(outcome, model, data, a.data);
  if (!a.out.empty()) {
    nlohmann::json j = fitting::to_json(outcome, model, data);
    // Which hscell fitted which table: a fit in a figure is traced as the run behind it is.
    j["data"] = a.data;
    j["hscell_version"] = std::string(hscell_version());
    j["git_commit"] = std::string(git_commit());
    write_file_atomic(a.out, j.dump(2) + "\n");
  }
  if (!outcome.ok()) {
    std::cerr << "hscell fit: " << outcome.failure << "\n";
    return 1;
  }
  if (!a.curve.empty()) fitting::curve_table(model, *outcome.result, data, a.curve_points).write_atomic(a.curve);
  return 0;
}

}  // namespace

void add_fit_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<FitArgs>();
  auto* sub = app.add_subcommand("fit", "Fit a law to columns of a CSV table (batches.csv, campaign tables)");
  sub->add_option("model", args->model, "janssen | janssen-sqrt | hydrostatic | exponential | courrech")->required();
  sub->add_option("--data", args->data, "CSV table with a header line")->required();
  sub->add_option("--x", args->x, "column of the independent variable (e.g. N, H, cell.w)")->required();
  sub->add_option("--y", args->y, "column fitted (e.g. sigma_b, theta_deg; angles in degrees)")->required();
  sub->add_option("--yerr", args->yerr, "column of one standard error per y (otherwise the scatter sets the errors)");
  sub->add_option("--out", args->out, "write the fit as JSON here");
  sub->add_option("--curve", args->curve, "write the fitted curve as CSV here (x, y, y_stderr)");
  sub->add_option("--curve-points", args->curve_points, "points of the curve (default 200)")->check(CLI::Range(2, 1000000));
  sub->add_option("--method", args->method, "trust region: lm (default), lmaccel, dogleg, ddogleg, subspace2D");
  sub->add_option("--max-iter", args->max_iterations, "iteration limit (default 2000)")->check(at_least_one("iterations"));
  sub->add_flag("--quiet", args->quiet, "print nothing on success");
  sub->callback([args, &exit_code] { exit_code = run_fit(*args); });
}

}  // namespace hscell::cli
