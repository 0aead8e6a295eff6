#include "dem/io/scene_particles.hpp"

#include "dem/io/lammps_files.hpp"
#include "dem/scene_check.hpp"

namespace hscell::dem {

std::vector<ParticleSpec> scene_particles(const Scene& s) {
  std::vector<ParticleSpec> out = s.particles;
  if (!s.particles_from.empty()) {
    std::vector<ParticleSpec> more = read_lammps_particles(s.particles_from);
    validate_particles(s, more, "particles.from " + s.particles_from + ": atom");
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

}  // namespace hscell::dem
