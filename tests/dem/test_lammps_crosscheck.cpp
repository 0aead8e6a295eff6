// The engine against LAMMPS itself (Debian package `lammps`, program `lmp`): the same grains,
// contacts and walls, exported by export_lammps, run by both codes for 2000 steps. Positions and
// angular velocities must agree to 1e-6 relative. Where lmp is missing the test is skipped with
// a visible message, except under CI, where it fails: CI installs LAMMPS (scripts/setup).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/io/lammps_files.hpp"
#include "dem/random_stream.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"

using namespace hscell::dem;
namespace fs = std::filesystem;

namespace {

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

Scene box_scene(const std::string& model, std::uint64_t seed) {
  Scene s;
  s.protocol = Protocol::free;
  s.contact.model = model == "hertz" ? ContactModel::hertz : ContactModel::hooke;
  s.contact.kt = s.contact.kn * 2.0 / 7.0;
  s.wall.kt = s.wall.kn * 2.0 / 7.0;
  if (model == "hertz") s.contact.mu = s.wall.mu = 0.3;
  s.planes = {{"bottom", {0, 0, 0}, {0, 0, 1}}, {"left", {0, 0, 0}, {1, 0, 0}}, {"right", {4, 0, 0}, {-1, 0, 0}},
              {"front", {0, 0, 0}, {0, 1, 0}}, {"rear", {0, 3, 0}, {0, -1, 0}}};
  RandomStream rng(seed);
  // Eight grains on a jittered lattice, moving and spinning: they fall, hit the walls and each
  // other, roll and slide.
  for (int i = 0; i < 8; ++i) {
    ParticleSpec p;
    p.x = {0.8 + 1.2 * (i % 3) + 0.1 * rng.uniform(), 0.8 + 1.3 * ((i / 3) % 2) + 0.1 * rng.uniform(), 0.7 + 0.9 * (i / 3)};
    p.v = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 0.5)};
    p.omega = {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    s.particles.push_back(p);
  }
  return s;
}

void compare_with_lammps(const Scene& s, const char* name) {
  if (!have_lmp()) {
    if (std::getenv("CI")) FAIL() << "lmp (LAMMPS) is not installed; scripts/setup installs the Debian package lammps";
    GTEST_SKIP() << "LAMMPS (lmp) not found: cross-check NOT run; install the Debian package lammps";
  }
  const int steps = 2000;
  fs::path dir = fs::temp_directory_path() / ("hscell_lmp_" + std::string(name) + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  LammpsRunSpec spec;
  spec.steps = steps;
  LammpsExport ex = export_lammps(s, s.particles, spec);
  std::ofstream(dir / spec.data_file) << ex.data;
  std::ofstream(dir / "in.lmp") << ex.input;
  std::string cmd = "cd '" + dir.string() + "' && lmp -in in.lmp -log log.lammps -screen none -nocite > lmp.out 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "lmp failed; see " << (dir / "log.lammps");
  std::vector<ParticleSpec> ref = read_lammps_dump(dir / spec.dump_file);

  World w = make_world(s);
  for (int k = 0; k < steps; ++k) w.step();
  const Particles& p = w.particles();
  ASSERT_EQ(ref.size(), p.size());
  double worst_x = 0, worst_w = 0, contacts = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParticleSpec& r = ref[p.id[i]];
    worst_x = std::max(worst_x, norm(p.x[i] - r.x) / std::max(1.0, norm(r.x)));
    worst_w = std::max(worst_w, norm(p.omega[i] - r.omega) / std::max(1.0, norm(r.omega)));
    for (const auto& L : w.wall_loads()) contacts += L.contacts;
  }
  std::printf("%s: worst relative difference from LAMMPS after %d steps: position %.2e, angular velocity %.2e\n", name,
              steps, worst_x, worst_w);
  EXPECT_LT(worst_x, 1e-6);
  EXPECT_LT(worst_w, 1e-6);
  // The comparison means something only if the grains moved and spun.
  double spin = 0, travel = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    spin += norm(p.omega[i]);
    travel += norm(p.x[i] - s.particles[p.id[i]].x);
  }
  EXPECT_GT(spin, 1.0);
  EXPECT_GT(travel, 2.0);
  EXPECT_GT(w.neighbors().builds(), 2u);
  fs::remove_all(dir);
}

}  // namespace

TEST(LammpsCrossCheck, HookeHistoryGrainsAndWalls) { compare_with_lammps(box_scene("hooke", 17), "hooke"); }
TEST(LammpsCrossCheck, HertzHistoryGrainsAndWalls) { compare_with_lammps(box_scene("hertz", 23), "hertz"); }

// Rolling resistance against LAMMPS's pair granular / fix wall/gran granular with "rolling sds":
// with its rolling dashpot off, SDS's spring on the rolling displacement R (w_rel x n) dt with a
// slider at mu_roll F_n is EPSD's torsional spring k_r = k_roll R^2 with its cap mu_roll R F_n,
// and on a flat wall, whose normal never turns, granular's linear_history tangential law is
// gran/hooke/history's. Grains far apart on a plane, launched sliding, rolling and twisting:
// they roll, are stopped by the rolling torque and rock on the spring.
TEST(LammpsCrossCheck, RollingSdsOnAWallIsEpsdWithoutDashpot) {
  if (!have_lmp()) {
    if (std::getenv("CI")) FAIL() << "lmp (LAMMPS) is not installed; scripts/setup installs the Debian package lammps";
    GTEST_SKIP() << "LAMMPS (lmp) not found: cross-check NOT run; install the Debian package lammps";
  }
  Scene s;
  s.protocol = Protocol::free;
  s.contact.kt = s.wall.kt = s.contact.kn * 2.0 / 7.0;
  s.contact.roll.mu = s.wall.roll.mu = 0.1;
  s.planes = {{"bottom", {0, 0, 0}, {0, 0, 1}}};
  RandomStream rng(31);
  for (int i = 0; i < 6; ++i) {
    ParticleSpec p;
    p.x = {4.0 * i, 4.0 * (i % 2), 0.5 - 1.0 / s.wall.kn};
    p.v = {rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), 0.0};
    p.omega = {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1, 1)};
    s.particles.push_back(p);
  }
  const int steps = 8000;
  fs::path dir = fs::temp_directory_path() / ("hscell_lmp_rolling_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "data.lmp") << lammps_data(s.particles);
  const ContactSpec& c = s.wall;
  std::ostringstream coeffs;
  coeffs.precision(17);
  coeffs << "hooke " << c.kn << " " << c.gamma_n << " tangential linear_history " << c.kt << " " << c.gamma_t / c.gamma_n
         << " " << c.mu << " damping mass_velocity rolling sds " << c.roll.k * c.kt << " 0.0 " << c.roll.mu;
  std::ofstream(dir / "in.lmp") << "units lj\natom_style sphere\ndimension 3\nboundary f f f\ncomm_modify vel yes\n"
                                << "newton off\natom_modify map array\nread_data data.lmp\npair_style granular\n"
                                << "pair_coeff * * " << coeffs.str() << "\nneighbor 0.3 bin\n"
                                << "neigh_modify delay 0 every 1 check yes\ntimestep " << s.run.dt << "\n"
                                << "fix integrate all nve/sphere\nfix gravity all gravity 1.0 vector 0 0 -1\n"
                                << "fix wall0 all wall/gran granular " << coeffs.str() << " zplane 0.0 NULL\n"
                                << "dump out all custom " << steps / 4 << " dump.*.lmp id x y z vx vy vz omegax omegay omegaz diameter mass\n"
                                << "dump_modify out format float %.17g sort id\nrun " << steps << "\n";
  std::string cmd = "cd '" + dir.string() + "' && lmp -in in.lmp -log log.lammps -screen none -nocite > lmp.out 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "lmp failed; see " << (dir / "log.lammps");

  resolve_defaults(s);
  World w = make_world(s);
  double rolled = 0.0, travel = 0.0;
  // While they roll (a quarter of the way in) and once they have stopped.
  for (int at : {steps / 4, steps}) {
    while (w.steps() < static_cast<std::uint64_t>(at)) w.step();
    std::vector<ParticleSpec> ref = read_lammps_dump(dir / ("dump." + std::to_string(at) + ".lmp"));
    const Particles& p = w.particles();
    ASSERT_EQ(ref.size(), p.size());
    double worst_x = 0, worst_w = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const ParticleSpec& r = ref[p.id[i]];
      worst_x = std::max(worst_x, norm(p.x[i] - r.x) / std::max(1.0, norm(r.x)));
      worst_w = std::max(worst_w, norm(p.omega[i] - r.omega) / norm(r.omega));
      if (at == steps / 4) rolled += std::hypot(p.omega[i].x, p.omega[i].y);
      travel = std::max(travel, norm(p.x[i] - s.particles[p.id[i]].x));
    }
    std::printf("rolling: worst relative difference from LAMMPS after %d steps: position %.2e, angular velocity %.2e\n",
                at, worst_x, worst_w);
    EXPECT_LT(worst_x, 1e-6);
    EXPECT_LT(worst_w, 1e-6);
  }
  EXPECT_GT(rolled, 0.5);  // they were rolling a quarter of the way in,
  EXPECT_GT(travel, 0.5);
  for (const Vec3& v : w.particles().v) EXPECT_LT(norm(v), 0.02);  // and the rolling torque stopped them
  fs::remove_all(dir);
}
