#pragma once
// What the continuum heap model needs from a DEM run folder (hscell run --out DIR):
// scene.toml for the cell (cell.w, wall.mu), summary.json for the pile's last measured state
// (theta_deg, packing_fraction, kappa, N), batches.csv for the N values of the pour.
#include <filesystem>
#include <string>

#include "common/csv_table.hpp"

namespace hscell::continuum {

struct DemRun {
  std::filesystem::path dir;
  double w = 0, mu_w = 0;          // scene.toml cell.w, wall.mu
  double theta_deg = 0;            // summary.json
  double packing_fraction = 0;     // summary.json
  double kappa = 0;                // summary.json: the measured sigma_v / sigma_b
  double N = 0;                    // summary.json: grains in the last measured state
  std::string w_source, mu_w_source;  // where they were read ("scene.toml cell.w"), for reports
  CsvTable batches;                // batches.csv as written by the DEM
};

// InputError naming the file and key when something needed is missing or malformed.
DemRun read_dem_run(const std::filesystem::path& dir);

}  // namespace hscell::continuum
