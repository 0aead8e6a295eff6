#include "dem/io/pour_outputs.hpp"

#include <algorithm>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"

namespace hscell::dem {

const std::vector<std::string>& batch_columns() {
  static const std::vector<std::string> cols = {
      "batch", "N", "t", "F_b", "F_v_front", "F_v_rear", "F_v", "F_s", "L", "H", "theta_deg", "sigma_b", "sigma_v",
      "sigma_s", "kappa", "ke_per_grain", "weight", "wall_friction_z",
      // extras
      "theta_err_deg", "balance_residual", "packing_fraction", "at_rest", "grains_off_plate", "rollers_removed",
      "grains_lost", "asleep", "H_fit", "L_fit", "sigma_b_fit", "sigma_v_fit", "sigma_s_fit", "kappa_fit",
      "fit_x0", "fit_x1"};
  return cols;
}

std::vector<double> batch_row(const BatchRecord& r) {
  return {static_cast<double>(r.batch), static_cast<double>(r.N), r.t, r.forces.F_b, r.forces.F_v_front,
          r.forces.F_v_rear, r.forces.F_v(), r.forces.F_s, r.shape.L, r.shape.H, r.shape.theta_deg,
          r.stresses.sigma_b, r.stresses.sigma_v, r.stresses.sigma_s, r.stresses.kappa, r.ke_per_grain, r.weight,
          r.forces.wall_friction_z, r.shape.theta_err_deg, r.balance_residual, r.packing_fraction,
          r.at_rest ? 1.0 : 0.0, static_cast<double>(r.grains_off_plate), static_cast<double>(r.rollers_removed),
          static_cast<double>(r.grains_lost()), static_cast<double>(r.asleep), r.line.H_fit, r.line.L_fit,
          r.stresses_fit.sigma_b, r.stresses_fit.sigma_v, r.stresses_fit.sigma_s, r.stresses_fit.kappa, r.line.x0,
          r.line.x1};
}

nlohmann::json batch_json(const BatchRecord& r) {
  nlohmann::json j;
  const auto& cols = batch_columns();
  std::vector<double> row = batch_row(r);
  for (std::size_t i = 0; i < cols.size(); ++i) j[cols[i]] = row[i];
  j["batch"] = r.batch;
  j["N"] = r.N;
  j["at_rest"] = r.at_rest;
  j["grains_lost"] = r.grains_lost();
  j["grains_off_plate"] = r.grains_off_plate;
  j["rollers_removed"] = r.rollers_removed;
  j["asleep"] = r.asleep;
  return j;
}

void PourOutputs::resume(std::size_t rows, const std::optional<BatchRecord>& last) {
  table_ = CsvTable(batch_columns());
  last_ = last;
  if (rows == 0) return;
  CsvTable old = CsvTable::read(dir_ / "batches.csv");
  // A run started by an older hscell has fewer columns, the first ones in the same order: before
  // sleeping grains, nothing slept; before the fitted surface line, it was not measured.
  const auto& cols = batch_columns();
  const auto oldest = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "asleep") - cols.begin());
  const auto& had = old.columns();
  const bool prefix = had.size() >= oldest && had.size() <= cols.size() && std::equal(had.begin(), had.end(), cols.begin());
  if (!prefix || old.rows() < rows)
    throw_input_error((dir_ / "batches.csv").string(), "does not hold the " + std::to_string(rows) + " rows the checkpoint counts");
  std::vector<double> row(cols.size());
  for (std::size_t j = had.size(); j < cols.size(); ++j) row[j] = cols[j] == "asleep" ? 0.0 : SurfaceLine::kNaN;
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < had.size(); ++j) row[j] = old.at(i, j);
    table_.add_row(row);
  }
}

void PourOutputs::add(const BatchRecord& r) {
  table_.add_row(batch_row(r));
  last_ = r;
  table_.write_atomic(dir_ / "batches.csv");
}

void PourOutputs::write_summary(const nlohmann::json& engine, bool complete) const {
  nlohmann::json j = engine;
  if (last_) j.update(batch_json(*last_));
  j["protocol"] = "pour";
  j["complete"] = complete;
  j["batches"] = table_.rows();
  if (!last_) j["grains_lost"] = 0;
  write_file_atomic(dir_ / "summary.json", j.dump(2) + "\n");
}

}  // namespace hscell::dem
