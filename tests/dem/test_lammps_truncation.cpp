// A LAMMPS data file or dump cut at any byte (a copy interrupted, a full disk) is either refused
// or read whole: never read as the atoms that happen to be left (issue 19: a truncated file ran
// with 52 of 960 atoms and a cut coordinate).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "dem/io/lammps_files.hpp"

using namespace hscell;
using namespace hscell::dem;
namespace fs = std::filesystem;

namespace {

std::vector<ParticleSpec> some_particles() {
  std::vector<ParticleSpec> p;
  for (int i = 0; i < 12; ++i) {
    ParticleSpec s;
    s.x = {1.25 * i, 0.5 + 0.01 * i, 0.5 + 0.125 * (i % 3)};
    s.v = {0.1 * i, -0.25, 0.0};
    s.omega = {0.0, 0.5 * i, 0.0};
    s.diameter = 1.0 + 0.01 * i;
    s.mass = 0.5 + 0.03125 * i;
    s.fixed = i % 5 == 0;
    p.push_back(s);
  }
  return p;
}

std::string dump_of(const std::vector<ParticleSpec>& p) {
  std::string d = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" + std::to_string(p.size()) +
                  "\nITEM: BOX BOUNDS ff ff ff\n-50 50\n-50 50\n-50 50\nITEM: ATOMS id x y z diameter\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    char line[160];
    std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g %.17g\n", i + 1, p[i].x.x, p[i].x.y, p[i].x.z, p[i].diameter);
    d += line;
  }
  return d;
}

// The atoms themselves: positions, sizes, masses, types.
bool same_atoms(const std::vector<ParticleSpec>& a, const std::vector<ParticleSpec>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x.x != b[i].x.x || a[i].x.y != b[i].x.y || a[i].x.z != b[i].x.z || a[i].diameter != b[i].diameter ||
        a[i].mass != b[i].mass || a[i].fixed != b[i].fixed)
      return false;
  return true;
}

// Velocities as in the whole file, or none at all: a file cut just before its optional
// Velocities section is a complete data file without one.
bool same_or_no_velocities(const std::vector<ParticleSpec>& got, const std::vector<ParticleSpec>& whole) {
  bool same = true, none = true;
  for (std::size_t i = 0; i < got.size(); ++i) {
    same = same && got[i].v.x == whole[i].v.x && got[i].v.y == whole[i].v.y && got[i].omega.y == whole[i].omega.y;
    none = none && got[i].v.x == 0.0 && got[i].v.y == 0.0 && got[i].omega.y == 0.0;
  }
  return same || none;
}

// Every prefix of `text`: refused with InputError, or the very particles of the whole file.
void every_cut_is_refused_or_whole(const std::string& text, const std::string& name) {
  const fs::path file = fs::temp_directory_path() / ("hscell_truncation_" + std::to_string(::getpid()) + "_" + name);
  auto read = [&](std::size_t n) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text.substr(0, n);
    return read_lammps_particles(file);
  };
  const std::vector<ParticleSpec> whole = read(text.size());
  std::size_t refused = 0;
  for (std::size_t n = 0; n < text.size(); ++n) {
    try {
      const auto got = read(n);
      EXPECT_TRUE(same_atoms(got, whole) && same_or_no_velocities(got, whole)) << name << " cut at byte " << n << " of " << text.size() << " read " << got.size()
                                    << " particles, not the whole file's " << whole.size();
    } catch (const InputError&) {
      ++refused;
    }
  }
  fs::remove(file);
  EXPECT_GT(refused, text.size() / 2) << name;
}

}  // namespace

TEST(LammpsTruncation, ADataFileCutAnywhereIsRefusedOrReadWhole) {
  every_cut_is_refused_or_whole(lammps_data(some_particles()), "pile.data");
}

TEST(LammpsTruncation, ADumpCutAnywhereIsRefusedOrReadWhole) {
  every_cut_is_refused_or_whole(dump_of(some_particles()), "pile.dump");
}
