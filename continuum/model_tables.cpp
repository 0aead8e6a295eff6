#include "continuum/model_tables.hpp"

namespace hscell::continuum {
namespace {

const std::vector<std::string> heap_columns = {"N", "F_b", "F_v", "F_s", "L", "H", "theta_deg",
                                               "sigma_b", "sigma_v", "sigma_s", "kappa",
                                               "weight", "wall_friction_z"};

std::vector<double> heap_values(const HeapState& s) {
  return {s.N, s.F_b, s.F_v, s.F_s, s.L, s.H, s.theta_deg, s.sigma_b, s.sigma_v, s.sigma_s,
          s.kappa, s.weight, s.wall_friction_z};
}

const std::vector<std::string> dem_measured = {"F_b", "F_v", "F_s", "L", "H", "theta_deg",
                                               "sigma_b", "sigma_v", "sigma_s", "kappa"};

}  // namespace

CsvTable depth_profile_table(const JanssenLaw& law, const DepthProfile& profile) {
  CsvTable t({"z", "sigma_zz", "sigma_h"});
  for (std::size_t k = 0; k < profile.z.size(); ++k) {
    const double z = profile.z[k], s = profile.sigma_zz[k];
    t.add_row({z, s, law.kappa_at(z, s) * s});
  }
  return t;
}

CsvTable heap_table(const HeapCurve& curve) {
  CsvTable t(heap_columns);
  for (const HeapState& s : curve.states) t.add_row(heap_values(s));
  return t;
}

CsvTable heap_table_with_dem(const HeapCurve& curve, const CsvTable& batches,
                             const std::vector<std::size_t>& batch_rows) {
  std::vector<std::string> cols;
  const bool has_batch = batches.has_column("batch");
  if (has_batch) cols.push_back("batch");
  cols.insert(cols.end(), heap_columns.begin(), heap_columns.end());
  std::vector<std::size_t> measured;
  for (const auto& name : dem_measured) {
    if (!batches.has_column(name)) continue;
    cols.push_back("dem_" + name);
    measured.push_back(batches.column_index(name));
  }
  CsvTable t(cols);
  for (std::size_t k = 0; k < curve.states.size(); ++k) {
    const std::size_t row = batch_rows.at(k);
    std::vector<double> v;
    if (has_batch) v.push_back(batches.at(row, batches.column_index("batch")));
    auto pred = heap_values(curve.states[k]);
    v.insert(v.end(), pred.begin(), pred.end());
    for (std::size_t j : measured) v.push_back(batches.at(row, j));
    t.add_row(v);
  }
  return t;
}

}  // namespace hscell::continuum
