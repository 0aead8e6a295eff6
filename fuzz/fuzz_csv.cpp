// libFuzzer target: CsvTable::parse (every table hscell reads: batches.csv, campaign tables,
// `hscell fit --data`), and what `hscell fit` does with the parsed columns: fit data
// validation, the fit itself (GSL), its report, JSON and curve.
//
// Invariants beyond "InputError or success":
//   - a parsed table written with to_string() parses back to the same columns and the same
//     values bit for bit (to_string is what run and campaign write);
//   - fitting::fit either throws InputError (bad data) or returns an outcome; a successful
//     outcome has finite values and a curve of the requested size.
#include <cmath>
#include <cstring>

#include "common/csv_table.hpp"
#include "common/input_error.hpp"
#include "fitting/fit.hpp"
#include "fitting/fit_report.hpp"
#include "fitting/models.hpp"
#include "fuzz_common.hpp"

using namespace hscell;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_round_trip(const CsvTable& t) {
  const std::string text = t.to_string();
  CsvTable back;
  try {
    back = CsvTable::parse(text, "round-trip.csv");
  } catch (const InputError& e) {
    fuzz::fail("fuzz_csv", std::string("to_string() of a parsed table does not parse: ") + e.what() + "\n" + text);
  }
  if (back.columns() != t.columns() || back.rows() != t.rows())
    fuzz::fail("fuzz_csv", "round trip changed the shape:\n" + text);
  for (std::size_t i = 0; i < t.rows(); ++i)
    for (std::size_t j = 0; j < t.columns().size(); ++j)
      if (!same_bits(t.at(i, j), back.at(i, j)) && !(std::isnan(t.at(i, j)) && std::isnan(back.at(i, j))))
        fuzz::fail("fuzz_csv", "round trip changed a value at row " + std::to_string(i) + "\n" + text);
}

void fit_columns(const CsvTable& t, bool with_errors) {
  // Fits are the slow part: a few dozen points say everything a fit can say about its data.
  if (t.columns().size() < 2 || t.rows() > 64) return;
  fitting::FitData d;
  d.x_name = t.columns()[0];
  d.y_name = t.columns()[1];
  d.x = t.column(d.x_name);
  d.y = t.column(d.y_name);
  if (with_errors && t.columns().size() >= 3) {
    d.yerr_name = t.columns()[2];
    d.yerr = t.column(d.yerr_name);
  }
  for (const std::string& name : fitting::model_names()) {
    fitting::Model model = fitting::model_by_name(name);
    fitting::FitOptions options;
    options.solver.max_iterations = 200;
    fitting::FitOutcome outcome;
    try {
      outcome = fitting::fit(model, d, options);
    } catch (const InputError&) {
      continue;  // bad data for this law: the normal refusal
    }
    (void)fitting::format_report(outcome, model, d, "fuzz.csv");
    (void)fitting::to_json(outcome, model, d).dump(2);
    if (!outcome.ok()) continue;
    for (double v : outcome.result->values)
      if (!std::isfinite(v)) fuzz::fail("fuzz_csv", "fit '" + name + "' succeeded with a non-finite parameter");
    CsvTable curve = fitting::curve_table(model, *outcome.result, d, 5);
    if (curve.rows() != 5) fuzz::fail("fuzz_csv", "curve_table returned " + std::to_string(curve.rows()) + " rows for 5");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > fuzz::kMaxInput) return -1;
  const std::string text = fuzz::as_text(data, size);
  CsvTable t;
  try {
    t = CsvTable::parse(text, "fuzz.csv");
  } catch (const InputError&) {
    return 0;  // refused, with a message: the normal outcome for bad input
  }
  check_round_trip(t);
  // Column lookup of a name that is not there: InputError with "did you mean".
  try {
    (void)t.column_index(text.substr(0, 8));
  } catch (const InputError&) {
  }
  fit_columns(t, size % 2 == 0);
  return 0;
}
