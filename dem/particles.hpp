#pragma once
// Particle data as flat arrays (structure of arrays). A particle's stable id is never reused;
// its index changes when arrays are sorted or lost grains are removed (HOOMD's tag/rtag).
#include <cstdint>
#include <vector>

#include "common/binary_io.hpp"
#include "dem/vec3.hpp"

namespace hscell::dem {

struct ParticleInit {
  Vec3 x, v, omega;
  double diameter = 1.0;
  double mass = 1.0;
  bool fixed = false;  // never moves (rough-bottom grains); infinite mass in contacts
};

struct Particles {
  std::vector<std::uint64_t> id;
  std::vector<Vec3> x, v, omega, f, torque;
  std::vector<double> radius, mass;
  std::vector<std::uint8_t> fixed;
  std::uint64_t next_id = 0;

  std::size_t size() const { return id.size(); }

  // Returns the new particle's id.
  std::uint64_t add(const ParticleInit& p);

  // Keeps particle order[k] at index k, for k < order.size(): sorting and removal in one.
  void permute(const std::vector<std::uint32_t>& order);

  // Exact binary image, for checkpoints.
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

  // Solid sphere: I = 2/5 m R^2.
  double inertia(std::size_t i) const { return 0.4 * mass[i] * radius[i] * radius[i]; }
};

// Applies `order` (as in Particles::permute) to any per-particle array.
template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}

}  // namespace hscell::dem
