#include "campaign/side_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "campaign/gnuplot_text.hpp"
#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "common/input_error.hpp"

namespace hscell::campaign {
namespace {

struct Grain {
  double x = 0, y = 0, z = 0, r = 0;
  bool fixed = false;
  double virial = 0;  // sum_c (x_i - x_c) . f_c
};

// The rows of a LAMMPS text dump's one frame (ITEM: ATOMS or ITEM: ENTRIES), by column name.
struct DumpRows {
  std::map<std::string, std::size_t> col;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const { return rows[row][col.at(name)]; }
  void require(const fs::path& file, std::initializer_list<const char*> names) const {
    for (const char* n : names)
      if (!col.count(n)) throw_input_error(file.string(), std::string("has no column '") + n + "' (written by another program?)");
  }
};

DumpRows read_dump_rows(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw_input_error(file.string(), "cannot be read");
  DumpRows d;
  bool body = false;
  std::size_t lineno = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineno;
    if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      if (body) throw_input_error(file.string() + ":" + std::to_string(lineno), "a second frame: a snapshot holds one");
      std::istringstream h(line.substr(line.find(':') + 1));
      std::string w;
      h >> w;  // ATOMS | ENTRIES
      for (std::size_t c = 0; h >> w; ++c) d.col[w] = c;
      body = true;
      continue;
    }
    if (!body || line.empty()) continue;
    std::istringstream r(line);
    std::vector<double> v;
    for (double x; r >> x;) v.push_back(x);
    if (v.size() != d.col.size())
      throw_input_error(file.string() + ":" + std::to_string(lineno), "a row of " + std::to_string(v.size()) +
                                                                          " values for " + std::to_string(d.col.size()) + " columns");
    d.rows.push_back(std::move(v));
  }
  return d;
}

std::string g(double v) { return format_double(v); }

struct Frame {
  int batch = 0;
  std::size_t moving = 0;
  std::string grains, chains;
  double p95 = 0, xmax = 0, zmax = 0;
};

using Grains = std::map<long, Grain>;  // by id
using Chain = std::array<double, 5>;   // x1 z1 x2 z2 f

Grains read_grains(const fs::path& dump) {
  const DumpRows atoms = read_dump_rows(dump);
  atoms.require(dump, {"id", "x", "y", "z", "radius", "fixed"});
  Grains grains;
  for (std::size_t k = 0; k < atoms.rows.size(); ++k)
    grains[std::lround(atoms.at(k, "id"))] = {atoms.at(k, "x"), atoms.at(k, "y"), atoms.at(k, "z"), atoms.at(k, "radius"),
                                              atoms.at(k, "fixed") != 0.0};
  return grains;
}

void require_contact_dumps(const fs::path& pairs, const fs::path& walls) {
  for (const fs::path& need : {pairs, walls})
    if (!fs::exists(need))
      throw_input_error(need.string(), "is missing: the side view needs each snapshot's contacts (hscell writes them with "
                                       "output.snapshot_every since 2026-12-17; run the pour again)");
}

void require_forces(const DumpRows& d, const fs::path& f) {
  d.require(f, {"x", "y", "z", "fn", "fnx", "fny", "fnz", "ftx", "fty", "ftz"});
}

// The contact's whole force, normal and tangential.
std::array<double, 3> contact_force(const DumpRows& d, std::size_t k) {
  return {d.at(k, "fnx") + d.at(k, "ftx"), d.at(k, "fny") + d.at(k, "fty"), d.at(k, "fnz") + d.at(k, "ftz")};
}

void add_virial(Grain& gr, double px, double py, double pz, const std::array<double, 3>& fc, double sign) {
  gr.virial += sign * ((gr.x - px) * fc[0] + (gr.y - py) * fc[1] + (gr.z - pz) * fc[2]);
}

// Adds the grain pairs' contacts to both grains' virials; the chains are the pairs above the mean |fn|.
std::vector<Chain> add_pair_contacts(const fs::path& pairs, const fs::path& dump, Grains& grains) {
  const DumpRows c = read_dump_rows(pairs);
  c.require(pairs, {"id1", "id2"});
  require_forces(c, pairs);
  double sum = 0;
  for (std::size_t k = 0; k < c.rows.size(); ++k) sum += std::abs(c.at(k, "fn"));
  const double mean = c.rows.empty() ? 1.0 : sum / static_cast<double>(c.rows.size());
  std::vector<Chain> strong;
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    auto a = grains.find(std::lround(c.at(k, "id1"))), b = grains.find(std::lround(c.at(k, "id2")));
    if (a == grains.end() || b == grains.end()) throw_input_error(pairs.string(), "names a grain that " + dump.string() + " does not hold");
    const auto fc = contact_force(c, k);  // on id1; id2 feels -fc
    const double px = c.at(k, "x"), py = c.at(k, "y"), pz = c.at(k, "z");
    add_virial(a->second, px, py, pz, fc, 1.0);
    add_virial(b->second, px, py, pz, fc, -1.0);
    const double rel = std::abs(c.at(k, "fn")) / mean;
    if (rel > 1.0) strong.push_back({a->second.x, a->second.z, b->second.x, b->second.z, rel});
  }
  return strong;
}

void add_wall_contacts(const fs::path& walls, const fs::path& dump, Grains& grains) {
  const DumpRows c = read_dump_rows(walls);
  c.require(walls, {"id"});
  require_forces(c, walls);
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    auto a = grains.find(std::lround(c.at(k, "id")));
    if (a == grains.end()) throw_input_error(walls.string(), "names a grain that " + dump.string() + " does not hold");
    add_virial(a->second, c.at(k, "x"), c.at(k, "y"), c.at(k, "z"), contact_force(c, k), 1.0);
  }
}

// The frame's grains text with their pressures, its moving grains' count, extent and 95th percentile pressure.
void add_grains(const fs::path& dump, const Grains& grains, Frame& f) {
  std::vector<const Grain*> order;
  for (const auto& [id, gr] : grains) order.push_back(&gr);
  std::stable_sort(order.begin(), order.end(), [](const Grain* a, const Grain* b) { return a->y > b->y; });
  std::vector<double> ps;
  std::ostringstream out;
  out << "# x y z r fixed p   (" << dump.string() << ")\n";
  for (const Grain* gr : order) {
    const double p = gr->fixed ? 0.0 : gr->virial / (4.0 * std::numbers::pi * gr->r * gr->r * gr->r);
    out << g(gr->x) << ' ' << g(gr->y) << ' ' << g(gr->z) << ' ' << g(gr->r) << ' ' << int(gr->fixed) << ' ' << g(p) << '\n';
    if (gr->fixed) continue;
    ++f.moving;
    ps.push_back(p);
    f.xmax = std::max(f.xmax, gr->x + gr->r);
    f.zmax = std::max(f.zmax, gr->z + gr->r);
  }
  f.grains = out.str();
  if (!ps.empty()) {
    std::sort(ps.begin(), ps.end());
    f.p95 = ps[static_cast<std::size_t>(0.95 * static_cast<double>(ps.size() - 1))];
  }
}

std::string chains_text(const std::vector<Chain>& strong) {
  std::ostringstream ch;
  ch << "# x1 z1 x2 z2 f   (f = |fn| / mean |fn|, the pairs above the mean)\n";
  for (const auto& s : strong) ch << g(s[0]) << ' ' << g(s[1]) << ' ' << g(s[2]) << ' ' << g(s[3]) << ' ' << g(s[4]) << '\n';
  // gnuplot wants a row to read: one that no class of side_frame.gp draws (f = 0).
  return strong.empty() ? ch.str() + "0 0 0 0 0\n" : ch.str();
}

Frame side_frame(const fs::path& dump, int batch) {
  const std::string stem = dump.stem().string();
  Grains grains = read_grains(dump);
  Frame f;
  f.batch = batch;
  const fs::path pairs = dump.parent_path() / (stem + "_contacts.dump");
  const fs::path walls = dump.parent_path() / (stem + "_wall_contacts.dump");
  require_contact_dumps(pairs, walls);
  const std::vector<Chain> strong = add_pair_contacts(pairs, dump, grains);
  add_wall_contacts(walls, dump, grains);
  add_grains(dump, grains, f);
  f.chains = chains_text(strong);
  return f;
}

}  // namespace

bool write_side_view(const fs::path& run, const fs::path& view) {
  std::error_code ec;
  fs::remove_all(view / "side", ec);
  static const std::regex name("batch_([0-9]{5})\\.dump");
  std::map<int, fs::path> dumps;
  if (fs::is_directory(run / "snapshots", ec))
    for (const auto& e : fs::directory_iterator(run / "snapshots")) {
      std::smatch m;
      const std::string file = e.path().filename().string();
      if (std::regex_match(file, m, name)) dumps[std::stoi(m[1].str())] = e.path();
    }
  if (dumps.empty()) return false;
  fs::create_directories(view / "side");
  std::vector<Frame> frames;
  for (const auto& [batch, dump] : dumps) frames.push_back(side_frame(dump, batch));
  std::string batches, counts;
  double xmax = 1, zmax = 1;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame_%03zu", k + 1);
    write_file_atomic(view / "side" / (std::string(stem) + ".grains"), frames[k].grains);
    write_file_atomic(view / "side" / (std::string(stem) + ".chains"), frames[k].chains);
    batches += (k ? " " : "") + std::to_string(frames[k].batch);
    counts += (k ? " " : "") + std::to_string(frames[k].moving);
    xmax = std::max(xmax, frames[k].xmax);
    zmax = std::max(zmax, frames[k].zmax);
  }
  // The colour scale of the largest pile, for every frame: colours compare across the movie.
  const double pmax = frames.back().p95 > 0 ? frames.back().p95 : 1.0;
  std::string dir;  // in a sprintf format, where % is written %%
  for (char c : fs::absolute(view / "side").string()) dir += c == '%' ? std::string("%%") : std::string(1, c);
  std::string gp = "# written by hscell plot from " + run.string() + "/snapshots\n";
  gp += "frames = " + std::to_string(frames.size()) + "\n";
  gp += "side_batches = '" + batches + "'\nside_counts = '" + counts + "'\n";
  gp += "batch(k) = word(side_batches, k) + 0\nN(k) = word(side_counts, k) + 0\n";
  gp += "grains(k) = sprintf(" + gp_string(dir + "/frame_%03d.grains") + ", k)\nchains(k) = sprintf(" +
        gp_string(dir + "/frame_%03d.chains") + ", k)\n";
  gp += "xmax = " + g(xmax) + "\nzmax = " + g(zmax) + "\npmax = " + g(pmax) + "\n";
  write_file_atomic(view / "side" / "frames.gp", gp);
  return true;
}

}  // namespace hscell::campaign
