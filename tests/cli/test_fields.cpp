// The 2-D fields of a pour as a user gets them: output.field_every writes fields/ CSV and .vti
// per batch without changing a result (batches.csv byte for byte), the .vti opens in the VTK
// library's reader with the CSV's grid and numbers, the CSV integrates to the batch's N m and
// F_b, and `hscell plot fields` draws them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "common/csv_table.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using hscell::testing::fresh_dir;
using hscell::testing::read_text;
using hscell::testing::run_hscell;

namespace {

const std::string kPour =
    " --set pour.grains=60 --set pour.batch=30 --set cell.length=20 --set cell.height=15 --quiet --threads 1";

double sum_of(const hscell::CsvTable& t, const std::string& col) {
  double s = 0;
  for (double v : t.column(col)) s += v;
  return s;
}

}  // namespace

TEST(Fields, APourWritesFieldsThatOpenInVtkAndChangeNoResult) {
  const fs::path dir = fresh_dir("fields_pour");
  auto with = run_hscell("run --out '" + (dir / "with").string() + "'" + kPour + " --set output.field_every=1");
  ASSERT_EQ(with.exit_code, 0) << with.output;
  auto without = run_hscell("run --out '" + (dir / "without").string() + "'" + kPour);
  ASSERT_EQ(without.exit_code, 0) << without.output;
  EXPECT_EQ(read_text(dir / "with" / "batches.csv"), read_text(dir / "without" / "batches.csv"));
  EXPECT_FALSE(fs::exists(dir / "without" / "fields"));
  const auto batches = hscell::CsvTable::read(dir / "with" / "batches.csv");
  ASSERT_EQ(batches.rows(), 2u);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "with" / "fields")) {
    ++files;
    EXPECT_TRUE(e.path().extension() == ".csv" || e.path().extension() == ".vti") << e.path();  // no temporaries left
  }
  EXPECT_EQ(files, 4u);
  const double w = 6.0;  // cell.w, the default
  for (std::size_t row = 0; row < batches.rows(); ++row) {
    char name[32];
    std::snprintf(name, sizeof name, "batch_%05zu", row + 1);
    SCOPED_TRACE(name);
    const auto f = hscell::CsvTable::read(dir / "with" / "fields" / (std::string(name) + ".csv"));
    const std::vector<std::string> cols = {"x", "z", "n", "rho", "vx", "vy", "vz", "sigma_xx", "sigma_yy", "sigma_zz",
                                           "sigma_xy", "sigma_xz", "sigma_yz", "ratio_yy_zz", "ratio_xx_zz",
                                           "sigma_zz_kinetic", "side_normal", "side_shear_z", "bottom_fz", "spacer_fx"};
    EXPECT_EQ(f.columns(), cols);
    const double h = f.at(1, 0) - f.at(0, 0);
    EXPECT_EQ(h, 1.0);  // output.field_grid's default
    // The grid sums are the totals (stress_field.hpp): the poured mass and the bottom's load.
    const double N = batches.at(row, batches.column_index("N")), Fb = batches.at(row, batches.column_index("F_b"));
    EXPECT_NEAR(sum_of(f, "rho") * h * h * w, N, 1e-9 * N);
    EXPECT_NEAR(sum_of(f, "bottom_fz") * h * h * w, Fb, 1e-9 * Fb);
    // The VTK library reads the same grid and numbers.
    const std::string script = (fs::path(HSCELL_SOURCE_DIR) / "tests" / "cli" / "scripts" / "check_vti_fields.py").string();
    const fs::path vti = dir / "with" / "fields" / (std::string(name) + ".vti");
    FILE* pipe = ::popen(("/usr/bin/python3 '" + script + "' '" + vti.string() + "' 2>&1").c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    ASSERT_EQ(::pclose(pipe), 0) << out;
    std::map<std::string, std::vector<std::string>> said;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::string key, word;
      words >> key;
      if (key == "sum") words >> key, key = "sum " + key;
      while (words >> word) said[key].push_back(word);
    }
    std::size_t nx = 0;
    while (nx < f.rows() && f.at(nx, 1) == f.at(0, 1)) ++nx;
    EXPECT_EQ(said["dims"], (std::vector<std::string>{std::to_string(nx), "1", std::to_string(f.rows() / nx)})) << out;
    EXPECT_EQ(std::stod(said["origin"].at(0)), f.at(0, 0));
    EXPECT_EQ(std::stod(said["origin"].at(2)), f.at(0, 1));
    EXPECT_EQ(std::stod(said["spacing"].at(0)), h);
    EXPECT_NEAR(std::stod(said["sum rho"].at(0)), sum_of(f, "rho"), 1e-12 * sum_of(f, "rho"));
    EXPECT_NEAR(std::stod(said["sum bottom_fz"].at(0)), sum_of(f, "bottom_fz"), 1e-12 * sum_of(f, "bottom_fz"));
    EXPECT_EQ(std::stod(said["time"].at(0)), batches.at(row, batches.column_index("t")));
    for (const char* a : {"rho", "velocity", "sigma_zz", "ratio_xx_zz", "side_normal"})
      EXPECT_NE(std::find(said["arrays"].begin(), said["arrays"].end(), a), said["arrays"].end()) << a << "\n" << out;
  }
  // The figure: the last batch's maps.
  auto p = run_hscell("plot fields --no-pdf --data '" + (dir / "with").string() + "' --out '" + (dir / "figs").string() + "'");
  EXPECT_EQ(p.exit_code, 0) << p.output;
  EXPECT_GT(fs::exists(dir / "figs" / "fields.png") ? fs::file_size(dir / "figs" / "fields.png") : 0u, 5000u) << p.output;
  EXPECT_EQ(read_text(dir / "figs" / "logs" / "fields.log").find("warning"), std::string::npos);
  EXPECT_NE(read_text(dir / "figs" / "logs" / "run_tables" / "fields.dat").find("batch_00002.csv"), std::string::npos);
  // A run without fields has nothing to draw, and says which key writes them.
  auto none = run_hscell("plot fields --no-pdf --data '" + (dir / "without").string() + "'");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.output.find("output.field_every"), std::string::npos) << none.output;
  fs::remove_all(dir);
}
