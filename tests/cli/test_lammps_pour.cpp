// The pour exported to LAMMPS (`export-lammps --pour`), run by the installed lmp and measured by
// `export-lammps --measure`, against the same pour run by hscell: the same rough layer and the
// same batch placements, so until chaos separates the two codes they are one pour. The first
// batch must come out the same to the digits hscell prints; later batches are statistics
// (bench/dem/compare_lammps_pour.sh compares those over seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "common/csv_table.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

bool have_lmp() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

const std::string kScene = " --set pour.grains=100 --set pour.batch=100 --set cell.length=30 --set cell.height=25"
                           " --set pour.release=box";

}  // namespace

TEST(LammpsPour, TheFirstBatchIsTheSamePourInBothCodes) {
  if (!have_lmp()) {
    if (std::getenv("CI")) FAIL() << "lmp (LAMMPS) is not installed; scripts/setup installs the Debian package lammps";
    GTEST_SKIP() << "LAMMPS (lmp) not found: the pour cross-check NOT run";
  }
  const std::string scene = std::string(HSCELL_SOURCE_DIR) + "/scenes/study_w6.toml";
  const fs::path lmp_dir = fresh_dir("lammps_pour"), ours = fresh_dir("lammps_pour_hscell");
  auto r = run_hscell("export-lammps '" + scene + "' --pour" + kScene + " --out '" + lmp_dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(std::system(("cd '" + lmp_dir.string() + "' && OMP_NUM_THREADS=1 lmp -in in.lmp -log log.lammps -screen none -nocite").c_str()), 0)
      << read_text(lmp_dir / "log.lammps");
  r = run_hscell("export-lammps '" + scene + "'" + kScene + " --measure '" + lmp_dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_hscell("run '" + scene + "'" + kScene + " --threads 1 --quiet --out '" + ours.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const hscell::CsvTable theirs = hscell::CsvTable::read(lmp_dir / "batches.csv");
  const hscell::CsvTable mine = hscell::CsvTable::read(ours / "batches.csv");
  ASSERT_EQ(theirs.rows(), 1u);
  ASSERT_EQ(mine.rows(), 1u);
  for (const char* q : {"N", "F_b", "F_v_front", "F_v_rear", "F_s", "wall_friction_z", "L", "H", "theta_deg", "kappa"}) {
    const double a = theirs.column(q)[0], b = mine.column(q)[0];
    EXPECT_NEAR(a, b, 1e-4 * std::max(1.0, std::fabs(b))) << q << ": LAMMPS " << a << ", hscell " << b;
  }
  fs::remove_all(lmp_dir);
  fs::remove_all(ours);
}

// What LAMMPS cannot run as hscell does is refused, naming the key.
TEST(LammpsPour, ReleasesByThePileGearAndRoughSideWallsAreRefused) {
  const std::string scene = std::string(HSCELL_SOURCE_DIR) + "/scenes/study_w6.toml";
  const fs::path d = fresh_dir("lammps_pour_refused");
  auto r = run_hscell("export-lammps '" + scene + "' --pour --set pour.release=follow --out '" + d.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pour.release"), std::string::npos) << r.output;
  r = run_hscell("export-lammps '" + scene + "' --pour --set pour.release=box --set run.integrator=gear3 --set run.dt=0.0005 --out '" +
                 d.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("run.integrator"), std::string::npos) << r.output;
  // Its F_b is the force on all frozen grains: a rough side wall's layer would join it.
  r = run_hscell("export-lammps '" + scene + "' --pour --set pour.release=box --set pour.rough_rear=true --out '" + d.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pour.rough_rear: rough walls other than the bottom are not exported"), std::string::npos) << r.output;
  // The input pours into an empty cell: a pour onto given grains would lose them.
  const fs::path pile = d / "pile.data";
  {
    std::ofstream out(pile);
    out << "LAMMPS data\n\n1 atoms\n1 atom types\n0 20 xlo xhi\n0 6 ylo yhi\n0 20 zlo zhi\n\nAtoms # sphere\n\n1 1 1 1.909859 5 3 3\n";
  }
  r = run_hscell("export-lammps '" + scene + "' --pour --set pour.release=box --set particles.from='\"" + pile.string() + "\"' --out '" +
                 d.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("particles.from: a pour onto given grains is not exported"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "in.lmp"));
}
