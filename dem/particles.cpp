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

void Particles::save(BinaryWriter& out) const {
  out.vec(id);
  out.vec(x);
  out.vec(v);
  out.vec(omega);
  out.vec(f);
  out.vec(torque);
  out.vec(radius);
  out.vec(mass);
  out.vec(fixed);
  out.pod(next_id);
}

void Particles::load(BinaryReader& in) {
  in.vec(id);
  in.vec(x);
  in.vec(v);
  in.vec(omega);
  in.vec(f);
  in.vec(torque);
  in.vec(radius);
  in.vec(mass);
  in.vec(fixed);
  in.pod(next_id);
  const std::size_t n = id.size();
  if (x.size() != n || v.size() != n || omega.size() != n || f.size() != n || torque.size() != n || radius.size() != n ||
      mass.size() != n || fixed.size() != n)
    in.fail("particle arrays of different lengths");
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
