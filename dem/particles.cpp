#include "dem/particles.hpp"

namespace hscell::dem {

std::uint64_t Particles::add(const ParticleInit& p) {
  id.push_back(next_id);
  x.push_back(p.x);
  v.push_back(p.v);
  omega.push_back(p.omega);
  f.push_back({});
  torque.push_back({});
  radius.push_back(0.5 * p.diameter);
  mass.push_back(p.mass);
  fixed.push_back(p.fixed ? 1 : 0);
  return next_id++;
}

void Particles::permute(const std::vector<std::uint32_t>& order) {
  permute_array(id, order);
  permute_array(x, order);
  permute_array(v, order);
  permute_array(omega, order);
  permute_array(f, order);
  permute_array(torque, order);
  permute_array(radius, order);
  permute_array(mass, order);
  permute_array(fixed, order);
}

}  // namespace hscell::dem
