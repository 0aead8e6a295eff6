#pragma once
// Model predictions as CsvTables under the column names the DEM uses, so a figure overlays a
// model and a pour by column name.
#include "common/csv_table.hpp"
#include "continuum/depth_profile.hpp"
#include "continuum/heap_model.hpp"

namespace hscell::continuum {

// z, sigma_zz (z measured down from the free surface), sigma_h = kappa sigma_zz (the normal
// stress on a wall at that depth).
CsvTable depth_profile_table(const JanssenLaw& law, const DepthProfile& profile);

// batches.csv names: N, F_b, F_v, F_s, L, H, theta_deg, sigma_b, sigma_v, sigma_s, kappa,
// weight, wall_friction_z.
CsvTable heap_table(const HeapCurve& curve);

// The prediction at each positive N of a DEM run's batches.csv, with the run's `batch` first
// and its measured values beside the predicted ones as dem_<name> (F_b, F_v, F_s, L, H,
// sigma_b, sigma_v, sigma_s, kappa, theta_deg: those present).
CsvTable heap_table_with_dem(const HeapCurve& curve, const CsvTable& batches,
                             const std::vector<std::size_t>& batch_rows);

}  // namespace hscell::continuum
