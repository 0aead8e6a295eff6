#include "dem/io/lammps_files.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <numbers>
#include <sstream>

#include "common/csv_table.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "dem/scene_world.hpp"

namespace hscell::dem {
namespace {

std::string f17(double v) { return lammps_number(v); }

std::string contact_args(const ContactParams& c) {
  return f17(c.kn) + " " + f17(c.kt) + " " + f17(c.gamma_n) + " " + f17(c.gamma_t) + " " + f17(c.mu) + " 1";
}

// "zplane 0.0 NULL" for a plane with normal +z through z = 0, etc.
std::string wall_args(const Wall& w) {
  const Vec3 n = w.normal;
  const char* axis = nullptr;
  double c = 0, sign = 0;
  if (std::fabs(n.x) == 1.0 && n.y == 0 && n.z == 0) axis = "xplane", c = w.point.x, sign = n.x;
  if (std::fabs(n.y) == 1.0 && n.x == 0 && n.z == 0) axis = "yplane", c = w.point.y, sign = n.y;
  if (std::fabs(n.z) == 1.0 && n.x == 0 && n.y == 0) axis = "zplane", c = w.point.z, sign = n.z;
  if (!axis) throw_input_error("plane '" + w.name + "'", "LAMMPS wall/gran takes axis-aligned planes only");
  return std::string(axis) + (sign > 0 ? " " + f17(c) + " NULL" : " NULL " + f17(c));
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

double number(const std::string& s, const std::string& where) {
  try {
    std::size_t used = 0;
    double v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    if (!std::isfinite(v)) throw_input_error(where, "'" + s + "' is not a finite number");
    return v;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    throw_input_error(where, "'" + s + "' is not a number");
  }
}

// The one convention for fixed grains in every file hscell writes and reads (data files, dumps):
// atom type 1 moves, type 2 is fixed. Any other type is refused: a user's second grain type
// would otherwise be frozen, or set free, without a word.
bool fixed_of_type(const std::string& s, const std::string& where) {
  const double t = number(s, where);
  if (t == kMovingAtomType) return false;
  if (t == kFixedAtomType) return true;
  throw_input_error(where, "atom type '" + s + "': hscell reads type " + std::to_string(kMovingAtomType) +
                               " (a moving grain) and type " + std::to_string(kFixedAtomType) + " (a fixed grain) only");
}

// An atom id: a whole number (LAMMPS ids are integers; 1.5 is a typo, not atom 2).
long atom_id(const std::string& s, const std::string& where) {
  const double v = number(s, where);
  if (!(v >= 1.0 && v <= 9.0e15) || v != std::floor(v)) throw_input_error(where, "atom id '" + s + "' is not a positive whole number");
  return static_cast<long>(v);
}

// Each id once: two atoms with one id would silently become one (the later wins).
void insert_atom(std::map<long, std::pair<ParticleSpec, std::size_t>>& atoms, long id, const ParticleSpec& p,
                 std::size_t lineno, const std::string& where) {
  // A data file stores density, a dump stores radius and mass: a grain must have both sizes
  // positive and a finite density, or hscell could not write it back (a radius of 0 gave an inf).
  const double volume = std::numbers::pi / 6.0 * p.diameter * p.diameter * p.diameter;
  if (!(p.diameter > 0.0) || !(p.mass > 0.0) || !std::isfinite(p.mass / volume) || !(p.mass / volume > 0.0))
    throw_input_error(where, "atom " + std::to_string(id) + " has diameter " + f17(p.diameter) + " and mass " + f17(p.mass) +
                                 ": both must be positive, with a finite density");
  auto [it, fresh] = atoms.emplace(id, std::make_pair(p, lineno));
  if (!fresh) throw_input_error(where, "atom id " + std::to_string(id) + " appears twice (first at line " + std::to_string(it->second.second) + ")");
}

// A count a header declares ("960 atoms", ITEM: NUMBER OF ATOMS): a whole number no larger than
// hscell can index (99999999999 and -5 were once accepted and never compared with the body).
constexpr double kMaxAtoms = 2e9;
std::size_t atom_count(const std::string& s, const std::string& where) {
  const double v = number(s, where);
  if (!(v >= 0.0) || v != std::floor(v)) throw_input_error(where, "atom count '" + s + "' is not a whole number >= 0");
  if (v > kMaxAtoms) throw_input_error(where, "atom count " + s + " is more than the " + f17(kMaxAtoms) + " hscell can index");
  return static_cast<std::size_t>(v);
}

// What the header declared against what the body holds: a file cut short (a copy interrupted, a
// disk full) must not run with the atoms that happen to be left.
void check_count(std::size_t declared, std::size_t found, const std::string& where, const std::string& what) {
  if (declared != found)
    throw_input_error(where, "the header declares " + std::to_string(declared) + " atoms, " + what + " has " +
                                 std::to_string(found) + " (is the file truncated?)");
}

// Every file LAMMPS or hscell writes ends with a newline; one that does not was cut mid-line,
// where a cut number ("0.5" -> "0.") can still parse.
void check_complete_last_line(const std::string& text, const std::string& file, std::size_t lines) {
  if (!text.empty() && text.back() != '\n')
    throw_input_error(file + ":" + std::to_string(lines), "the last line has no end of line (is the file truncated?)");
}

std::vector<ParticleSpec> in_id_order(const std::map<long, std::pair<ParticleSpec, std::size_t>>& atoms) {
  std::vector<ParticleSpec> out;
  out.reserve(atoms.size());
  for (const auto& [id, p] : atoms) out.push_back(p.first);
  return out;
}

std::vector<ParticleSpec> parse_lammps_data(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  std::map<long, std::pair<ParticleSpec, std::size_t>> atoms;
  std::string section;
  std::size_t lineno = 0;
  std::optional<std::size_t> declared;  // the header's "N atoms"
  std::string declared_where = file;
  std::size_t velocities = 0;
  bool has_velocities = false;
  while (std::getline(in, line)) {
    ++lineno;
    std::string where = file + ":" + std::to_string(lineno);
    auto hash = line.find('#');
    std::string body = line.substr(0, hash);
    auto w = words(body);
    if (w.empty()) continue;
    // In the header (after the title line, before any section): "N atoms".
    if (lineno > 1 && section != "Atoms" && section != "Velocities" && section != "Masses" && w.size() == 2 && w[1] == "atoms") {
      declared = atom_count(w[0], where);
      declared_where = where;
      continue;
    }
    if (w[0] == "Atoms" || w[0] == "Velocities" || w[0] == "Masses") {
      if (w[0] == "Velocities") has_velocities = true;
      section = w[0];
      if (w[0] == "Atoms" && hash != std::string::npos && line.find("sphere", hash) == std::string::npos)
        throw_input_error(where, "only atom_style sphere data files are read (Atoms # sphere)");
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(w[0][0]))) {
      section = "other";
      continue;
    }
    if (section == "Atoms") {
      if (w.size() != 7 && w.size() != 10)
        throw_input_error(where, "an Atoms line needs id type diameter density x y z (and optionally ix iy iz), this one has " +
                                     std::to_string(w.size()) + " values");
      ParticleSpec p;
      long id = atom_id(w[0], where);
      p.fixed = fixed_of_type(w[1], where);
      p.diameter = number(w[2], where);
      double density = number(w[3], where);
      p.mass = density * std::numbers::pi / 6.0 * p.diameter * p.diameter * p.diameter;
      p.x = {number(w[4], where), number(w[5], where), number(w[6], where)};
      insert_atom(atoms, id, p, lineno, where);
    } else if (section == "Velocities") {
      if (w.size() != 7)
        throw_input_error(where, "a Velocities line needs id vx vy vz wx wy wz, this one has " + std::to_string(w.size()) + " values");
      ++velocities;
      long id = atom_id(w[0], where);
      auto it = atoms.find(id);
      if (it == atoms.end()) throw_input_error(where, "velocity for unknown atom " + w[0]);
      it->second.first.v = {number(w[1], where), number(w[2], where), number(w[3], where)};
      it->second.first.omega = {number(w[4], where), number(w[5], where), number(w[6], where)};
    }
  }
  if (atoms.empty()) throw_input_error(file, "no atoms found (expected an Atoms # sphere section)");
  if (!declared) throw_input_error(file, "no 'N atoms' line in the header");
  check_complete_last_line(text, file, lineno);
  check_count(*declared, atoms.size(), declared_where, "the Atoms section");
  if (has_velocities) check_count(*declared, velocities, declared_where, "the Velocities section");
  return in_id_order(atoms);
}

// A LAMMPS dump read line by line: snapshots of ITEM: TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS and
// ATOMS; the last complete snapshot is the one taken.
class DumpReader {
 public:
  explicit DumpReader(std::string file) : file_(std::move(file)), declared_where_(file_) {}

  void line(const std::string& line, std::size_t lineno) {
    if (count_next_) return count_line(line, lineno);
    if (line.rfind("ITEM:", 0) == 0) return item_line(line, lineno);
    if (in_atoms_) atom_line(line, lineno);
  }

  std::vector<ParticleSpec> finish() {
    close_snapshot();
    if (!current_.empty()) last_.swap(current_);
    if (last_.empty()) throw_input_error(file_, "no ITEM: ATOMS snapshot found");
    return in_id_order(last_);
  }

 private:
  using Atoms = std::map<long, std::pair<ParticleSpec, std::size_t>>;

  // A snapshot is complete when it holds as many rows as its header declared.
  void close_snapshot() const {
    if (current_.empty() && !has_declared_) return;
    if (!has_declared_) throw_input_error(file_, "a snapshot without ITEM: NUMBER OF ATOMS");
    check_count(declared_, current_.size(), declared_where_, "its ITEM: ATOMS section");
  }

  void count_line(const std::string& line, std::size_t lineno) {
    const auto w = words(line);
    declared_where_ = file_ + ":" + std::to_string(lineno);
    if (w.size() != 1) throw_input_error(declared_where_, "ITEM: NUMBER OF ATOMS must be followed by one count");
    declared_ = atom_count(w[0], declared_where_);
    has_declared_ = true;
    count_next_ = false;
  }

  void item_line(const std::string& line, std::size_t lineno) {
    const std::string where = file_ + ":" + std::to_string(lineno);
    in_atoms_ = line.rfind("ITEM: ATOMS", 0) == 0;
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      close_snapshot();
      if (!current_.empty()) last_.swap(current_), current_.clear();
      has_declared_ = false;
      atoms_seen_ = false;
      timestep_seen_ = true;
    }
    count_next_ = line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0;
    // LAMMPS starts every snapshot with ITEM: TIMESTEP; without it, where the first snapshot
    // ends and the next begins is a guess (fuzz_lammps: a damaged first header line).
    if ((count_next_ || in_atoms_) && !timestep_seen_)
      throw_input_error(where, "'" + line.substr(0, 40) + "' before any ITEM: TIMESTEP; a LAMMPS dump snapshot starts with ITEM: TIMESTEP");
    // A second section in one snapshot replaced the first without a word (fuzz_lammps, CI):
    // which of the two was meant cannot be told, so neither is taken.
    if (count_next_ && has_declared_)
      throw_input_error(where, "a second ITEM: NUMBER OF ATOMS in one snapshot; each snapshot starts with ITEM: TIMESTEP");
    if (in_atoms_) {
      if (atoms_seen_)
        throw_input_error(where, "a second ITEM: ATOMS section in one snapshot; each snapshot starts with ITEM: TIMESTEP");
      atoms_seen_ = true;
      cols_ = words(line.substr(11));
    }
  }

  void atom_line(const std::string& line, std::size_t lineno) {
    const std::string where = file_ + ":" + std::to_string(lineno);
    auto w = words(line);
    if (w.empty()) return;
    if (w.size() != cols_.size())
      throw_input_error(where, "row has " + std::to_string(w.size()) + " values for " + std::to_string(cols_.size()) + " columns");
    ParticleSpec p;
    long id = -1;
    bool has_x = false;
    for (std::size_t c = 0; c < cols_.size(); ++c) {
      const std::string& n = cols_[c];
      if (n == "id") {
        id = atom_id(w[c], where);
        continue;
      }
      if (n == "type") {
        p.fixed = fixed_of_type(w[c], where);
        continue;
      }
      double v = number(w[c], where);
      if (n == "x") p.x.x = v, has_x = true;
      else if (n == "y") p.x.y = v;
      else if (n == "z") p.x.z = v;
      else if (n == "vx") p.v.x = v;
      else if (n == "vy") p.v.y = v;
      else if (n == "vz") p.v.z = v;
      else if (n == "omegax") p.omega.x = v;
      else if (n == "omegay") p.omega.y = v;
      else if (n == "omegaz") p.omega.z = v;
      else if (n == "diameter") p.diameter = v;
      else if (n == "radius") p.diameter = 2 * v;
      else if (n == "mass") p.mass = v;
    }
    if (id < 0 || !has_x) throw_input_error(where, "a dump needs the columns id x y z");
    insert_atom(current_, id, p, lineno, where);
  }

  std::string file_;
  std::vector<std::string> cols_;
  Atoms last_, current_;
  bool in_atoms_ = false, count_next_ = false;
  std::size_t declared_ = 0;  // ITEM: NUMBER OF ATOMS of the snapshot being read
  bool has_declared_ = false;
  bool atoms_seen_ = false;  // the snapshot being read has had its ITEM: ATOMS line
  bool timestep_seen_ = false;
  std::string declared_where_;
};

std::vector<ParticleSpec> parse_lammps_dump(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  DumpReader reader(file);
  std::size_t lineno = 0;
  for (std::string line; std::getline(in, line);) reader.line(line, ++lineno);
  check_complete_last_line(text, file, lineno);
  return reader.finish();
}

}  // namespace

std::string lammps_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

std::string evaluator_style(const Scene& s) {
  return with_evaluator(s.contact.model, false, []<class E>() { return std::string(E::kLammpsStyle); });
}

}  // namespace

// gran/*/history and wall/gran have no rolling resistance; pair granular's "rolling sds" is
// not this model either (README, rolling resistance).
std::string lammps_pair_style(const Scene& s) {
  if (s.contact.roll.mu > 0.0) throw_input_error("contact.mu_roll", "LAMMPS gran/*/history has no rolling resistance: export needs 0");
  return "pair_style gran/" + evaluator_style(s) + " " + contact_args(contact_params(s.contact));
}

std::string lammps_wall_fix(const Scene& s, const Wall& w, const std::string& id, const std::string& group,
                            const std::string& extra) {
  // Each wall with its own law: a [[plane]] may have its own (scene_world.hpp, plane_contact).
  if (w.params.roll.mu > 0.0)
    throw_input_error(w.params.roll.mu == s.wall.roll.mu ? "wall.mu_roll" : "mu_roll of [[plane]] '" + w.name + "'",
                      "LAMMPS wall/gran has no rolling resistance: export needs 0");
  return "fix " + id + " " + group + " wall/gran " + evaluator_style(s) + " " + contact_args(w.params) + " " + wall_args(w) +
         (extra.empty() ? "" : " " + extra);
}

std::string lammps_data(const std::vector<ParticleSpec>& particles, const LammpsBox* box,
                        const std::vector<std::uint64_t>* ids) {
  auto id = [&](std::size_t i) { return ids ? (*ids)[i] : static_cast<std::uint64_t>(i + 1); };
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const ParticleSpec& p : particles) {
    lo = {std::min(lo.x, p.x.x), std::min(lo.y, p.x.y), std::min(lo.z, p.x.z)};
    hi = {std::max(hi.x, p.x.x), std::max(hi.y, p.x.y), std::max(hi.z, p.x.z)};
  }
  if (particles.empty()) lo = hi = {};
  double pad = 50.0;
  if (box) lo = box->lo, hi = box->hi, pad = 0.0;
  std::ostringstream d;
  d << "LAMMPS data file written by hscell (atom type 1: moving grain, type 2: fixed grain)\n\n"
    << particles.size() << " atoms\n2 atom types\n\n"
    << f17(lo.x - pad) << " " << f17(hi.x + pad) << " xlo xhi\n"
    << f17(lo.y - pad) << " " << f17(hi.y + pad) << " ylo yhi\n"
    << f17(lo.z - pad) << " " << f17(hi.z + pad) << " zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const ParticleSpec& p = particles[i];
    double density = p.mass / (std::numbers::pi / 6.0 * p.diameter * p.diameter * p.diameter);
    d << id(i) << (p.fixed ? " 2 " : " 1 ") << f17(p.diameter) << " " << f17(density) << " " << f17(p.x.x) << " " << f17(p.x.y) << " "
      << f17(p.x.z) << "\n";
  }
  d << "\nVelocities\n\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const ParticleSpec& p = particles[i];
    d << id(i) << " " << f17(p.v.x) << " " << f17(p.v.y) << " " << f17(p.v.z) << " " << f17(p.omega.x) << " "
      << f17(p.omega.y) << " " << f17(p.omega.z) << "\n";
  }

  return d.str();
}

LammpsExport export_lammps(const Scene& s, const std::vector<ParticleSpec>& particles, const LammpsRunSpec& run) {
  std::vector<Wall> walls = scene_walls(s);
  const std::string data = lammps_data(particles);
  const std::int64_t steps = run.steps > 0 ? run.steps : std::llround(s.run.duration / s.run.dt);
  const std::int64_t dump_every = run.dump_every > 0 ? run.dump_every : steps;
  std::ostringstream in;
  in << "# LAMMPS input written by hscell export-lammps: the same grains, contacts and walls\n"
     << "units lj\natom_style sphere\ndimension 3\nboundary f f f\ncomm_modify vel yes\nnewton off\n"
     << "atom_modify map array\n"
     << "read_data " << run.data_file << "\n"
     << lammps_pair_style(s) << "\n"
     << "pair_coeff * *\n"
     << "neighbor " << f17(s.run.skin) << " bin\nneigh_modify delay 0 every 1 check yes\n"
     << "timestep " << f17(s.run.dt) << "\n";
  const bool any_fixed = std::any_of(particles.begin(), particles.end(), [](const ParticleSpec& p) { return p.fixed; });
  if (any_fixed) {
    // Type 2 grains are the fixed ones: frozen, and meff = the other grain's mass as in hscell.
    // Frozen grains never move: their own pairs need no neighbour list (as hscell skips them).
    in << "neigh_modify exclude type 2 2\n"
       << "group frozen type 2\ngroup mobile type 1\n"
       << "fix integrate mobile nve/sphere\nfix hold frozen freeze\n";
  } else {
    in << "fix integrate all nve/sphere\n";
  }
  const double g = norm(s.gravity);
  if (g > 0)
    in << "fix gravity all gravity " << f17(g) << " vector " << f17(s.gravity.x / g) << " " << f17(s.gravity.y / g) << " "
       << f17(s.gravity.z / g) << "\n";
  for (std::size_t k = 0; k < walls.size(); ++k) in << lammps_wall_fix(s, walls[k], "wall" + std::to_string(k), "all") << "\n";
  in << "thermo_modify lost ignore\nthermo " << std::max<std::int64_t>(1, steps / 10) << "\n"
     << "dump out all custom " << dump_every << " " << run.dump_file
     << " id type x y z vx vy vz omegax omegay omegaz diameter mass\n"
     << "dump_modify out format float %.17g sort id\n"
     << "run " << steps << "\n";
  return {data, in.str()};
}

std::vector<ParticleSpec> read_lammps_data(const std::filesystem::path& path) {
  return parse_lammps_data(read_input_file(path, "file"), path.string());
}

std::vector<ParticleSpec> read_lammps_dump(const std::filesystem::path& path) {
  return parse_lammps_dump(read_input_file(path, "file"), path.string());
}

std::vector<ParticleSpec> read_lammps_particles(const std::filesystem::path& path) {
  const std::string text = read_input_file(path, "particles file");
  if (text.rfind("ITEM:", 0) == 0) return parse_lammps_dump(text, path.string());
  return parse_lammps_data(text, path.string());
}

}  // namespace hscell::dem
