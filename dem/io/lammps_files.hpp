#pragma once
// LAMMPS interchange: an equivalent LAMMPS input (data file + input script) for a scene, and
// particles read back from a LAMMPS data file (atom_style sphere) or text dump.
#include <filesystem>
#include <string>
#include <vector>

#include "dem/scene.hpp"
#include "dem/wall.hpp"

namespace hscell::dem {

// Fixed grains in every file hscell writes and reads: atom type 2 is fixed, type 1 moves, any
// other type is refused (docs/outputs.md).
inline constexpr int kMovingAtomType = 1;
inline constexpr int kFixedAtomType = 2;

struct LammpsExport {
  std::string data;   // the data file: atoms and velocities
  std::string input;  // the input script that reads it and runs
};

struct LammpsRunSpec {
  std::int64_t steps = 0;          // 0: run.duration / run.dt
  std::int64_t dump_every = 0;     // 0: only the last step
  std::string data_file = "data.lmp";
  std::string dump_file = "dump.lmp";
};

// The scene's particles (explicit or given), walls and contact law as LAMMPS commands:
// pair gran/hooke/history (or hertz/history), fix wall/gran per wall, fix nve/sphere, gravity.
// Walls must be axis-aligned planes (LAMMPS wall/gran xplane/yplane/zplane); a finite plate
// (x_max) is exported as an infinite plane, which is exact as long as no grain passes its end.
LammpsExport export_lammps(const Scene& s, const std::vector<ParticleSpec>& particles, const LammpsRunSpec& run);

// A number as LAMMPS input reads it back exactly (%.17g).
std::string lammps_number(double v);

// "pair_style gran/hooke/history kn kt gamma_n gamma_t mu 1" (or hertz) for the scene's contacts.
std::string lammps_pair_style(const Scene& s);
// "fix ID GROUP wall/gran hooke/history ... zplane 0 NULL" for one of the scene's planes, with
// `extra` after it (e.g. "contacts").
std::string lammps_wall_fix(const Scene& s, const Wall& w, const std::string& id, const std::string& group,
                            const std::string& extra = "");

// A data file (atom_style sphere, with velocities) of these particles; fixed ones are type 2.
// The box: [lo, hi] if given, else one that holds every grain with room to move.
struct LammpsBox {
  Vec3 lo, hi;
};
// `ids`: the atom ids to write, one per particle (a run's final.data keeps the ids its dumps and
// frames use); none: 1 to n.
std::string lammps_data(const std::vector<ParticleSpec>& particles, const LammpsBox* box = nullptr,
                        const std::vector<std::uint64_t>* ids = nullptr);

// Fixed grains are atom type 2 (kFixedAtomType), in data files and dumps alike.
// Reads "Atoms # sphere" (id type diameter density x y z) and the optional Velocities section.
std::vector<ParticleSpec> read_lammps_data(const std::filesystem::path& path);
// Reads the last snapshot of a text dump with columns id x y z (and, where present, type, vx vy vz,
// omegax omegay omegaz, diameter or radius, mass); rows sorted by id.
std::vector<ParticleSpec> read_lammps_dump(const std::filesystem::path& path);
// Either of the two, by content.
std::vector<ParticleSpec> read_lammps_particles(const std::filesystem::path& path);

}  // namespace hscell::dem
