// hscell run end to end: the files of the contract (docs/outputs.md), and bad input refused with
// exit code 2, a message naming the key, and no output folder.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/csv_table.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

TEST(RunCli, FreeRunWritesTheContractFiles) {
  fs::path dir = fresh_dir("free");
  fs::path scene = fs::path(HSCELL_SOURCE_DIR) / "scenes" / "two_grains.toml";
  auto r = run_hscell("run '" + scene.string() + "' --out '" + dir.string() + "' --set output.walls_every=10 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "scene.toml"));
  auto traj = hscell::CsvTable::read(dir / "trajectory.csv");
  EXPECT_EQ(hscell::CsvTable::header_line(traj.columns()), "step,t,id,x,y,z,vx,vy,vz,wx,wy,wz\n");
  // 0.2 time units at dt 0.002, a row per particle every 10 steps, and the initial state.
  EXPECT_EQ(traj.rows(), 2u * (100 / 10 + 1));
  EXPECT_EQ(traj.at(1, traj.column_index("x")), 1.01);
  // Head-on and equal: momentum zero throughout, so the grains move symmetrically.
  std::size_t last = traj.rows() - 1;
  EXPECT_NEAR(traj.at(last, traj.column_index("vx")) + traj.at(last - 1, traj.column_index("vx")), 0.0, 1e-12);
  EXPECT_TRUE(fs::exists(dir / "walls.csv"));  // no walls in this scene: header only
  auto j = nlohmann::json::parse(read_text(dir / "summary.json"));
  for (const char* k : {"steps", "particle_steps", "wall_time_s", "ns_per_particle_step", "grains_lost"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["steps"], 100);
  // The resolved scene runs again to the same result.
  fs::path again = fresh_dir("free_again");
  auto r2 = run_hscell("run '" + (dir / "scene.toml").string() + "' --out '" + again.string() + "' --quiet");
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(read_text(again / "trajectory.csv"), read_text(dir / "trajectory.csv"));
  fs::remove_all(dir);
  fs::remove_all(again);
}

TEST(RunCli, TinyPourWritesBatchesAndSummary) {
  fs::path dir = fresh_dir("pour");
  auto r = run_hscell("run --out '" + dir.string() +
                      "' --set pour.grains=60 --set pour.batch=30 --set cell.length=20 --set cell.height=15 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("kappa"), std::string::npos);
  auto b = hscell::CsvTable::read(dir / "batches.csv");
  const char* contract = "batch,N,t,F_b,F_v_front,F_v_rear,F_v,F_s,L,H,theta_deg,sigma_b,sigma_v,sigma_s,kappa,ke_per_grain,weight,wall_friction_z";
  EXPECT_EQ(hscell::CsvTable::header_line(b.columns()).rfind(contract, 0), 0u);
  ASSERT_EQ(b.rows(), 2u);
  EXPECT_EQ(b.at(1, b.column_index("N")), 60.0);
  auto j = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(j["N"], 60);
  EXPECT_EQ(j["complete"], true);
  EXPECT_TRUE(fs::exists(dir / "final.data"));
  fs::remove_all(dir);
}

TEST(RunCli, BadInputExitsTwoNamesTheKeyAndWritesNothing) {
  struct Case {
    std::string args, expect;
  };
  fs::path dir = fresh_dir("bad");
  fs::path scene = fs::path(HSCELL_SOURCE_DIR) / "scenes" / "two_grains.toml";
  for (const Case& c : std::vector<Case>{
           {"--set wall.muu=0.3", "did you mean 'wall.mu'"},
           {"--set run.dt=0.05", "run.dt: 0.05 is above the stability limit"},
           {"--set contact.kn=-1", "contact.kn: must be positive"},
           {"--set output.dump_every=-5", "output.dump_every: must be zero (no frames) or a positive number of steps"},
           {"--set output.contacts_every=-1", "output.contacts_every: must be zero"},
           {"--set output.field_every=-1", "output.field_every: must be zero (no fields)"},
           {"--set output.field_width=0", "output.field_width: must be positive"},
           {"--set output.field_grid=2.5", "output.field_grid: 2.5 is more than twice output.field_width"},
           {"'" + scene.string() + "' --set output.field_every=1", "output.field_every: counts batches"},
           {"'" + scene.string() + "' --set output.trajectory_every=10 --set output.trajectory_ids=[0]",
            "output.trajectory_ids: ids are 1-based"},
           {"--set cell.w=0.5", "cell.w"},
           {"--set pour.grains=abc", "pour.grains"},
           {"'/nonexistent.toml'", "/nonexistent.toml: cannot open scene file"},
           {"--set", "--set"},
           {"--bogus-flag", "bogus"},
           {"'" + scene.string() + "' --set particles.from=/nonexistent.data", "/nonexistent.data: cannot open"},
       }) {
    auto r = run_hscell("run --out '" + dir.string() + "' " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir)) << c.args;
  }
}

TEST(RunCli, HelpAndVersion) {
  auto v = run_hscell("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("hscell 0."), std::string::npos) << v.output;
  auto h = run_hscell("run --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.output.find("--set"), std::string::npos);
  auto none = run_hscell("");
  EXPECT_EQ(none.exit_code, 2);
}
