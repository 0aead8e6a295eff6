#include "dem/io/field_output.hpp"

#include <cstdio>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "common/vtk_imagedata.hpp"

namespace hscell::dem {

StressFieldSpec field_spec(const Scene& s) {
  StressFieldSpec spec;
  spec.thickness = s.cell.w;
  spec.spacing = s.output.field_grid;
  spec.width = s.output.field_width;
  return spec;
}

bool writes_fields(const Scene& s, int batch) { return s.output.field_every > 0 && batch % s.output.field_every == 0; }

const std::vector<std::string>& field_columns() {
  static const std::vector<std::string> cols = {
      "x", "z", "n", "rho", "vx", "vy", "vz", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sigma_xz", "sigma_yz",
      "ratio_yy_zz", "ratio_xx_zz", "sigma_zz_kinetic", "side_normal", "side_shear_z", "bottom_fz", "spacer_fx"};
  return cols;
}

std::vector<std::vector<double>> field_rows(const StressField& g) {
  std::vector<std::vector<double>> rows;
  rows.reserve(g.size());
  for (std::size_t n = 0; n < g.size(); ++n) {
    const Vec3 v = g.velocity(n);
    const SymTensor s = g.stress(n);
    rows.push_back({g.x(n), g.z(n), g.number[n], g.mass[n], v.x, v.y, v.z, s.xx, s.yy, s.zz, s.xy, s.xz, s.yz,
                    g.ratio_yy_zz(n), g.ratio_xx_zz(n), g.kinetic(n).zz, g.side_normal[n], g.side_shear_z[n],
                    g.bottom_fz[n], g.spacer_fx[n]});
  }
  return rows;
}

void write_field_csv(const std::filesystem::path& path, const StressField& g) {
  CsvTable t(field_columns());
  for (const auto& row : field_rows(g)) t.add_row(row);
  t.write_atomic(path);
}

std::string field_vti(const StressField& g, double w, double t) {
  VtkImageData d({g.x0, 0.5 * w, g.z0}, {g.spacing, g.spacing, g.spacing}, {g.nx, 1, g.nz});
  const auto& cols = field_columns();
  const auto rows = field_rows(g);
  // Velocity as a vector (ParaView's glyphs and stream lines), the rest as scalars.
  std::vector<double> velocity;
  velocity.reserve(3 * rows.size());
  for (const auto& r : rows) velocity.insert(velocity.end(), {r[4], r[5], r[6]});
  for (std::size_t c = 2; c < cols.size(); ++c) {
    if (cols[c] == "vx") d.point_array("velocity", 3, velocity);
    if (cols[c] == "vx" || cols[c] == "vy" || cols[c] == "vz") continue;
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& r : rows) v.push_back(r[c]);
    d.point_array(cols[c], 1, std::move(v));
  }
  d.time_value(t);
  return d.xml();
}

void write_batch_fields(const std::filesystem::path& dir, int batch, const World& w, const Scene& s) {
  const StressField g = stress_field(w, field_spec(s));
  std::filesystem::create_directories(dir / kFieldDir);
  char name[64];
  std::snprintf(name, sizeof name, "batch_%05d", batch);
  write_field_csv(dir / kFieldDir / (std::string(name) + ".csv"), g);
  write_file_atomic(dir / kFieldDir / (std::string(name) + ".vti"), field_vti(g, s.cell.w, w.time()));
}

}  // namespace hscell::dem
