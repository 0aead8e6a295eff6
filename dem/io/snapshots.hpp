#pragma once
// Particle snapshots for viewers: LAMMPS dump text (OVITO) and legacy VTK (ParaView), with
// per-particle velocity, force and contact count; and the state as a LAMMPS data file that a
// later scene can start from (particles.from).
#include <filesystem>
#include <vector>

#include "dem/scene.hpp"
#include "dem/io/particle_frames.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

// The particles of the world in id order, as a scene would give them.
std::vector<ParticleSpec> world_particles(const World& w);

void write_dump_snapshot(const std::filesystem::path& path, const World& w);
void write_vtk_snapshot(const std::filesystem::path& path, const World& w);
void write_data_snapshot(const std::filesystem::path& path, const World& w);

}  // namespace hscell::dem
