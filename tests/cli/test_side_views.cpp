// Pictures of the pile (issue 18): output.snapshot_every writes each snapshot batch's contact
// network beside its particles without changing a result; `hscell plot side` draws a side view
// per batch (grains coloured by their pressure, the strong force network), `plot movie` one
// animated GIF of them; the pressures add up to the pile's contact virial that the
// coarse-grained fields hold, computed by other code from the same state.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/csv_table.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using hscell::testing::fresh_dir;
using hscell::testing::read_text;
using hscell::testing::run_hscell;

namespace {

const std::string kPour =
    " --set pour.grains=90 --set pour.batch=30 --set cell.length=20 --set cell.height=15 --quiet --threads 1";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace

TEST(SideViews, SnapshotsCarryTheirContactsAndTheViewsAddUpToTheFieldsVirial) {
  const fs::path dir = fresh_dir("side_views");
  auto with = run_hscell("run --out '" + (dir / "with").string() + "'" + kPour +
                         " --set output.snapshot_every=1 --set output.field_every=1");
  ASSERT_EQ(with.exit_code, 0) << with.output;
  auto without = run_hscell("run --out '" + (dir / "without").string() + "'" + kPour);
  ASSERT_EQ(without.exit_code, 0) << without.output;
  // Recording the wall contacts for the snapshots changes nothing measured.
  EXPECT_EQ(read_text(dir / "with" / "batches.csv"), read_text(dir / "without" / "batches.csv"));
  for (const char* f : {"batch_00001_contacts.dump", "batch_00003_contacts.dump", "batch_00003_wall_contacts.dump"})
    EXPECT_TRUE(fs::exists(dir / "with" / "snapshots" / f)) << f;

  auto p = run_hscell("plot side --data '" + (dir / "with").string() + "' --out '" + (dir / "figs").string() + "'");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_EQ(read_text(dir / "figs" / "logs" / "side.log").find("warning"), std::string::npos);
  for (const char* f : {"side.png", "side_00001.png", "side_00002.png", "side_00003.png"})
    EXPECT_GT(fs::exists(dir / "figs" / f) ? fs::file_size(dir / "figs" / f) : 0u, 5000u) << f;
  EXPECT_NE(read_text(dir / "figs" / "side.pdf").find("/Count 3"), std::string::npos) << "a page per batch";

  // Each batch's pressures against the same state's coarse-grained stress: sum_i 4 pi r^3 p_i
  // (= 3 p_i V_i) over the moving grains is the trace of the contact virial, which the fields'
  // grid sums times h^2 w are (stress_field.hpp); the kinetic part is nothing at rest.
  const fs::path view = dir / "figs" / "logs" / "run_tables" / "side";
  const double w = 6.0;
  for (int b = 1; b <= 3; ++b) {
    SCOPED_TRACE("batch " + std::to_string(b));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.grains", b);
    std::istringstream in(read_text(view / name));
    double virial = 0;
    std::size_t moving = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream r(line);
      double x, y, z, rad, fixed, pressure;
      ASSERT_TRUE(r >> x >> y >> z >> rad >> fixed >> pressure) << line;
      if (fixed != 0) continue;
      ++moving;
      virial += 4.0 * std::numbers::pi * rad * rad * rad * pressure;
    }
    EXPECT_EQ(moving, 30u * static_cast<std::size_t>(b));
    std::snprintf(name, sizeof name, "batch_%05d.csv", b);
    const auto f = hscell::CsvTable::read(dir / "with" / "fields" / name);
    const double h = f.at(1, 0) - f.at(0, 0);
    double trace = 0;
    for (const char* c : {"sigma_xx", "sigma_yy", "sigma_zz"})
      for (double v : f.column(c)) trace += v * h * h * w;
    EXPECT_GT(virial, 0.0);
    EXPECT_NEAR(virial, trace, 1e-3 * trace);
  }

  auto m = run_hscell("plot movie --data '" + (dir / "with").string() + "' --out '" + (dir / "figs").string() + "'");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const std::string gif = read_text(dir / "figs" / "movie.gif");
  EXPECT_EQ(gif.substr(0, 6), "GIF89a");
  // A graphic control block per frame: the three batches, then the last held four times more.
  EXPECT_EQ(count(gif, std::string("\x21\xf9\x04", 3)), 7u);

  // A snapshot without its contacts (written before they were): the side views say which file is
  // missing and are skipped; the figures that do not need it are drawn as before.
  fs::remove(dir / "with" / "snapshots" / "batch_00002_contacts.dump");
  auto old = run_hscell("plot all --no-pdf --data '" + (dir / "with").string() + "' --out '" + (dir / "old").string() + "'");
  EXPECT_EQ(old.exit_code, 0) << old.output;
  EXPECT_NE(old.output.find("skipped side: "), std::string::npos) << old.output;
  EXPECT_NE(old.output.find("batch_00002_contacts.dump: is missing"), std::string::npos) << old.output;
  EXPECT_TRUE(fs::exists(dir / "old" / "fig01.png"));
  // A run without snapshots has nothing to draw, and says which key writes them.
  auto none = run_hscell("plot side --no-pdf --data '" + (dir / "without").string() + "'");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.output.find("output.snapshot_every"), std::string::npos) << none.output;
  fs::remove_all(dir);
}
