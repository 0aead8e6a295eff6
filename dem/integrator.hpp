#pragma once
// Time integration. Velocity Verlet is LAMMPS fix nve/sphere, operation for operation. Gear-3
// is the third-order predictor-corrector (positions and three scaled derivatives, Allen &
// Tildesley's coefficients for second-order equations; the angular velocity as a first-order
// equation with two derivatives).
#include <vector>

#include "common/binary_io.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"

namespace hscell::dem {

enum class IntegratorKind { verlet, gear3 };

// Sleeping grains (dem/sleep.hpp; Verlet only) stay where they are, as fixed ones do: only the
// `active` particles are looked at, and those flagged asleep left alone. Default: none.
// `split`: the force stages' team split (a neighbour list's offsets, dem/parallel.hpp's
// particle_range), so that each thread integrates the particles whose forces it computed.
struct Asleep {
  const std::uint8_t* flag = nullptr;
  const std::vector<std::uint32_t>* active = nullptr;
  const std::vector<std::uint32_t>* split = nullptr;
};

constexpr double kInertiaFactor = 0.4;  // a solid sphere's inertia, 0.4 m r^2, as nve/sphere

// nve/sphere's half steps of v and of omega for grain i, in its order of operations (dtf = dt / 2).
inline void verlet_half_velocity(Particles& p, std::size_t i, double dtf) {
  const double dtfm = dtf / p.mass[i];
  p.v[i].x += dtfm * p.f[i].x;
  p.v[i].y += dtfm * p.f[i].y;
  p.v[i].z += dtfm * p.f[i].z;
}
inline void verlet_half_spin(Particles& p, std::size_t i, double dtf) {
  const double dtirotate = (dtf / kInertiaFactor) / (p.radius[i] * p.radius[i] * p.mass[i]);
  p.omega[i].x += dtirotate * p.torque[i].x;
  p.omega[i].y += dtirotate * p.torque[i].y;
  p.omega[i].z += dtirotate * p.torque[i].z;
}
// Whether the integrator moves grain i: not fixed, not asleep (asleep: Asleep::flag, or null).
inline bool moves(const Particles& p, const std::uint8_t* asleep, std::size_t i) {
  return !(p.fixed[i] || (asleep && asleep[i]));
}
// The second half step of a grain, for a loop that does more with each (a sleeping pour's doze).
inline void verlet_half_kick(Particles& p, std::size_t i, double dtf) {
  verlet_half_velocity(p, i, dtf);
  verlet_half_spin(p, i, dtf);
}

class Integrator {
 public:
  explicit Integrator(IntegratorKind kind) : kind_(kind) {}
  IntegratorKind kind() const { return kind_; }

  // Before the forces of a step: Verlet's half kick and drift, or Gear's prediction. With a
  // watch, the neighbour list's rebuild test goes with it, each thread over the particles it has
  // just moved (and those of its part that did not move): true when one is far.
  bool before_forces(Particles& p, double dt, Asleep asleep = {}, const RebuildWatch* watch = nullptr);
  // After the forces: Verlet's second half kick, or Gear's correction.
  void after_forces(Particles& p, double dt, Asleep asleep = {});
  // Gear needs the accelerations of the initial state: call after the set-up forces, for the
  // particles from index `from` on (those new since the last start).
  void start(const Particles& p, double dt, std::size_t from = 0);
  // Keeps per-particle state in step with Particles::permute; new particles start at rest
  // in the higher derivatives.
  void permute(const std::vector<std::uint32_t>& order);
  void resize(std::size_t n);
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

 private:
  IntegratorKind kind_;
  // Gear-3 scaled derivatives: r2 = a dt^2/2, r3 = b dt^3/6; angular: w1 = w' dt, w2 = w'' dt^2/2.
  std::vector<Vec3> r2_, r3_, w1_, w2_;
};

}  // namespace hscell::dem
