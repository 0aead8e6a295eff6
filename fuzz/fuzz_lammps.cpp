// libFuzzer target: the LAMMPS readers behind `particles.from` (dem/io/lammps_files:
// read_lammps_particles, which picks read_lammps_data or read_lammps_dump by content), then the
// particle checks a run applies to them (validate_particles against a scene with a bottom wall).
// The readers take a path, so each input is written to a file in a private temporary folder.
//
// Invariants beyond "InputError or success": particles that were read are written by
// lammps_data() as a data file that reads back to as many particles; and the input cut short
// (at a byte the input itself chooses) is refused or reads the same atoms, never the atoms that
// happen to be left (issue 19).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"
#include "dem/io/lammps_files.hpp"
#include "dem/scene_check.hpp"
#include "fuzz_common.hpp"

using namespace hscell;
namespace fs = std::filesystem;

namespace {

fs::path work_file(const char* name) {
  static const fs::path dir = [] {
    std::string t = (fs::temp_directory_path() / "hscell_fuzz_lammps_XXXXXX").string();
    if (!::mkdtemp(t.data())) std::abort();
    return fs::path(t);
  }();
  return dir / name;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > fuzz::kMaxInput) return -1;
  const fs::path input = work_file("input.data");
  write(input, fuzz::as_text(data, size));
  std::vector<dem::ParticleSpec> particles;
  try {
    particles = dem::read_lammps_particles(input);
  } catch (const InputError&) {
    return 0;  // refused, with a message: the normal outcome for bad input
  }
  if (particles.empty()) fuzz::fail("fuzz_lammps", "a file was read without error and gave no particles");

  // What export-lammps writes reads back (same count; values as %.17g).
  const fs::path again = work_file("again.data");
  write(again, dem::lammps_data(particles));
  std::vector<dem::ParticleSpec> back;
  try {
    back = dem::read_lammps_data(again);
  } catch (const InputError& e) {
    fuzz::fail("fuzz_lammps", std::string("lammps_data() of particles read does not read back: ") + e.what());
  }
  if (back.size() != particles.size())
    fuzz::fail("fuzz_lammps", "lammps_data() round trip gave " + std::to_string(back.size()) + " particles for " +
                                  std::to_string(particles.size()));

  // The same input truncated: refused, or the same atoms (a cut just before an optional
  // Velocities section leaves a complete file without velocities). Not for a dump of several
  // snapshots: cut between two, the earlier one is a complete dump by itself.
  const std::string text = fuzz::as_text(data, size);
  const bool one_snapshot = text.find("ITEM: TIMESTEP") == text.rfind("ITEM: TIMESTEP");
  const std::size_t cut = size > 1 ? (static_cast<std::size_t>(data[size - 1]) * 131 + size / 2) % size : 0;
  const fs::path cut_file = work_file("cut.data");
  write(cut_file, fuzz::as_text(data, cut));
  if (one_snapshot) try {
    const std::vector<dem::ParticleSpec> part = dem::read_lammps_particles(cut_file);
    bool same = part.size() == particles.size();
    for (std::size_t i = 0; same && i < part.size(); ++i)
      same = part[i].x.x == particles[i].x.x && part[i].x.y == particles[i].x.y && part[i].x.z == particles[i].x.z &&
             part[i].diameter == particles[i].diameter && part[i].mass == particles[i].mass;
    if (!same)
      fuzz::fail("fuzz_lammps", "the input cut at byte " + std::to_string(cut) + " of " + std::to_string(size) + " read " +
                                    std::to_string(part.size()) + " particles that are not the whole file's " +
                                    std::to_string(particles.size()));
  } catch (const InputError&) {
  }

  // As `hscell run` checks particles.from: a free scene with a floor at z = 0.
  dem::Scene scene;
  scene.protocol = dem::Protocol::free;
  scene.planes.push_back({"floor", {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}});
  try {
    dem::validate_particles(scene, particles, "particles.from fuzz.data: atom");
  } catch (const InputError&) {
  }
  return 0;
}
