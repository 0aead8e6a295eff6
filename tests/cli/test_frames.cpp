// The time series (output.dump_every, output.contacts_every; docs/outputs.md "frames/"): opened
// by real readers (the VTK library through Debian's python3-vtk9, LAMMPS's read_dump through
// lmp), and checked where physics can fail: each grain's force in the dump is the sum of its
// contacts' forces and its weight, a wall's contacts sum to the force walls.csv reports, a pour's
// contacts with the rough bottom sum to the F_b of batches.csv, and there is a frame every n
// steps, while batches settle too.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "common/csv_table.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

// One frame of a LAMMPS text dump: its step, column names and rows.
struct DumpFrame {
  std::uint64_t step = 0;
  std::vector<std::string> cols;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t c = 0; c < cols.size(); ++c)
      if (cols[c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

std::vector<DumpFrame> read_dump(const fs::path& file) {
  std::ifstream in(file);
  std::vector<DumpFrame> out;
  std::string line;
  while (std::getline(in, line)) {
    EXPECT_EQ(line, "ITEM: TIMESTEP") << file;
    DumpFrame f;
    std::getline(in, line);
    f.step = std::stoull(line);
    std::getline(in, line);  // ITEM: NUMBER OF ...
    std::getline(in, line);
    const std::size_t n = std::stoull(line);
    for (int k = 0; k < 4; ++k) std::getline(in, line);  // box
    std::getline(in, line);
    std::istringstream head(line);
    std::string w;
    head >> w >> w;  // ITEM: ATOMS|ENTRIES
    while (head >> w) f.cols.push_back(w);
    for (std::size_t k = 0; k < n; ++k) {
      std::getline(in, line);
      std::istringstream r(line);
      std::vector<double> row;
      for (double v; r >> v;) row.push_back(v);
      EXPECT_EQ(row.size(), f.cols.size()) << file << " step " << f.step;
      f.rows.push_back(row);
    }
    out.push_back(std::move(f));
  }
  return out;
}

struct Vec {
  double x = 0, y = 0, z = 0;
};

// A free run of 27 grains dropped as a lattice into a box of five planes: contacts with each
// other and with the walls within the first frames.
fs::path box_scene(const std::string& name, const std::string& output) {
  fs::path f = fresh_dir(name + ".toml");
  std::ofstream t(f);
  t << "protocol = \"free\"\n[run]\ndt = 0.002\nduration = 2.0\n[output]\n" << output << "\n";
  const char* planes[][3] = {{"floor", "[0.0, 0.0, 0.0]", "[0.0, 0.0, 1.0]"},
                             {"left", "[0.0, 0.0, 0.0]", "[1.0, 0.0, 0.0]"},
                             {"right", "[3.6, 0.0, 0.0]", "[-1.0, 0.0, 0.0]"},
                             {"front", "[0.0, 0.0, 0.0]", "[0.0, 1.0, 0.0]"},
                             {"rear", "[0.0, 3.6, 0.0]", "[0.0, -1.0, 0.0]"}};
  for (auto& p : planes) t << "[[plane]]\nname = \"" << p[0] << "\"\npoint = " << p[1] << "\nnormal = " << p[2] << "\n";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        t << "[[particle]]\nx = [" << 0.6 + 1.15 * i << ", " << 0.6 + 1.15 * j << ", " << 0.55 + 1.1 * k << "]\nv = ["
          << 0.1 * ((i * 7 + j * 3 + k) % 5 - 2) << ", " << 0.1 * ((i + j * 5 + k * 3) % 5 - 2) << ", 0.0]\n";
  return f;
}

int system_status(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// The VTK check script, run by Debian's python (python3-vtk9 installs the module for it).
CommandResult check_vtk(const fs::path& run, const std::string& walls) {
  const std::string script = (fs::path(HSCELL_SOURCE_DIR) / "tests" / "cli" / "scripts" / "check_vtk_frames.py").string();
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + run.string() + "' " + walls + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int st = ::pclose(pipe);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

}  // namespace

TEST(Frames, AFreeRunsFramesOpenInVtkAndTheirForcesAddUp) {
  const fs::path dir = fresh_dir("frames_free");
  const fs::path scene = box_scene("frames_free", "dump_every = 100\ncontacts_every = 100\nwalls_every = 100\n");
  auto r = run_hscell("run '" + scene.string() + "' --out '" + dir.string() + "' --quiet --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path frames = dir / "frames";
  // duration / dt = 1000 steps, a frame at steps 100, 200, ..., 1000.
  const auto particles = read_dump(frames / "particles.dump");
  const auto pairs = read_dump(frames / "contacts.dump");
  const auto at_walls = read_dump(frames / "wall_contacts.dump");
  ASSERT_EQ(particles.size(), 10u);
  ASSERT_EQ(pairs.size(), 10u);
  ASSERT_EQ(at_walls.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(particles[k].step, 100 * (k + 1));
  EXPECT_FALSE(fs::exists(frames / "particles.dump.partial"));

  // Every file opened by VTK, compared with the dumps; walls.vtp holds the five planes.
  auto v = check_vtk(dir, "5");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("10 particle frames"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("10 contact frames"), std::string::npos) << v.output;
  // Five faces of a box 3.6 x 3.6 clipped to the particles' extent: not degenerate.
  std::cout << v.output;

  // Each grain's total force (the dump's fx fy fz) is its contacts' forces plus its weight.
  // walls.csv (step,t,wall,Fx,Fy,Fz; the wall a name, so not a numeric CsvTable).
  std::map<std::pair<std::uint64_t, std::string>, Vec> walls_csv;
  {
    std::ifstream in(dir / "walls.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::istringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
      ASSERT_EQ(f.size(), 6u) << line;
      walls_csv[{std::stoull(f[0]), f[2]}] = {std::stod(f[3]), std::stod(f[4]), std::stod(f[5])};
    }
  }
  std::size_t wall_contacts_seen = 0, pairs_seen = 0, sliding = 0;
  for (std::size_t k = 0; k < 10; ++k) {
    const DumpFrame& P = particles[k];
    std::map<long, Vec> sum;
    for (const auto& row : P.rows) sum[std::lround(row[P.col("id")])].z -= 1.0;  // m g, m = 1
    const DumpFrame& C = pairs[k];
    ASSERT_EQ(C.step, P.step);
    for (const auto& row : C.rows) {
      const long a = std::lround(row[C.col("id1")]), b = std::lround(row[C.col("id2")]);
      ASSERT_LT(a, b);
      const double fx = row[C.col("fnx")] + row[C.col("ftx")], fy = row[C.col("fny")] + row[C.col("fty")],
                   fz = row[C.col("fnz")] + row[C.col("ftz")];
      sum[a].x += fx, sum[a].y += fy, sum[a].z += fz;
      sum[b].x -= fx, sum[b].y -= fy, sum[b].z -= fz;
      EXPECT_GT(row[C.col("overlap")], 0.0);
      // fn, ft are the vectors' lengths; sliding says ft is at mu |fn| (contact.mu = 0.5), else below.
      EXPECT_NEAR(std::abs(row[C.col("fn")]),
                  std::hypot(row[C.col("fnx")], row[C.col("fny")], row[C.col("fnz")]), 1e-12);
      const double ft = row[C.col("ft")], limit = 0.5 * std::abs(row[C.col("fn")]);
      EXPECT_NEAR(ft, std::hypot(row[C.col("ftx")], row[C.col("fty")], row[C.col("ftz")]), 1e-12);
      if (row[C.col("sliding")] == 1.0) {
        EXPECT_NEAR(ft, limit, 1e-9 * (1 + limit));
        ++sliding;
      } else {
        EXPECT_LT(ft, limit);
      }
      ++pairs_seen;
    }
    const DumpFrame& W = at_walls[k];
    std::map<long, Vec> on_wall;
    for (const auto& row : W.rows) {
      const long a = std::lround(row[W.col("id")]), wall = std::lround(row[W.col("wall")]);
      const double fx = row[W.col("fnx")] + row[W.col("ftx")], fy = row[W.col("fny")] + row[W.col("fty")],
                   fz = row[W.col("fnz")] + row[W.col("ftz")];
      sum[a].x += fx, sum[a].y += fy, sum[a].z += fz;
      on_wall[wall].x += fx, on_wall[wall].y += fy, on_wall[wall].z += fz;
      ++wall_contacts_seen;
    }
    for (const auto& row : P.rows) {
      const Vec s = sum[std::lround(row[P.col("id")])];
      EXPECT_NEAR(s.x, row[P.col("fx")], 1e-11) << "step " << P.step << " id " << row[0];
      EXPECT_NEAR(s.y, row[P.col("fy")], 1e-11) << "step " << P.step << " id " << row[0];
      EXPECT_NEAR(s.z, row[P.col("fz")], 1e-11) << "step " << P.step << " id " << row[0];
    }
    // walls.csv: the force each wall exerts on the grains, at the same step; walls 1-5 in scene order.
    const char* names[] = {"floor", "left", "right", "front", "rear"};
    for (int w = 0; w < 5; ++w) {
      const auto it = walls_csv.find({P.step, names[w]});
      ASSERT_NE(it, walls_csv.end()) << "walls.csv has no row for " << names[w] << " at step " << P.step;
      const Vec f = on_wall[w + 1], want = it->second;
      const double scale = 1e-12 * (1.0 + std::abs(want.x) + std::abs(want.y) + std::abs(want.z));
      EXPECT_NEAR(f.x, want.x, scale) << names[w] << " step " << P.step;
      EXPECT_NEAR(f.y, want.y, scale) << names[w] << " step " << P.step;
      EXPECT_NEAR(f.z, want.z, scale) << names[w] << " step " << P.step;
    }
  }
  // The lattice falls onto the floor and spreads: there must be contacts of both kinds to check.
  EXPECT_GT(pairs_seen, 20u);
  EXPECT_GT(wall_contacts_seen, 20u);
  std::cout << pairs_seen << " grain contacts (" << sliding << " sliding), " << wall_contacts_seen << " wall contacts\n";
  fs::remove_all(dir);
  fs::remove(scene);
}

TEST(Frames, LammpsReadDumpReadsTheParticleDump) {
  if (system_status("command -v lmp > /dev/null 2>&1") != 0) {
    if (std::getenv("CI")) FAIL() << "lmp (LAMMPS) is not installed; scripts/setup installs the Debian package lammps";
    GTEST_SKIP() << "LAMMPS (lmp) not found: read_dump NOT checked; install the Debian package lammps";
  }
  const fs::path dir = fresh_dir("frames_lmp");
  const fs::path scene = box_scene("frames_lmp", "dump_every = 250\n");
  auto r = run_hscell("run '" + scene.string() + "' --out '" + dir.string() + "' --quiet --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto frames = read_dump(dir / "frames" / "particles.dump");
  ASSERT_EQ(frames.size(), 4u);
  // read_dump picks the frame by its step, resets the box to the dump's and adds the atoms. (The
  // atoms it adds come back with zero forces, seen with the Debian LAMMPS of 29 Sep 2021, so a
  // position and a velocity are compared.)
  std::ofstream(dir / "in.lmp") << "units lj\natom_style sphere\natom_modify map array\ndimension 3\nboundary f f f\n"
                                   "region box block -10 10 -10 10 -10 10\ncreate_box 2 box\n"
                                   "read_dump frames/particles.dump 750 x y z vx vy vz fx fy fz box yes add keep\n"
                                   "variable n equal count(all)\nvariable x7 equal x[7]\nvariable vz7 equal vz[7]\n"
                                   "print \"HSCELL n ${n} x7 ${x7} vz7 ${vz7}\"\n";
  ASSERT_EQ(system_status("cd '" + dir.string() + "' && lmp -in in.lmp -log log.lammps -screen none -nocite > lmp.out 2>&1"), 0)
      << read_text(dir / "log.lammps");
  const std::string log = read_text(dir / "log.lammps");
  const auto at = log.rfind("HSCELL n ");
  ASSERT_NE(at, std::string::npos) << log;
  std::istringstream said(log.substr(at));
  std::string w;
  double n = 0, x7 = 0, vz7 = 0;
  said >> w >> w >> n >> w >> x7 >> w >> vz7;
  const DumpFrame& f = frames[2];
  ASSERT_EQ(f.step, 750u);
  EXPECT_EQ(n, 27.0);
  for (const auto& row : f.rows)
    if (std::lround(row[f.col("id")]) == 7) {
      EXPECT_NEAR(x7, row[f.col("x")], 1e-12 * (1 + std::abs(x7)));
      EXPECT_NEAR(vz7, row[f.col("vz")], 1e-12 * (1 + std::abs(vz7)));
    }
  fs::remove_all(dir);
  fs::remove(scene);
}

TEST(Frames, APourWritesFramesWhileSettlingAndItsBottomContactsCarryFb) {
  const fs::path dir = fresh_dir("frames_pour");
  auto r = run_hscell("run --out '" + dir.string() +
                      "' --set pour.grains=60 --set pour.batch=30 --set cell.length=20 --set cell.height=15"
                      " --set output.dump_every=500 --set output.contacts_every=50 --quiet --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  const auto steps = summary["steps"].get<std::uint64_t>();
  const auto particles = read_dump(dir / "frames" / "particles.dump");
  const auto pairs = read_dump(dir / "frames" / "contacts.dump");
  // A frame every n steps of the whole pour, settling and measuring alike.
  EXPECT_EQ(particles.size(), steps / 500);
  EXPECT_EQ(pairs.size(), steps / 50);
  auto v = check_vtk(dir, "4");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  std::cout << v.output;
  // The pvd's times are the frames' simulated times: batches.csv's t is one of them, and a
  // batch's F_b (on a rough bottom the moving grains' push on the fixed ones, at the last step
  // of the window) is the sum of the z forces of that frame's contacts between moving and
  // fixed grains.
  const auto b = hscell::CsvTable::read(dir / "batches.csv");
  ASSERT_EQ(b.rows(), 2u);
  const std::string pvd = read_text(dir / "frames" / "contacts.pvd");
  // The rough bottom's grains are the fixed ones, the same in every frame.
  std::set<long> fixed;
  for (const auto& row_p : particles.front().rows)
    if (row_p[particles.front().col("fixed")] == 1.0) fixed.insert(std::lround(row_p[particles.front().col("id")]));
  ASSERT_EQ(fixed.size(), 20u * 6u);
  for (std::size_t row = 0; row < b.rows(); ++row) {
    const double t = b.at(row, b.column_index("t")), Fb = b.at(row, b.column_index("F_b"));
    const std::string key = "timestep=\"" + hscell::format_double(t) + "\"";
    const auto at = pvd.find(key);
    ASSERT_NE(at, std::string::npos) << "no frame at t = " << t;
    const auto file_at = pvd.find("contacts_", at);
    const std::uint64_t step = std::stoull(pvd.substr(file_at + 9, 10));
    const DumpFrame* C = nullptr;
    for (const auto& f : pairs)
      if (f.step == step) C = &f;
    ASSERT_TRUE(C) << "step " << step;
    double sum = 0;
    std::size_t n = 0;
    for (const auto& c : C->rows) {
      const bool f1 = fixed.count(std::lround(c[C->col("id1")])), f2 = fixed.count(std::lround(c[C->col("id2")]));
      if (f1 == f2) continue;
      const double fz = c[C->col("fnz")] + c[C->col("ftz")];  // on id1
      sum += f1 ? -fz : fz;
      ++n;
    }
    EXPECT_GT(n, 10u);
    EXPECT_NEAR(sum, Fb, 1e-9 * std::abs(Fb)) << "batch " << row + 1 << " at step " << step;
  }
  fs::remove_all(dir);
}

// A pour that loses grains (a flat plate 5 d long) leaves gaps in the ids; final.data keeps the
// grains' ids, so each of its atoms is the grain of the same id in the last frame.
TEST(Frames, FinalDataKeepsTheIdsOfTheFramesWhenGrainsAreLost) {
  const fs::path dir = fresh_dir("frames_lost");
  auto r = run_hscell("run --out '" + dir.string() +
                      "' --set pour.grains=60 --set pour.batch=30 --set cell.length=5 --set pour.box_length=4"
                      " --set cell.height=15 --set pour.rough_bottom=false --set pour.max_lost_share=1"
                      " --set output.dump_every=50 --quiet --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto frames = read_dump(dir / "frames" / "particles.dump");
  ASSERT_FALSE(frames.empty());
  const DumpFrame& last = frames.back();
  std::map<long, std::vector<double>> by_id;
  for (const auto& row : last.rows) by_id[std::lround(row[last.col("id")])] = row;
  std::ifstream in(dir / "final.data");
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
  }
  std::getline(in, line);
  std::size_t atoms = 0;
  long largest = 0;
  while (std::getline(in, line) && !line.empty()) {
    std::istringstream a(line);
    long id = 0;
    int type = 0;
    double d = 0, rho = 0, x = 0, y = 0, z = 0;
    a >> id >> type >> d >> rho >> x >> y >> z;
    ASSERT_TRUE(by_id.count(id)) << "final.data's atom " << id << " is in no frame";
    EXPECT_EQ(x, by_id[id][last.col("x")]) << id;
    EXPECT_EQ(z, by_id[id][last.col("z")]) << id;
    largest = std::max(largest, id);
    ++atoms;
  }
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(atoms, summary["N"].get<std::size_t>());
  EXPECT_GT(summary["grains_lost"].get<int>(), 10);
  EXPECT_GT(largest, static_cast<long>(atoms));  // ids with gaps, not renumbered 1 to N
  fs::remove_all(dir);
}
