// End-to-end: the hscell binary's `model` subcommand, its CSV contract, --from-run and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "common/csv_table.hpp"
#include "continuum/janssen_law.hpp"

namespace fs = std::filesystem;
using hscell::CsvTable;

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `hscell model ARGS` with stdout and stderr captured in files beside the test.
Result hscell_model(const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("hscell_model_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(HSCELL_BINARY) + " model " + args + " >" + (dir / "out").string() +
                          " 2>" + (dir / "err").string();
  Result r;
  int status = std::system(cmd.c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  return r;
}

const std::string fixture = std::string(HSCELL_SOURCE_DIR) + "/tests/continuum/data/pour_w6";

}  // namespace

TEST(ModelCli, SlabProfileIsTheAnalyticJanssenCurve) {
  Result r = hscell_model("slab --w 6 --kappa 0.51 --mu_w 0.5 --packing 0.6 --depth 80 --points 9");
  ASSERT_EQ(r.code, 0) << r.err;
  CsvTable t = CsvTable::parse(r.out, "stdout");
  ASSERT_EQ(t.columns(), (std::vector<std::string>{"z", "sigma_zz", "sigma_h"}));
  ASSERT_EQ(t.rows(), 9u);
  const double rho = 0.6 * 6 / M_PI, l = 6 / (2 * 0.51 * 0.5);
  for (std::size_t i = 1; i < t.rows(); ++i) {
    double exact = hscell::continuum::janssen_sigma(t.at(i, 0), rho, l);
    EXPECT_NEAR(t.at(i, 1), exact, 1e-8 * exact);
    EXPECT_NEAR(t.at(i, 2), 0.51 * t.at(i, 1), 1e-12 * exact);
  }
  EXPECT_NE(r.err.find("l = 11.76"), std::string::npos) << r.err;
}

TEST(ModelCli, OutFileIsWrittenAndHydrostaticLayerApplies) {
  const fs::path out = fs::temp_directory_path() / ("hscell_model_hydro_" + std::to_string(::getpid()) + ".csv");
  Result r = hscell_model("hydrostatic --z0 10 --depth 10 --points 3 --rho 1.2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  CsvTable t = CsvTable::read(out);
  EXPECT_NEAR(t.at(2, 1), 1.2 * 10.0, 1e-9);  // still hydrostatic at z0
  fs::remove(out);
}

TEST(ModelCli, HeapFromRunPredictsEveryBatchBesideTheMeasurement) {
  Result r = hscell_model("heap --from-run " + fixture);
  ASSERT_EQ(r.code, 0) << r.err;
  CsvTable t = CsvTable::parse(r.out, "stdout");
  CsvTable dem = CsvTable::read(fixture + "/batches.csv");
  ASSERT_EQ(t.rows(), dem.rows() - 1);  // the empty cell (N = 0) has no pile to predict
  for (const char* c : {"batch", "N", "F_b", "F_v", "F_s", "L", "H", "sigma_b", "sigma_v", "sigma_s",
                        "kappa", "weight", "wall_friction_z", "dem_sigma_b", "dem_kappa"})
    EXPECT_TRUE(t.has_column(c)) << c;
  const auto N = t.column("N"), Fb = t.column("F_b"), fr = t.column("wall_friction_z");
  const auto dem_N = dem.column("N"), dem_sb = dem.column("sigma_b");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    EXPECT_EQ(N[i], dem_N[i + 1]);
    EXPECT_NEAR((Fb[i] + fr[i]) / N[i], 1.0, 1e-8);
    EXPECT_EQ(t.column("dem_sigma_b")[i], dem_sb[i + 1]);
  }
  // w and mu_w come from scene.toml (summary.json's are 99 in the fixture), kappa from summary.json.
  EXPECT_NE(r.err.find("w: scene.toml cell.w"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("w 6,"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("kappa 0.474719"), std::string::npos) << r.err;
}

TEST(ModelCli, HeapFromRunWithTheFixturesLocalKappaReproducesItsCurve) {
  // The fixture is the analytic heap of local kappa 0.55 with F_b scaled by 1 + 0.03 sin(1.7 batch).
  Result r = hscell_model("heap --from-run " + fixture + " --kappa 0.55");
  ASSERT_EQ(r.code, 0) << r.err;
  CsvTable t = CsvTable::parse(r.out, "stdout");
  const auto batch = t.column("batch"), sb = t.column("sigma_b"), dem_sb = t.column("dem_sigma_b");
  const auto sv = t.column("sigma_v"), dem_sv = t.column("dem_sigma_v");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    EXPECT_NEAR(sb[i] / dem_sb[i], 1.0 / (1.0 + 0.03 * std::sin(1.7 * batch[i])), 1e-8) << batch[i];
    EXPECT_NEAR(sv[i] / dem_sv[i], 1.0, 1e-8) << batch[i];
  }
}

TEST(ModelCli, CalibratedKappaReproducesTheMeasuredRatio) {
  Result r = hscell_model("heap --from-run " + fixture + " --calibrate-kappa");
  ASSERT_EQ(r.code, 0) << r.err;
  CsvTable t = CsvTable::parse(r.out, "stdout");
  const std::size_t last = t.rows() - 1;
  EXPECT_NEAR(t.column("kappa")[last], t.column("dem_kappa")[last], 1e-8);
  EXPECT_NE(r.err.find("calibrated"), std::string::npos);
}

TEST(ModelCli, HeapFromParametersAndOverrides) {
  Result r = hscell_model("heap --theta 25 --N 1000,40000 --mu_w 0");
  ASSERT_EQ(r.code, 0) << r.err;
  CsvTable t = CsvTable::parse(r.out, "stdout");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_NEAR(t.column("F_b")[1], 40000.0, 1e-6);  // no wall friction: the bottom carries all
  Result o = hscell_model("heap --from-run " + fixture + " --mu_w 0 --N 40000");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NEAR(CsvTable::parse(o.out, "stdout").column("F_b")[0], 40000.0, 1e-6);
}

TEST(ModelCli, BadInputExitsWithCode2AndSaysWhy) {
  struct Bad {
    std::string args, says;
  };
  for (const Bad& b : std::vector<Bad>{
           {"sleb", "did you mean 'slab'"},
           {"slab --kappa -0.2", "kappa"},
           {"slab --mu_w -1", "mu_w"},
           {"slab --w 0", "w"},
           {"column --a 3", "--b"},
           {"slab --theta 20", "--theta"},
           {"heap", "--theta"},
           {"heap --theta 95", "theta_deg"},
           {"heap --from-run /no/such/run", "no such run folder"},
           {"slab --method rk4", "--method"},
           {"slab --kappa-table /no/such.csv", "no/such.csv"},
       }) {
    Result r = hscell_model(b.args);
    EXPECT_EQ(r.code, 2) << b.args << ": " << r.err;
    EXPECT_NE(r.err.find(b.says), std::string::npos) << b.args << ": " << r.err;
  }
  // A run folder without its scene.toml: the cell is read from there only (summary.json does
  // not hold it), so the message names it.
  const fs::path bare = fs::temp_directory_path() / "hscell_model_no_scene";
  fs::remove_all(bare);
  fs::create_directories(bare);
  for (const char* f : {"summary.json", "batches.csv"}) fs::copy_file(fs::path(fixture) / f, bare / f);
  Result r = hscell_model("heap --from-run " + bare.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("scene.toml: missing"), std::string::npos) << r.err;
  fs::remove_all(bare);
}

TEST(ModelCli, SlabFromRunUsesTheRunsCellFrictionKappaAndDensity) {
  // The fixture: w = 6 and mu_w = 0.5 in scene.toml, kappa 0.47471913177883507 and packing 0.58
  // in summary.json; the same profile as with every value given by hand.
  Result from = hscell_model("slab --from-run " + fixture + " --depth 30 --points 7");
  ASSERT_EQ(from.code, 0) << from.err;
  const double rho = 0.58 * 6.0 / M_PI;
  std::ostringstream by_hand;
  by_hand.precision(17);
  by_hand << "slab --w 6 --mu_w 0.5 --kappa 0.47471913177883507 --rho " << rho << " --depth 30 --points 7";
  Result hand = hscell_model(by_hand.str());
  ASSERT_EQ(hand.code, 0) << hand.err;
  EXPECT_EQ(from.out, hand.out);
  // An explicit flag wins over the run's value.
  Result other = hscell_model("slab --from-run " + fixture + " --kappa 0.3 --depth 30 --points 7");
  ASSERT_EQ(other.code, 0) << other.err;
  EXPECT_NE(other.out, from.out);
  // With the run's profile.csv, the model goes as deep as the measured profile.
  const fs::path copy = fs::temp_directory_path() / ("hscell_model_run_" + std::to_string(::getpid()));
  fs::remove_all(copy);
  fs::copy(fixture, copy, fs::copy_options::recursive);
  std::ofstream(copy / "profile.csv") << "z,sigma_zz,height,sigma_zz_kinetic\n0.1,0.05,12.4,0\n12.5,7.0,0,0\n";
  Result deep = hscell_model("slab --from-run " + copy.string() + " --points 5");
  ASSERT_EQ(deep.code, 0) << deep.err;
  CsvTable t = CsvTable::parse(deep.out, "stdout");
  EXPECT_DOUBLE_EQ(t.column("z").back(), 12.5);
  fs::remove_all(copy);
  // The column model has no run to read.
  EXPECT_EQ(hscell_model("column --a 4 --b 6 --from-run " + fixture).code, 2);
}
