// `hscell fit` end to end on the example tables of fitting/README.md: exit codes, the JSON
// contract, the curve file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "common/csv_table.hpp"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code;
  std::string err;
};

class CliFit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hscell_fit_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun hscell(const std::string& args) {
    std::string err = (dir_ / "stderr.txt").string();
    std::string cmd = std::string(HSCELL_BINARY) + " fit " + args + " > " + (dir_ / "stdout.txt").string() + " 2> " + err;
    int status = std::system(cmd.c_str());
    std::ifstream f(err);
    std::stringstream ss;
    ss << f.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
  }
  nlohmann::json json(const std::string& name) {
    std::ifstream f(dir_ / name);
    return nlohmann::json::parse(f);
  }
  std::string example(const std::string& name) { return std::string(HSCELL_SOURCE_DIR) + "/fitting/examples/" + name; }
  fs::path dir_;
};

TEST_F(CliFit, CourrechFitsThetaOfWAndWritesTheContract) {
  std::string out = (dir_ / "c.json").string(), curve = (dir_ / "c.csv").string();
  CliRun r = hscell("courrech --data " + example("theta_w.csv") + " --x cell.w --y theta_deg --yerr theta_deg_err --out " +
                 out + " --curve " + curve);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = json("c.json");
  for (const char* key : {"model", "params", "stderr", "covariance", "chi2", "dof", "aic", "converged", "iterations"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["model"], "courrech");
  // Traced to the table and the code (issue 17).
  EXPECT_EQ(j["data"], example("theta_w.csv"));
  EXPECT_FALSE(j["hscell_version"].get<std::string>().empty());
  EXPECT_FALSE(j["git_commit"].get<std::string>().empty());
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["dof"], 7);
  EXPECT_FALSE(j["errors_scaled"].get<bool>());
  // The example was drawn from theta_inf = 21.5, B = 1.5 (fitting/examples/make_examples.py).
  EXPECT_NEAR(j["params"]["theta_inf"].get<double>(), 21.5, 3 * j["stderr"]["theta_inf"].get<double>());
  EXPECT_NEAR(j["params"]["B"].get<double>(), 1.5, 3 * j["stderr"]["B"].get<double>());
  double se = j["stderr"]["B"].get<double>();
  EXPECT_NEAR(j["covariance"][1][1].get<double>(), se * se, 1e-12 * se * se);
  hscell::CsvTable c = hscell::CsvTable::read(curve);
  EXPECT_EQ(c.rows(), 200u);
  EXPECT_EQ(c.columns(), (std::vector<std::string>{"cell.w", "theta_deg", "theta_deg_stderr"}));
}

TEST_F(CliFit, ExponentialAndCourrechAreComparedByAicOnTheSameData) {
  std::string args = " --data " + example("theta_w.csv") + " --x cell.w --y theta_deg --yerr theta_deg_err --out ";
  ASSERT_EQ(hscell("exponential" + args + (dir_ / "e.json").string()).exit_code, 0);
  ASSERT_EQ(hscell("courrech" + args + (dir_ / "c.json").string()).exit_code, 0);
  // The data follow Courrech's law: it wins with one parameter fewer.
  EXPECT_LT(json("c.json")["aic"].get<double>(), json("e.json")["aic"].get<double>());
}

TEST_F(CliFit, JanssenFitsSigmaBOfNFromBatchesCsv) {
  CliRun r = hscell("janssen-sqrt --data " + example("batches.csv") + " --x N --y sigma_b --out " + (dir_ / "j.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = json("j.json");
  EXPECT_TRUE(j["errors_scaled"].get<bool>());
  // Drawn from y_sat = 3.2, l = 28 sqrt(grains).
  EXPECT_NEAR(j["params"]["y_sat"].get<double>(), 3.2, 3 * j["stderr"]["y_sat"].get<double>());
  EXPECT_NEAR(j["params"]["l"].get<double>(), 28.0, 3 * j["stderr"]["l"].get<double>());
  EXPECT_EQ(hscell("janssen --data " + example("batches.csv") + " --x N --y sigma_b").exit_code, 0);
}

// Issue 17: the same table as a spreadsheet writes it (byte-order mark, every field quoted,
// CRLF) fits to the same numbers; it used to say "no column 'N' (did you mean '"N"'?)".
TEST_F(CliFit, QuotedHeadersAndAByteOrderMarkFitLikeThePlainTable) {
  hscell::CsvTable plain = hscell::CsvTable::read(example("batches.csv"));
  std::string quoted = "\xEF\xBB\xBF";
  for (std::size_t j = 0; j < plain.columns().size(); ++j) quoted += (j ? ",\"" : "\"") + plain.columns()[j] + "\"";
  quoted += "\r\n";
  for (std::size_t i = 0; i < plain.rows(); ++i) {
    for (std::size_t j = 0; j < plain.columns().size(); ++j) quoted += (j ? ",\"" : "\"") + hscell::format_double(plain.at(i, j)) + "\"";
    quoted += "\r\n";
  }
  std::ofstream(dir_ / "quoted.csv", std::ios::binary) << quoted;
  CliRun a = hscell("janssen-sqrt --data " + example("batches.csv") + " --x N --y sigma_b --out " + (dir_ / "a.json").string());
  CliRun b = hscell("janssen-sqrt --data " + (dir_ / "quoted.csv").string() + " --x N --y sigma_b --out " + (dir_ / "b.json").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(json("a.json")["params"], json("b.json")["params"]);
}

TEST_F(CliFit, UnknownColumnIsExit2NamingIt) {
  CliRun r = hscell("janssen --data " + example("batches.csv") + " --x N --y sigma_bb");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no column 'sigma_bb' (did you mean 'sigma_b'?)"), std::string::npos) << r.err;
}

TEST_F(CliFit, UnknownModelIsExit2NamingIt) {
  CliRun r = hscell("courech --data " + example("theta_w.csv") + " --x cell.w --y theta_deg");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown model 'courech' (did you mean 'courrech'?)"), std::string::npos) << r.err;
}

TEST_F(CliFit, BadDataIsExit2) {
  std::ofstream(dir_ / "bad.csv") << "w,theta\n4,30\n6,28\n8,nan\n";
  CliRun r = hscell("courrech --data " + (dir_ / "bad.csv").string() + " --x w --y theta");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(CliFit, NonConvergenceIsExit1WithNoNumbersInTheJson) {
  CliRun r = hscell("exponential --data " + example("theta_w.csv") + " --x cell.w --y theta_deg --max-iter 1 --out " +
                 (dir_ / "f.json").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
  nlohmann::json j = json("f.json");
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_TRUE(j["params"].is_null());
  EXPECT_TRUE(j["stderr"].is_null());
  EXPECT_TRUE(j["aic"].is_null());
}

}  // namespace
