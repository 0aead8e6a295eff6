#pragma once
// The particles a scene starts with: its explicit [[particle]] entries, then those of
// particles.from (a LAMMPS data file or dump), checked like explicit ones.
#include <vector>

#include "dem/scene.hpp"

namespace hscell::dem {

std::vector<ParticleSpec> scene_particles(const Scene& s);

}  // namespace hscell::dem
