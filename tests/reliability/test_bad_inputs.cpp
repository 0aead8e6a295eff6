// Every input the program reads, malformed: a scene, a campaign file, a CSV table for `hscell
// fit`, a LAMMPS data file given as particles.from. Each must be refused with exit code 2, a
// message naming the place (file:line, key or column) and the reason, and no output folder or
// file created. (Checkpoints: tests/cli/test_resume.cpp, BadCheckpointsAreRefused.)
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "private_folder.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string name;      // what is wrong
  std::string text;      // the file's content
  std::vector<std::string> expect;  // each must appear in the message
};

// A private folder per test, removed at the end.
class BadInput : public PrivateFolderTest {
 protected:
  // A free run starting from the file `c.text` as particles.from: refused with c.expect.
  void expect_particles_refused(const Case& c) {
    const fs::path data = write("grains.data", c.text);
    const fs::path scene = write("scene.toml",
                                 "protocol = \"free\"\nparticles.from = \"" + data.string() +
                                     "\"\n[run]\nduration = 0.01\n[[plane]]\nname = \"floor\"\npoint = [0.0, 0.0, 0.0]\n"
                                     "normal = [0.0, 0.0, 1.0]\n");
    const fs::path out = dir_ / "out";
    expect_refused("particles.from: " + c.name, "run " + q(scene) + " --out " + q(out) + " --quiet", c.expect, {out});
  }
  // Runs `hscell ARGS`, expects exit 2, every expected piece in the message, and none of
  // `must_not_exist` on disk.
  void expect_refused(const std::string& what, const std::string& args, const std::vector<std::string>& expect,
                      const std::vector<fs::path>& must_not_exist) {
    auto r = run_hscell(args);
    EXPECT_EQ(r.exit_code, 2) << what << ": hscell " << args << "\n" << r.output;
    for (const std::string& e : expect)
      EXPECT_NE(r.output.find(e), std::string::npos) << what << ": message lacks '" << e << "':\n" << r.output;
    for (const fs::path& p : must_not_exist) EXPECT_FALSE(fs::exists(p)) << what << ": " << p << " was created";
  }
  static std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

};

}  // namespace

TEST_F(BadInput, ScenesAreRefusedWithFileLineAndKey) {
  for (const Case& c : std::vector<Case>{
           {"syntax error", "protocol = \"pour\"\n[cell\nw = 6.0\n", {"bad.toml:2"}},
           {"unterminated string", "[contact]\nmodel = \"hooke\n", {"bad.toml:2"}},
           {"wrong type", "[cell]\nlength = 60.0\nw = \"six\"\n", {"bad.toml:3", "'cell.w' must be a number"}},
           {"integer expected", "[pour]\ngrains = 2.5\n", {"bad.toml:2", "'pour.grains' must be an integer"}},
           {"unknown key", "[wall]\nmuu = 0.3\n", {"bad.toml:2", "unknown key 'wall.muu'", "did you mean 'wall.mu'"}},
           {"unknown table", "[walls]\nmu = 0.3\n", {"bad.toml:1", "unknown key 'walls'"}},
           {"bad choice", "[contact]\nmodel = \"hookes\"\n", {"bad.toml:2", "contact.model", "hooke|hertz"}},
           {"bad value", "[contact]\nkn = -5.0\n", {"contact.kn", "must be positive"}},
           {"particle field", "protocol = \"free\"\n[[particle]]\nx = [0.0, 0.0]\n", {"bad.toml:3", "particle[0].x"}},
       }) {
    fs::path scene = write("bad.toml", c.text);
    fs::path out = dir_ / "out";
    expect_refused("scene: " + c.name, "run " + q(scene) + " --out " + q(out) + " --quiet", c.expect, {out});
  }
}

TEST_F(BadInput, CampaignsAreRefusedWithFileLineAndKey) {
  write("base.toml", "[pour]\ngrains = 60\nbatch = 30\n[cell]\nlength = 20.0\nheight = 15.0\n");
  for (const Case& c : std::vector<Case>{
           {"syntax error", "name = \"c\"\n[[sweep]\n", {"camp.toml:2"}},
           {"unknown campaign key", "name = \"c\"\nsweeep = 1\n", {"camp.toml:2", "unknown campaign key 'sweeep'", "did you mean 'sweep'"}},
           {"unknown scene key", "name = \"c\"\n[set]\n\"wall.muu\" = 0.3\n", {"camp.toml:3", "unknown scene key 'wall.muu'"}},
           {"wrong type in a case", "name = \"c\"\nbase = \"base.toml\"\n[[sweep]]\n\"wall.mu\" = [0.1, \"x\"]\n",
            {"camp.toml", "wall.mu"}},
           {"bad value in a case", "name = \"c\"\nbase = \"base.toml\"\n[[sweep]]\n\"contact.kn\" = [2000.0, -1.0]\n",
            {"camp.toml", "contact.kn", "must be positive"}},
           {"zipped lengths differ", "name = \"c\"\n[[sweep]]\n\"wall.mu\" = [0.1, 0.2]\n\"contact.mu\" = [0.1]\n",
            {"camp.toml:3", "wall.mu", "zipped"}},
           {"bad range", "name = \"c\"\n[[sweep]]\n\"wall.mu\" = {from = 0.1, to = 0.5, step = -0.1}\n", {"camp.toml:3", "wall.mu", "step"}},
           {"missing base", "name = \"c\"\nbase = \"nowhere.toml\"\n", {"camp.toml:2", "nowhere.toml", "does not exist"}},
           {"unknown scale", "name = \"c\"\n[scale.full]\nseeds = 1\n", {"camp.toml", "no scale 'quick'"}},
       }) {
    fs::path camp = write("camp.toml", c.text);
    fs::path out = dir_ / "out";
    expect_refused("campaign: " + c.name, "campaign " + q(camp) + " --scale quick --out " + q(out) + " --quiet", c.expect, {out});
  }
}

// A campaign that includes itself once recursed without end in parse_campaign (a stack
// overflow, exit 139: fuzz/README.md, bug 6); now refused before the part is loaded.
TEST_F(BadInput, CampaignIncludingItselfIsRefused) {
  fs::path camp = write("camp.toml", "name = \"c\"\ninclude = [\"camp.toml\"]\n");
  fs::path out = dir_ / "out";
  expect_refused("campaign including itself", "campaign " + q(camp) + " --out " + q(out) + " --quiet", {"camp.toml", "include"}, {out});
}

TEST_F(BadInput, FitTablesAreRefusedWithFileLineAndColumn) {
  const std::string good_rows = "200,1.2\n400,2.1\n600,2.8\n800,3.3\n1000,3.6\n";
  for (const Case& c : std::vector<Case>{
           {"bad cell", "N,sigma_b\n200,1.2\n400,abc\n600,2.8\n", {"data.csv:3", "column 'sigma_b'", "'abc' is not a number"}},
           {"empty cell", "N,sigma_b\n200,1.2\n400,\n600,2.8\n", {"data.csv:3", "column 'sigma_b'"}},
           {"ragged row", "N,sigma_b\n200,1.2\n400\n600,2.8\n", {"data.csv:3", "1 fields, header has 2"}},
           {"long row", "N,sigma_b\n200,1.2,7\n", {"data.csv:2", "3 fields, header has 2"}},
           {"empty file", "", {"data.csv", "empty CSV file"}},
           {"only comments", "# nothing\n\n", {"data.csv", "empty CSV file"}},
           {"empty column name", "N,,sigma_b\n" + good_rows, {"data.csv:1", "empty column name"}},
           {"missing column", "N,sigma_v\n" + good_rows, {"data.csv", "no column 'sigma_b'", "did you mean 'sigma_v'"}},
           {"broken quoting", "N,sigma_b\n200,1.2\n400,\"2\"1\n", {"data.csv:3", "not valid CSV (RFC 4180)"}},
           {"non-finite value", "N,sigma_b\n200,1.2\n400,nan\n600,2.8\n800,3.3\n", {"data.csv", "sigma_b", "NaN"}},
       }) {
    fs::path data = write("data.csv", c.text);
    fs::path out = dir_ / "fit.json", curve = dir_ / "curve.csv";
    expect_refused("fit table: " + c.name,
                   "fit janssen-sqrt --data " + q(data) + " --x N --y sigma_b --out " + q(out) + " --curve " + q(curve),
                   c.expect, {out, curve});
  }
}

TEST_F(BadInput, LammpsDataGivenAsParticlesFromIsRefusedWithFileLine) {
  const std::string head =
      "LAMMPS data file\n\n2 atoms\n2 atom types\n\n-50 50 xlo xhi\n-50 50 ylo yhi\n-50 50 zlo zhi\n\n";
  const std::string one_atom_head =
      "LAMMPS data file\n\n1 atoms\n2 atom types\n\n-50 50 xlo xhi\n-50 50 ylo yhi\n-50 50 zlo zhi\n\n";
  for (const Case& c : std::vector<Case>{
           {"truncated Atoms line", head + "Atoms # sphere\n\n1 1 1 1.9098593171027443 0 0 0.5\n2 1 1 1.90985",
            {"grains.data:13", "an Atoms line needs id type diameter density x y z"}},
           {"cut before the atoms", head, {"grains.data", "no atoms found"}},
           {"wrong atom style", head + "Atoms # atomic\n\n1 1 0 0 0.5\n2 1 1.5 0 0.5\n",
            {"grains.data:10", "only atom_style sphere"}},
           {"not a number", head + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5\n2 1 1 1.9 1.5 zero 0.5\n",
            {"grains.data:13", "'zero' is not a number"}},
           // Found by fuzz_lammps in CI: a nan coordinate was read, and nan != nan broke its round trip.
           {"a nan coordinate", head + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5\n2 1 1 1.9 nan 0 0.5\n",
            {"grains.data:13", "'nan' is not a finite number"}},
           {"an infinite velocity", head + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5\n2 1 1 1.9 3 0 0.5\n\nVelocities\n\n2 0 inf 0 0 0 0\n",
            {"grains.data:17", "'inf' is not a finite number"}},
           {"a grain of radius 0 in a dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z radius\n2 1.0 0 0.5 0\n",
            {"grains.data:6", "atom 2 has diameter 0", "both must be positive"}},
           {"a negative density", head + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5\n2 1 1 -1.9 3 0 0.5\n",
            {"grains.data:13", "atom 2 has diameter 1 and mass -0.99", "both must be positive"}},
           {"velocity of no atom", head + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5\n\nVelocities\n\n7 0 0 0 0 0 0\n",
            {"grains.data:16", "velocity for unknown atom 7"}},
           {"grain below the floor", one_atom_head + "Atoms # sphere\n\n1 1 1 1.9 0 0 -2.0\n",
            {"particles.from", "grains.data", "outside the cell"}},
           {"overlapping grains", head + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5\n2 1 1 1.9 0.2 0 0.5\n",
            {"particles.from", "grains.data", "overlaps"}},
           {"one id twice", head + "Atoms # sphere\n\n4 1 1 1.9 0 0 0.5\n4 1 1 1.9 3.0 0 0.5\n",
            {"grains.data:13", "atom id 4 appears twice (first at line 12)"}},
           {"fractional id", head + "Atoms # sphere\n\n1.5 1 1 1.9 0 0 0.5\n", {"grains.data:12", "atom id '1.5' is not a positive whole number"}},
           // Type 1 moves and type 2 is fixed, in data files and dumps alike (docs/outputs.md):
           // a third type was frozen, or set free, without a word.
           {"a third atom type", head + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5\n2 3 1 1.9 3.0 0 0.5\n",
            {"grains.data:13", "atom type '3'", "type 1 (a moving grain) and type 2 (a fixed grain) only"}},
           {"a third atom type in a dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id type x y z\n1 7 0 0 0.5\n",
            {"grains.data:6", "atom type '7'"}},
           // Found by fuzz_lammps in CI: the second section silently replaced the first.
           {"two ATOMS sections in one dump snapshot",
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z\n1 0 0 0.5\nITEM: ATOMS id x y z\n1 2 0 0.5\n",
            {"grains.data:7", "a second ITEM: ATOMS section in one snapshot"}},
           {"a dump whose first line is not ITEM: TIMESTEP",
            "ITEM: TIMES\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z\n1 0 0 0.5\n",
            {"grains.data:3", "before any ITEM: TIMESTEP"}},
           {"two atom counts in one dump snapshot",
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS id x y z\n1 0 0 0.5\n",
            {"grains.data:5", "a second ITEM: NUMBER OF ATOMS in one snapshot"}},
           {"one id twice in a dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: ATOMS id x y z\n3 0 0 0.5\n3 2 0 0.5\n",
            {"grains.data:7", "atom id 3 appears twice (first at line 6)"}},
       }) {
    expect_particles_refused(c);
  }
}

// A directory, a device or a FIFO where a file belongs is refused at once: /dev/zero given as
// a scene, a campaign's base, a fit table or particles.from was once read without end.
TEST_F(BadInput, DevicesDirectoriesAndPipesAreNotInputFiles) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path out = dir_ / "out";
  for (const fs::path& bad : {fs::path("/dev/zero"), fifo, dir_}) {
    const std::string kind = fs::is_directory(bad) ? "is a directory" : "is not a regular file";
    expect_refused("scene " + bad.string(), "run " + q(bad) + " --out " + q(out) + " --quiet", {bad.string(), kind}, {out});
    fs::path camp = write("camp.toml", "name = \"c\"\nbase = \"" + bad.string() + "\"\n");
    expect_refused("campaign base " + bad.string(), "campaign " + q(camp) + " --out " + q(out) + " --quiet", {bad.string(), kind}, {out});
    expect_refused("fit data " + bad.string(), "fit janssen --data " + q(bad) + " --x N --y s --out " + q(out) + " --quiet",
                   {bad.string(), kind}, {out});
    fs::path scene = write("scene.toml", "protocol = \"free\"\nparticles.from = \"" + bad.string() + "\"\n[run]\nduration = 0.01\n");
    expect_refused("particles.from " + bad.string(), "run " + q(scene) + " --out " + q(out) + " --quiet", {bad.string(), kind}, {out});
  }
}

// The good versions of the same inputs run, so the refusals above are about what is wrong.
TEST_F(BadInput, TheGoodVersionsAreAccepted) {
  fs::path data = write("grains.data",
                        "LAMMPS data file\n\n2 atoms\n2 atom types\n\n-50 50 xlo xhi\n-50 50 ylo yhi\n-50 50 zlo zhi\n\n"
                        "Atoms # sphere\n\n1 1 1 1.9098593171027443 0 0 0.5\n2 1 1 1.9098593171027443 1.5 0 0.5\n");
  fs::path scene = write("scene.toml", "protocol = \"free\"\nparticles.from = \"" + data.string() +
                                           "\"\n[run]\nduration = 0.01\n[[plane]]\nname = \"floor\"\n"
                                           "point = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n");
  auto r = run_hscell("run " + q(scene) + " --out " + q(dir_ / "out") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "scene.toml"));

  fs::path csv = write("data.csv", "N,sigma_b\n200,1.2\n400,2.1\n600,2.8\n800,3.3\n1000,3.6\n1200,3.8\n");
  auto f = run_hscell("fit janssen --data " + q(csv) + " --x N --y sigma_b --out " + q(dir_ / "fit.json") + " --quiet");
  EXPECT_EQ(f.exit_code, 0) << f.output;
  EXPECT_TRUE(fs::exists(dir_ / "fit.json"));
}

// Issue 19: a header count never compared with the body let a truncated file run with 52 of 960
// atoms and a cut coordinate, exit 0; 99999999999 and -5 atoms were accepted.
TEST_F(BadInput, LammpsFilesCutShortOrMiscountedAreRefused) {
  auto head = [](const std::string& count) {
    return "LAMMPS data file\n\n" + count + " atoms\n2 atom types\n\n-50 50 xlo xhi\n-50 50 ylo yhi\n-50 50 zlo zhi\n\n";
  };
  const std::string atoms = "Atoms # sphere\n\n1 1 1 1.9098593171027443 0 0 0.5\n2 1 1 1.9098593171027443 1.5 0 0.5\n";
  const std::string dump_head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n";
  for (const Case& c : std::vector<Case>{
           {"more atoms declared", head("960") + atoms, {"grains.data:3", "declares 960 atoms, the Atoms section has 2", "truncated"}},
           {"huge count", head("99999999999") + atoms, {"grains.data:3", "atom count 99999999999 is more than"}},
           {"negative count", head("-5") + atoms, {"grains.data:3", "atom count '-5' is not a whole number"}},
           {"no count", "LAMMPS data file\n\n" + atoms, {"grains.data", "no 'N atoms' line"}},
           {"cut mid-number", head("2") + atoms.substr(0, atoms.size() - 2), {"grains.data:13", "no end of line", "truncated"}},
           {"velocities cut short", head("2") + atoms + "\nVelocities\n\n1 0 0 0 0 0 0\n",
            {"grains.data:3", "the Velocities section has 1"}},
           {"unknown atom type", head("2") + "Atoms # sphere\n\n1 3 1 1.9 0 0 0.5\n2 1 1 1.9 1.5 0 0.5\n",
            {"grains.data:12", "atom type '3'"}},
           {"extra column", head("2") + "Atoms # sphere\n\n1 1 1 1.9 0 0 0.5 7\n2 1 1 1.9 1.5 0 0.5\n",
            {"grains.data:12", "this one has 8 values"}},
           {"dump cut short", dump_head + "3\nITEM: ATOMS id x y z\n1 0 0 0.5\n2 1.5 0 0.5\n",
            {"grains.data:4", "declares 3 atoms, its ITEM: ATOMS section has 2"}},
           {"dump cut mid-line", dump_head + "2\nITEM: ATOMS id x y z\n1 0 0 0.5\n2 1.5 0 0.", {"grains.data:7", "no end of line"}},
           {"dump huge count", dump_head + "99999999999\nITEM: ATOMS id x y z\n1 0 0 0.5\n", {"grains.data:4", "more than"}},
       }) {
    expect_particles_refused(c);
  }
}

// `fit --out DIR` once exited 1 with a raw filesystem error; with --curve DIR the JSON was
// already written. Every output path is checked before the fit.
TEST_F(BadInput, FitOutputPathsAreCheckedBeforeAnyWork) {
  fs::path csv = write("data.csv", "N,sigma_b\n200,1.2\n400,2.1\n600,2.8\n800,3.3\n1000,3.6\n1200,3.8\n");
  const std::string fit = "fit janssen --data " + q(csv) + " --x N --y sigma_b --quiet";
  fs::path json = dir_ / "fit.json";
  expect_refused("--out a folder", fit + " --out " + q(dir_), {"--out " + dir_.string(), "is a folder"}, {});
  expect_refused("--out in a missing folder", fit + " --out " + q(dir_ / "missing" / "fit.json"),
                 {"--out", "missing", "does not exist"}, {dir_ / "missing"});
  expect_refused("--curve a folder", fit + " --out " + q(json) + " --curve " + q(dir_), {"--curve", "is a folder"}, {json});
}

// `hscell model` took --atol -1, nan, 0 and 1e300 (13% wrong, exit 0), and --mu_w 1e308 ended in
// exit 1; every parameter is checked like a scene key.
TEST_F(BadInput, ModelParametersAndTolerancesAreChecked) {
  fs::path out = dir_ / "profile.csv";
  for (const char* atol : {"-1", "nan", "0", "1e300"})
    expect_refused(std::string("--atol ") + atol, std::string("model slab --atol ") + atol + " --out " + q(out), {"--atol", "must be positive"}, {out});
  expect_refused("--mu_w 1e308", "model slab --mu_w 1e308 --out " + q(out), {"--mu_w", "between 0 and 100"}, {out});
  expect_refused("--kappa -1", "model heap --theta 25 --kappa -1 --out " + q(out), {"--kappa", "between 0 and 100"}, {out});
  expect_refused("--rho 0", "model slab --rho 0 --out " + q(out), {"--rho"}, {out});
  // Each of these overflowed the stress scale and ended in a solver failure, exit 1.
  expect_refused("--rho 1e308", "model slab --rho 1e308 --out " + q(out), {"--rho", "between 1e-100 and 1e+100"}, {out});
  expect_refused("--g 1e308", "model slab --g 1e308 --out " + q(out), {"--g", "between 1e-100 and 1e+100"}, {out});
  expect_refused("--N 1e308", "model heap --theta 25 --N 1e308 --out " + q(out), {"--N", "between 1e-100 and 1e+100"}, {out});
  expect_refused("--depth nan", "model slab --depth nan --out " + q(out), {"--depth"}, {out});
  expect_refused("--out a folder", "model slab --out " + q(dir_), {"--out", "is a folder"}, {});
  auto ok = run_hscell("model slab --atol 1e-9 --out " + q(out) + " --quiet");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}
