#include "dem/io/lammps_pour_measure.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "dem/io/lammps_files.hpp"
#include "dem/io/lammps_pour.hpp"
#include "dem/pour/contact_clusters.hpp"
#include "dem/scene_world.hpp"
#include "dem/scene_rough_walls.hpp"

namespace hscell::dem {
namespace {

struct WindowSum {
  double N = 0;
  WallForces sum;
  double last_F_b = 0;  // hscell's F_b on a rough bottom is the layer's load at the window's end
  long rows = 0;
};

std::map<int, WindowSum> read_forces(const std::filesystem::path& file) {
  std::istringstream in(read_input_file(file, "LAMMPS forces"));
  std::string line;
  std::getline(in, line);  // the header
  std::map<int, WindowSum> out;
  for (std::size_t lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty() || line[0] == '#') continue;  // fix print's title line of each batch
    std::istringstream row(line);
    int batch;
    double N, step, fb, fvf, fvr, fs, fz;
    if (!(row >> batch >> N >> step >> fb >> fvf >> fvr >> fs >> fz))
      throw_input_error(file.string() + ":" + std::to_string(lineno), "expected 8 numbers (batch N step F_b F_v_front F_v_rear F_s wall_friction_z)");
    WindowSum& w = out[batch];
    w.N = N;
    w.last_F_b = fb;
    w.sum.F_b += fb, w.sum.F_v_front += fvf, w.sum.F_v_rear += fvr, w.sum.F_s += fs, w.sum.wall_friction_z += fz;
    ++w.rows;
  }
  return out;
}

}  // namespace

std::vector<BatchRecord> measure_lammps_pour(const std::filesystem::path& dir, const Scene& s) {
  const double floor = floor_height(s);
  const double g = norm(s.gravity);
  std::vector<BatchRecord> out;
  for (const auto& [batch, w] : read_forces(dir / kLammpsPourForces)) {
    BatchRecord rec;
    rec.batch = batch;
    const double n = static_cast<double>(w.rows);
    rec.forces = {s.pour.rough_bottom ? w.last_F_b : w.sum.F_b / n, w.sum.F_v_front / n, w.sum.F_v_rear / n, w.sum.F_s / n,
                  w.sum.wall_friction_z / n};
    // The pile as hscell takes it: the largest cluster of grains in contact.
    // The cell's walls alone: the dump holds the moving grains, not the frozen layer.
    World world(world_config(s), scene_walls(s));
    for (const ParticleSpec& p : read_lammps_dump(dir / kLammpsPourDumps / ("batch_" + std::to_string(batch) + ".dump")))
      world.add_particle({p.x, p.v, p.omega, p.diameter, p.mass});
    world.setup();
    const Particles& p = world.particles();
    const std::vector<std::uint8_t> in_pile = largest_contact_cluster(p, world.neighbors());
    std::vector<double> x, z, r;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (in_pile[i]) x.push_back(p.x[i].x), z.push_back(p.x[i].z - floor), r.push_back(p.radius[i]);
    rec.N = p.size();
    rec.shape = pile_shape(x, z, r);
    rec.stresses = pile_stresses(rec.forces, rec.shape.L, rec.shape.H, s.cell.w);
    rec.line = fit_surface_line(surface_profile(x, z, r));
    rec.stresses_fit = pile_stresses(rec.forces, rec.line.L_fit, rec.line.H_fit, s.cell.w);
    rec.weight = g * static_cast<double>(p.size());
    rec.balance_residual = rec.weight > 0 ? (rec.forces.F_b + rec.forces.wall_friction_z - rec.weight) / rec.weight : 0.0;
    rec.packing_fraction = rec.shape.area > 0 ? static_cast<double>(x.size()) * std::numbers::pi / 6.0 / (rec.shape.area * s.cell.w) : 0.0;
    out.push_back(rec);
  }
  return out;
}

}  // namespace hscell::dem
