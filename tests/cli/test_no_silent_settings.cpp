// Issue 17, "what a user feels": settings that used to be ignored without a word are honoured
// or refused naming the protocol; messages say the accepted form; every output is traceable to
// the code and the scene that made it.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "dem/io/lammps_files.hpp"
#include "dem/io/scene_keys.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

fs::path write_scene(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  fs::path p = dir / "scene.in.toml";
  std::ofstream(p) << text;
  return p;
}

// One grain let go 0.2 d above where it would rest on the bottom: whether it ends there says
// whether the scene has the cell's bottom. (Short: a grain falling far gains more energy than
// the watchdog allows a free run, which measures the potential energy from the lowest grain.)
const char* kDroppedGrain =
    "protocol = \"free\"\n[run]\nduration = 1.2\n[[particle]]\nx = [5.0, 3.0, 0.7]\n";

}  // namespace

TEST(NoSilentSettings, AFreeRunNamingTheCellGetsTheCellsWalls) {
  fs::path dir = fresh_dir("free_cell");
  fs::path scene = write_scene(dir / "in", std::string(kDroppedGrain) + "[cell]\nw = 6.0\n");
  auto r = run_hscell("run '" + scene.string() + "' --out '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto j = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  for (const char* wall : {"bottom", "front", "rear", "spacer"}) EXPECT_TRUE(j["walls"].contains(wall)) << wall;
  // It lies on the bottom (centre one radius up, pressed in by its weight / kn), not fallen away.
  std::vector<hscell::dem::ParticleSpec> end = hscell::dem::read_lammps_data(dir / "out" / "final.data");
  ASSERT_EQ(end.size(), 1u);
  EXPECT_NEAR(end[0].x.z, 0.5, 2e-3);
  // The resolved scene keeps the cell: it runs again with the walls.
  EXPECT_NE(read_text(dir / "out" / "scene.toml").find("[cell]"), std::string::npos);

  // Without a [cell] key the free run has only its planes, as before: the grain falls freely.
  fs::path bare = write_scene(dir / "in2", kDroppedGrain);
  auto r2 = run_hscell("run '" + bare.string() + "' --out '" + (dir / "out2").string() + "' --quiet");
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_LT(hscell::dem::read_lammps_data(dir / "out2" / "final.data")[0].x.z, 0.0);
  EXPECT_EQ(read_text(dir / "out2" / "scene.toml").find("[cell]"), std::string::npos);
  // --set of a cell key names the cell as well.
  auto r3 = run_hscell("run '" + bare.string() + "' --set cell.w=6 --out '" + (dir / "out3").string() + "' --quiet");
  ASSERT_EQ(r3.exit_code, 0) << r3.output;
  EXPECT_NEAR(hscell::dem::read_lammps_data(dir / "out3" / "final.data")[0].x.z, 0.5, 2e-3);
  fs::remove_all(dir);
}

TEST(NoSilentSettings, OutputKeysAProtocolCannotWriteAreRefusedNamingIt) {
  fs::path dir = fresh_dir("output_keys");
  fs::path free_scene = fs::path(HSCELL_SOURCE_DIR) / "scenes" / "two_grains.toml";
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : std::vector<Case>{
           {"--set output.trajectory_every=100", "output.trajectory_every: a pour (protocol = \"pour\") writes no trajectory"},
           {"--set output.walls_every=100", "output.walls_every: a pour (protocol = \"pour\") writes no walls.csv"},
           {"'" + free_scene.string() + "' --set output.trajectory_every=0 --set output.trajectory_ids=[1]",
            "output.trajectory_ids: names the particles of trajectory.csv, which output.trajectory_every = 0 does not write"},
           {"'" + free_scene.string() + "' --set output.snapshot_every=1",
            "output.snapshot_every: counts batches, which a free run (protocol = \"free\") has none of"},
       }) {
    auto r = run_hscell("run --out '" + dir.string() + "' " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir)) << c.args;
  }
}

TEST(NoSilentSettings, AFreeRunLeavesItsFinalStateAsAPourDoes) {
  fs::path dir = fresh_dir("free_final");
  fs::path scene = fs::path(HSCELL_SOURCE_DIR) / "scenes" / "two_grains.toml";
  auto r = run_hscell("run '" + scene.string() + "' --out '" + dir.string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<hscell::dem::ParticleSpec> end = hscell::dem::read_lammps_data(dir / "final.data");
  ASSERT_EQ(end.size(), 2u);
  // Head-on and equal: they have bounced apart symmetrically.
  EXPECT_NEAR(end[0].x.x + end[1].x.x, 1.01, 1e-12);
  EXPECT_LT(end[0].v.x, 0.0);
  fs::remove_all(dir);
}

// A pour's snapshot dump read back used to set its rough bottom free (grain 0 started to move)
// where final.data kept it fixed: both now say "type 2 = fixed" and both are read so.
TEST(NoSilentSettings, FixedGrainsStayFixedThroughEveryFileHscellWrites) {
  fs::path dir = fresh_dir("fixed_convention");
  auto r = run_hscell("run --out '" + dir.string() +
                      "' --set pour.grains=30 --set pour.batch=30 --set cell.length=20 --set cell.height=15 "
                      "--set output.snapshot_every=1 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto fixed = [](const std::vector<hscell::dem::ParticleSpec>& ps) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps[i].fixed) out.push_back(i);
    return out;
  };
  auto from_data = fixed(hscell::dem::read_lammps_particles(dir / "final.data"));
  auto from_dump = fixed(hscell::dem::read_lammps_particles(dir / "snapshots" / "batch_00001.dump"));
  EXPECT_GT(from_data.size(), 100u);  // the rough bottom of a 20 x 6 plate
  EXPECT_EQ(from_dump, from_data);
  EXPECT_NE(read_text(dir / "final.data").find("type 2: fixed grain"), std::string::npos);
  fs::remove_all(dir);
}

TEST(NoSilentSettings, MessagesSayTheAcceptedForm) {
  fs::path dir = fresh_dir("forms");
  auto threads = run_hscell("run --threads 0 --out '" + dir.string() + "'");
  EXPECT_EQ(threads.exit_code, 2) << threads.output;
  EXPECT_NE(threads.output.find("--threads: '0' is not a number of threads: give a whole number, 1 or more"),
            std::string::npos)
      << threads.output;
  EXPECT_EQ(threads.output.find("17976931348623157"), std::string::npos) << threads.output;
  auto gravity = run_hscell("run --set gravity=0,0,-1 --out '" + dir.string() + "'");
  EXPECT_EQ(gravity.exit_code, 2) << gravity.output;
  EXPECT_NE(gravity.output.find("'0,0,-1' is not a valid value for gravity, which takes [x, y, z] in TOML syntax, "
                                "e.g. --set gravity=[0.0,0.0,-1.0]"),
            std::string::npos)
      << gravity.output;
  // The form it suggests is read.
  auto ok = run_hscell("run --set gravity=[0.0,0.0,-1.0] --set pour.grains=1 --set run.dt=0.5 --out '" + dir.string() + "'");
  EXPECT_EQ(ok.output.find("gravity"), std::string::npos) << ok.output;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(NoSilentSettings, ACellThatCannotHoldThePourIsRefused) {
  fs::path dir = fresh_dir("small_cell");
  auto r = run_hscell("run --set cell.length=8 --set cell.height=6 --set pour.grains=600 --out '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cell.length: 8 cannot hold pour.grains = 600 in cell.w = 6"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(NoSilentSettings, APourThatLosesItsGrainsExitsOneWithTheNumbers) {
  fs::path dir = fresh_dir("lossy_pour");
  // Long enough to pass the scene check, too short for the heap: grains run off the end.
  auto r = run_hscell("run --set pour.grains=100 --set pour.batch=50 --set cell.length=7 --set pour.box_length=3 "
                      "--set cell.height=15 --quiet --out '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("hscell: error: the pour lost"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left the end of the plate (cell.length = 7)"), std::string::npos) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("lost ([0-9]+) of its 100 grains"))) << r.output;
  auto j = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(std::to_string(j["grains_lost"].get<int>()), m[1].str());
  // Allowed explicitly, the same pour is a success.
  auto ok = run_hscell("run --set pour.grains=100 --set pour.batch=50 --set cell.length=7 --set pour.box_length=3 "
                       "--set cell.height=15 --set pour.max_lost_share=1 --quiet --overwrite --out '" + dir.string() + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  fs::remove_all(dir);
}

TEST(NoSilentSettings, KeysListsEveryKeyOfTheTableWithTypeDefaultAndUnit) {
  auto r = run_hscell("keys");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(r.output);
  std::map<std::string, std::string> lines;
  for (std::string line; std::getline(in, line);) lines[line.substr(0, line.find(' '))] = line;
  for (const hscell::dem::SceneKey& k : hscell::dem::scene_keys()) {
    ASSERT_TRUE(lines.count(std::string(k.name))) << k.name;
    const std::string& line = lines[std::string(k.name)];
    EXPECT_FALSE(k.unit.empty()) << k.name;
    EXPECT_NE(line.find(std::string(k.help)), std::string::npos) << line;
    EXPECT_NE(line.find("  " + std::string(k.unit) + "  "), std::string::npos) << line;
  }
  std::regex gravity(R"(^gravity +\[x, y, z\] +\[0\.0, 0\.0, -1\.0\] +g +)");
  EXPECT_TRUE(std::regex_search(lines["gravity"], gravity)) << lines["gravity"];
  std::regex kt(R"(^contact\.kt +number +571\.42857142857\d* +m g/d +)");
  EXPECT_TRUE(std::regex_search(lines["contact.kt"], kt)) << lines["contact.kt"];
}

TEST(NoSilentSettings, SummaryCarriesVersionCommitAndSceneHash) {
  fs::path dir = fresh_dir("provenance");
  fs::path scene = fs::path(HSCELL_SOURCE_DIR) / "scenes" / "two_grains.toml";
  auto a = run_hscell("run '" + scene.string() + "' --out '" + (dir / "a").string() + "' --quiet");
  auto b = run_hscell("run '" + scene.string() + "' --set run.duration=0.1 --out '" + (dir / "b").string() + "' --quiet");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  auto ja = nlohmann::json::parse(read_text(dir / "a" / "summary.json"));
  auto jb = nlohmann::json::parse(read_text(dir / "b" / "summary.json"));
  auto version = run_hscell("--version");
  EXPECT_NE(version.output.find(ja["hscell_version"].get<std::string>()), std::string::npos) << version.output;
  // Built inside a git checkout: a whole commit id, perhaps marked dirty; from sources without
  // git, "unknown".
  const bool in_git = fs::exists(fs::path(HSCELL_SOURCE_DIR) / ".git");
  EXPECT_TRUE(std::regex_match(ja["git_commit"].get<std::string>(), std::regex(in_git ? "[0-9a-f]{40}(-dirty)?" : "unknown")))
      << ja["git_commit"];
  EXPECT_TRUE(std::regex_match(ja["scene_hash"].get<std::string>(), std::regex("fnv1a64:[0-9a-f]{16}"))) << ja["scene_hash"];
  EXPECT_NE(ja["scene_hash"], jb["scene_hash"]);
  // The hash is that of the scene.toml written beside it: the same scene again gives the same.
  auto c = run_hscell("run '" + (dir / "a" / "scene.toml").string() + "' --out '" + (dir / "c").string() + "' --quiet");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "c" / "summary.json"))["scene_hash"], ja["scene_hash"]);
  fs::remove_all(dir);
}

// `hscell plot all --data runs/x` said "0 drawn, 21 skipped, 0 failed" with exit 0: a run
// folder now draws the figures one pour has the data for, and nothing drawn is exit 1.
TEST(NoSilentSettings, PlotDrawsTheFiguresOneRunHasDataFor) {
  fs::path dir = fresh_dir("plot_run");
  auto r = run_hscell("run --out '" + (dir / "run").string() +
                      "' --set pour.grains=60 --set pour.batch=30 --set cell.length=20 --set cell.height=15 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto p = run_hscell("plot all --no-pdf --data '" + (dir / "run").string() + "' --out '" + (dir / "figs").string() + "'");
  EXPECT_EQ(p.exit_code, 0) << p.output;
  for (const char* fig : {"fig01", "fig02", "fig03", "fig04", "fig05", "fig06", "cmp_profile"}) {
    EXPECT_NE(p.output.find("drew " + (dir / "figs").string() + "/" + fig + ".png"), std::string::npos) << fig << "\n" << p.output;
    EXPECT_GT(fs::exists(dir / "figs" / (std::string(fig) + ".png")) ? fs::file_size(dir / "figs" / (std::string(fig) + ".png")) : 0u,
              5000u)
        << fig;
    EXPECT_EQ(read_text(dir / "figs" / "logs" / (std::string(fig) + ".log")).find("warning"), std::string::npos) << fig;
  }
  EXPECT_NE(p.output.find("skipped fig07: no data (one run's folder has the base figures only; fig07 needs the mu_w "
                          "campaign's tables)"),
            std::string::npos)
      << p.output;
  // A folder with nothing to draw fails.
  fs::create_directories(dir / "empty");
  auto e = run_hscell("plot fig06 --no-pdf --data '" + (dir / "empty").string() + "'");
  EXPECT_EQ(e.exit_code, 1) << e.output;
  EXPECT_NE(e.output.find("nothing drawn"), std::string::npos) << e.output;
  fs::remove_all(dir);
}

// A gnuplot warning is a failed figure: cmp_kappa_w's space-separated datablock under the comma
// separator was "Skipping data file with no valid points" and the study's point, named in the
// key, never appeared, while plot said "1 drawn, 0 failed".
TEST(NoSilentSettings, AGnuplotWarningFailsTheFigure) {
  fs::path dir = fresh_dir("plot_warning");
  fs::create_directories(dir / "w");
  std::ofstream(dir / "w" / "campaign.json") << "{\"name\": \"w\"}\n";
  std::ofstream(dir / "w" / "results.csv") << "point,cell.w,seeds,kappa,kappa_err\n0,4,2,0.6,0.01\n1,8,2,0.5,0.01\n2,12,2,0.49,0.01\n";
  auto good = run_hscell("plot cmp_kappa_w --no-pdf --data '" + (dir / "w").string() + "' --out '" + (dir / "f").string() + "'");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_EQ(read_text(dir / "f" / "logs" / "cmp_kappa_w.log").find("warning"), std::string::npos);
  // The same script with the old space-separated block.
  fs::copy(fs::path(HSCELL_SOURCE_DIR) / "figures", dir / "scripts");
  std::string gp = read_text(dir / "scripts" / "cmp_kappa_w.gp");
  const std::string block = "6,0.51,0.01";
  ASSERT_NE(gp.find(block), std::string::npos);
  gp.replace(gp.find(block), block.size(), "6 0.51 0.01");
  std::ofstream(dir / "scripts" / "cmp_kappa_w.gp", std::ios::trunc) << gp;
  auto bad = run_hscell("plot cmp_kappa_w --no-pdf --data '" + (dir / "w").string() + "' --out '" + (dir / "g").string() +
                        "' --scripts '" + (dir / "scripts").string() + "'");
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("gnuplot warned"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("no valid points"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

// What a figure says of its error bars and fits, read from its SVG (`plot --svg`): a table of
// one seed per point says it has no error bars; a fit with y errors that misses the data by
// far more than they allow says POOR FIT (and cmp_theta_w that both laws miss); a fit whose
// errors came from the scatter prints no chi2/dof as if it tested anything.
TEST(NoSilentSettings, FiguresSayWhatTheirErrorBarsAndFitsAre) {
  fs::path dir = fresh_dir("figure_text");
  const fs::path w = dir / "w";
  fs::create_directories(w / "fits");
  std::ofstream(w / "campaign.json") << "{\"name\": \"w\"}\n";
  // theta(w) scattered by ~1 degree about a smooth decay, with errors of 0.05 degree claimed.
  const std::string rows[] = {"4,26.5", "6,24.1", "8,23.6", "10,21.9", "12,21.8", "14,20.4", "18,21.1"};
  auto table = [&](int seeds, const std::string& err) {
    std::ofstream t(w / "results.csv", std::ios::trunc);
    t << "point,cell.w,seeds,kappa,kappa_err,theta_deg,theta_deg_err\n";
    for (int i = 0; i < 7; ++i) t << i << "," << rows[i].substr(0, rows[i].find(',')) << "," << seeds << ",0.5," << err << ","
                                  << rows[i].substr(rows[i].find(',') + 1) << "," << err << "\n";
  };
  auto fit_both = [&](bool with_errors) {
    for (const char* law : {"courrech", "exponential"}) {
      const std::string stem = (w / "fits" / (std::string("theta_") + law)).string();
      auto f = run_hscell(std::string("fit ") + law + " --quiet --data '" + (w / "results.csv").string() +
                          "' --x cell.w --y theta_deg" + (with_errors ? " --yerr theta_deg_err" : "") + " --out '" + stem +
                          ".json' --curve '" + stem + ".csv'");
      ASSERT_EQ(f.exit_code, 0) << f.output;
    }
  };
  auto svg = [&](const std::string& fig, const std::string& out) {
    auto p = run_hscell("plot " + fig + " --no-pdf --svg --data '" + w.string() + "' --out '" + (dir / out).string() + "'");
    EXPECT_EQ(p.exit_code, 0) << p.output;
    return read_text(dir / out / (fig + ".svg"));
  };

  table(3, "0.05");
  fit_both(true);
  std::string s = svg("cmp_theta_w", "poor");
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n') > 0 && s.find("<svg") != std::string::npos, true);
  EXPECT_NE(s.find("POOR FIT"), std::string::npos) << "chi2/dof ~ 100 with the errors given";
  EXPECT_NE(s.find("both laws miss the data"), std::string::npos);
  EXPECT_EQ(s.find("one seed per point"), std::string::npos) << "three seeds per point";

  // The same points with errors that allow the scatter: no POOR FIT.
  table(3, "1.0");
  fit_both(true);
  s = svg("cmp_theta_w", "fair");
  EXPECT_EQ(s.find("POOR FIT"), std::string::npos);
  EXPECT_EQ(s.find("both laws miss"), std::string::npos);

  // Fitted without y errors: the covariance is scaled by the scatter, and no chi2/dof is shown.
  fit_both(false);
  s = svg("cmp_theta_w", "scatter");
  EXPECT_NE(s.find("errors from the scatter"), std::string::npos);
  EXPECT_EQ(s.find("POOR FIT"), std::string::npos);
  EXPECT_EQ(s.find("dof ="), std::string::npos);

  // One seed per point: zero-length error bars, said on the figure.
  table(1, "0");
  s = svg("fig17", "one_seed");
  EXPECT_NE(s.find("one seed per point: no error bars"), std::string::npos);
  fs::remove_all(dir);
}

// Keys go below the plot, never over a point (issue 17: cmp_janssen's key hid the N = 100 point
// and fig14's a point): no figure script moves its key back inside the frame.
TEST(NoSilentSettings, NoFigureScriptPutsItsKeyOverTheData) {
  const std::regex key_line(R"((^|[{;]\s*)set\s+key\b(.*)$)");
  int scripts = 0;
  for (const auto& e : fs::directory_iterator(fs::path(HSCELL_SOURCE_DIR) / "figures")) {
    if (e.path().extension() != ".gp") continue;
    ++scripts;
    std::istringstream in(read_text(e.path()));
    int lineno = 0;
    for (std::string line; std::getline(in, line);) {
      ++lineno;
      std::smatch m;
      if (!std::regex_search(line, m, key_line)) continue;
      const std::string rest = m[2];
      EXPECT_TRUE(rest.find("below") != std::string::npos || rest.find("off") != std::string::npos)
          << e.path().filename().string() << ":" << lineno << ": '" << line << "' puts the key inside the plot";
    }
  }
  EXPECT_GE(scripts, 20);
}
