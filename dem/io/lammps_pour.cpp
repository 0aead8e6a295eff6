#include "dem/io/lammps_pour.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "common/input_error.hpp"
#include "dem/io/lammps_files.hpp"
#include "dem/pour/release_box.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene_rough_walls.hpp"
#include "dem/scene_world.hpp"

namespace hscell::dem {
namespace {

std::string f17(double v) { return lammps_number(v); }

void check_exportable(const Scene& s) {
  if (s.protocol != Protocol::pour) throw_input_error("protocol", "export-lammps --pour exports a pour, not protocol = \"" + std::string(protocol_name(s.protocol)) + "\"");
  if (s.pour.release != ReleaseMode::box && s.pour.release != ReleaseMode::top)
    throw_input_error("pour.release", "\"" + std::string(release_name(s.pour.release)) +
                                          "\" places each batch by the pile's top, which the LAMMPS input does not follow; use box "
                                          "(the study's) or top");
  if (s.run.integrator != IntegratorKind::verlet) throw_input_error("run.integrator", "LAMMPS's granular integrator is nve/sphere: use verlet");
  if (s.sleep.enabled) throw_input_error("sleep.enabled", "LAMMPS has no sleeping grains");
  if (s.pour.interval > 0) throw_input_error("pour.interval", "continuous pouring is not exported");
  if (!s.particles_from.empty() || !s.particles.empty())
    throw_input_error(s.particles_from.empty() ? "particle" : "particles.from",
                      "a pour onto given grains is not exported (the input pours into an empty cell)");
  // fix freeze sums the force on all frozen grains into one vector: F_b, which a rough wall's
  // layer would join.
  for (const auto& [key, on] : {std::pair{"pour.rough_front", s.pour.rough_front}, std::pair{"pour.rough_rear", s.pour.rough_rear},
                                std::pair{"pour.rough_spacer", s.pour.rough_spacer}})
    if (on) throw_input_error(key, "rough walls other than the bottom are not exported (the input measures F_b on all frozen grains)");
}

// The settling loop of one batch, as PourProtocol::run: a look every 0.1 t0 that deletes the
// grains off the plate (and on a flat plate, once per t0, those rolled away), then the rest test.
// A run after atoms came or went sets up again (pre yes), as hscell's World does; the others
// need not (pre no: LAMMPS would otherwise recompute the forces with full-step velocities).
void settle_loop(std::ostringstream& in, const Scene& s) {
  const auto check_steps = std::max<long long>(1, std::llround(0.1 / s.run.dt));
  in << "  variable s0 equal $(step)\n"
     << "  variable pre string yes\n"
     << "  label settle\n"
     << "    run " << check_steps << " pre ${pre} post no\n"
     << "    variable pre string no\n"
     << "    group gone clear\n    group gone variable off_plate\n";
  if (!s.pour.rough_bottom)
    in << "    if \"${elapsed} >= " << f17(s.pour.min_settle_time)
       << " && floor(${t}) != floor(${t} - 0.1)\" then \"group gone variable rolled_away\"\n";
  in << "    variable gone equal count(gone)\n"
     << "    if \"${gone} > 0\" then \"delete_atoms group gone compress no\" \"variable pre string yes\"\n"
     << "    if \"${elapsed} >= " << f17(s.pour.min_settle_time) << " && ${ke_per_grain} < " << f17(s.pour.settle_ke)
     << "\" then \"jump SELF rested\"\n"
     << "    if \"${elapsed} >= " << f17(s.pour.max_batch_time) << "\" then \"jump SELF rested\"\n"
     << "    jump SELF settle\n"
     << "  label rested\n";
}

// The same rough layer and batches as PourProtocol: one random stream, the layer first.
void lay_bottom_and_place_batches(const Scene& s, LammpsPourExport& out) {
  RandomStream rng(static_cast<std::uint64_t>(s.run.seed));
  std::vector<ParticleSpec> layer;
  // check_exportable refused given grains, so the scene lays its rough walls (lays_rough_walls).
  for (const Vec3& x : rough_wall_grains(s, rng)) layer.push_back({x, {}, {}, 1.0, 1.0, true});
  const LammpsBox box{{-1.0, -1.0, -2.0}, {s.cell.length + 2.0, s.cell.w + 1.0, s.cell.height + 2.0}};
  out.bottom_data = lammps_data(layer, &box);
  for (std::int64_t done = 0; done < s.pour.grains;) {
    const int count = static_cast<int>(std::min<std::int64_t>(s.pour.batch, s.pour.grains - done));
    std::ostringstream b;
    for (const Vec3& c : place_batch(release_box_of(s, count, 0.0), count, 1.0, rng, {}))
      b << "create_atoms 1 single " << f17(c.x) << " " << f17(c.y) << " " << f17(c.z) << " units box\n";
    out.batches.push_back(b.str());
    done += count;
  }
}

// Units, the law, the neighbour list, the frozen layer, integration, gravity and the walls.
void write_set_up(std::ostringstream& in, const Scene& s) {
  const std::vector<Wall> walls = cell_walls(s);
  const double g = norm(s.gravity);
  in << "# LAMMPS input written by hscell export-lammps --pour: the pour of this scene, batch by batch\n"
     << "# (" << s.pour.grains << " grains in batches of " << s.pour.batch << ", release " << release_name(s.pour.release) << ", "
     << (s.pour.rough_bottom ? "rough" : "flat") << " bottom). Run: lmp -in in.lmp\n"
     << "units lj\natom_style sphere\ndimension 3\nboundary f f f\ncomm_modify vel yes\nnewton off\natom_modify map array\n"
     << "read_data bottom.data\n"
     << lammps_pair_style(s) << "\npair_coeff * *\n"
     << "neighbor " << f17(s.run.skin) << " bin\n"
     // Frozen grains never move: their pairs need no neighbour list.
     << "neigh_modify delay 0 every 1 check yes exclude type 2 2\n"
     << "timestep " << f17(s.run.dt) << "\n"
     << "group frozen type 2\ngroup mobile type 1\ngroup gone empty\n"
     // fix freeze records the force the grains put on the layer (its global vector): F_b.
     << "fix hold frozen freeze\n"
     << "fix integrate mobile nve/sphere\n";
  if (g > 0)
    in << "fix gravity mobile gravity " << f17(g) << " vector " << f17(s.gravity.x / g) << " " << f17(s.gravity.y / g) << " "
       << f17(s.gravity.z / g) << "\n";
  const char* names[] = {"bottom", "front", "rear", "spacer"};
  for (std::size_t k = 0; k < walls.size(); ++k) in << lammps_wall_fix(s, walls[k], names[k], "mobile", "contacts") << "\n";
}

// What a batch's measurement reads: the walls' forces, the kinetic energy, and on a flat plate
// the foot of the pile and the grains rolled away from it.
void write_measures(std::ostringstream& in, const Scene& s) {
  const double floor = floor_height(s);
  // Columns 2-4 of a wall's per-atom contact array: the wall's force on the grain.
  in << "compute plate mobile reduce sum f_bottom[4]\n"
     << "compute front mobile reduce sum f_front[3] f_front[4]\n"
     << "compute rear mobile reduce sum f_rear[3] f_rear[4]\n"
     << "compute spacer mobile reduce sum f_spacer[2] f_spacer[4]\n"
     << "compute ket mobile ke\ncompute ker mobile erotate/sphere\ncompute contacts all contact/atom\n"
     << "variable N equal count(mobile)\n"
     << "variable ke_per_grain equal (c_ket+c_ker)/(v_N+(v_N==0))\n"
     << "variable t equal step*dt\nvariable elapsed equal (step-v_s0)*dt\nvariable s0 equal 0\n"
     << "variable F_b equal " << (s.pour.rough_bottom ? "-f_hold[3]" : "c_plate") << "\n"
     << "variable F_v_front equal c_front[1]\nvariable F_v_rear equal -c_rear[1]\nvariable F_s equal c_spacer[1]\n"
     << "variable wall_friction_z equal c_front[2]+c_rear[2]+c_spacer[2]\n"
     << "variable step equal step\n"
     << "variable off_plate atom \"x > " << f17(s.cell.length + 0.5) << " || z < -1\"\n";
  if (!s.pour.rough_bottom)
    in << "variable at_foot atom \"(z < " << f17(floor + 0.75) << ")*(c_contacts > 0)*(x + 0.5)\"\n"
       << "compute foot mobile reduce max v_at_foot\n"
       << "variable rolled_away atom \"(c_contacts == 0) && (z < " << f17(floor + 0.75) << ") && (x > c_foot + "
       << f17(s.pour.roller_distance) << ")\"\n";
}

// Batch after batch: placed, settled, measured over the window, dumped.
void write_batch_loop(std::ostringstream& in, const Scene& s, std::size_t batches) {
  const double density = 1.0 / (std::numbers::pi / 6.0);  // unit mass for a unit diameter
  // Computes read by variables between runs must have run on the last step: thermo output at
  // every look at the pile does that.
  in << "thermo " << std::max<long long>(1, std::llround(0.1 / s.run.dt)) << "\n"
     << "thermo_style custom step v_N c_ket c_ker" << (s.pour.rough_bottom ? "" : " c_foot") << "\nthermo_modify lost ignore\n"
     << "shell mkdir " << kLammpsPourDumps << "\n"
     << "print \"batch N step F_b F_v_front F_v_rear F_s wall_friction_z\" file " << kLammpsPourForces << " screen no\n"
     << "variable b loop " << batches << "\n"
     << "label batch\n"
     << "  include batches/batch_${b}.lmp\n"
     << "  set type 1 diameter 1.0 density " << f17(density) << "\n"
     << "  group mobile type 1\n";
  settle_loop(in, s);
  in << "  fix measure all print 1 \"${b} ${N} ${step} ${F_b} ${F_v_front} ${F_v_rear} ${F_s} ${wall_friction_z}\" append "
     << kLammpsPourForces << " screen no\n"
     // pre yes: a fix defined between runs starts only with a set-up.
     << "  run " << std::max<long long>(1, std::llround(s.pour.measure_window / s.run.dt)) << " pre yes post no\n"
     << "  unfix measure\n"
     << "  write_dump mobile custom " << kLammpsPourDumps << "/batch_${b}.dump id type radius x y z vx vy vz modify sort id\n"
     << "  print \"batch ${b}: N = ${N}, t = ${t}\"\n"
     << "  next b\n"
     << "  jump SELF batch\n";
}

}  // namespace

LammpsPourExport export_lammps_pour(const Scene& s) {
  check_exportable(s);
  LammpsPourExport out;
  lay_bottom_and_place_batches(s, out);
  std::ostringstream in;
  write_set_up(in, s);
  write_measures(in, s);
  write_batch_loop(in, s, out.batches.size());
  out.input = in.str();
  return out;
}

}  // namespace hscell::dem
