#include "dem/integrator.hpp"
#include "dem/parallel.hpp"

#include <atomic>

namespace hscell::dem {
namespace {

// Gear coefficients: 4-value second-order (positions), 3-value first-order (spin).
constexpr double g0 = 1.0 / 6.0, g1 = 5.0 / 6.0, g2 = 1.0, g3 = 1.0 / 3.0;
constexpr double h0 = 5.0 / 12.0, h1 = 1.0, h2 = 0.5;

// Part `me` of `team` of the particles (of `asleep.active`, if given), split as the force stages
// split them.
ParticleRange team_part(const Particles& p, Asleep asleep, std::size_t me, std::size_t team) {
  return particle_range(asleep.split, asleep.active, p.size(), me, team);
}

// Calls f(i) for every particle that moves (not fixed, not asleep), over `asleep.active` if given;
// with a watch, true when one of them, moved or not, is far (RebuildWatch).
template <class F>
bool for_each_moving(const Particles& p, Asleep asleep, const RebuildWatch* watch, F f) {
  const std::size_t m = asleep.active ? asleep.active->size() : p.size();
  std::atomic<bool> far{false};
  parallel_team(m, [&](std::size_t me, std::size_t team) {
    const ParticleRange part = team_part(p, asleep, me, team);
    bool any = false;
    for (std::size_t a = part.lo; a < part.hi; ++a) {
      const std::size_t i = part[a];
      if (moves(p, asleep.flag, i)) f(i);
      any = any || (watch && watch->far(p, i));
    }
    if (any) far.store(true, std::memory_order_relaxed);
  });
  return far.load(std::memory_order_relaxed);
}

// Verlet's half steps over every particle (no sleepers), in flat loops over the coordinates
// that the compiler vectorises: the same operations as verlet_half_kick, a fixed grain's
// values kept by a select instead of a branch. With `drift` the positions move by dt v too.
template <bool Drift>
bool verlet_half_all(Particles& p, Asleep asleep, double dtf, double dtfrotate, double dt,
                     const RebuildWatch* watch = nullptr) {
  const std::size_t n = p.size();
  std::atomic<bool> far{false};
  parallel_team(n, [&](std::size_t me, std::size_t team) {
    double* x = &p.x.data()->x;
    double* v = &p.v.data()->x;
    double* w = &p.omega.data()->x;
    const double* f = &p.f.data()->x;
    const double* t = &p.torque.data()->x;
    const double* mass = p.mass.data();
    const double* rad = p.radius.data();
    const std::uint8_t* fixed = p.fixed.data();
    const ParticleRange part = team_part(p, asleep, me, team);  // no one asleep: only the split
    const std::size_t lo = part.lo, hi = part.hi;
#pragma omp simd
    for (std::size_t i = lo; i < hi; ++i) {
      const bool moves = !fixed[i];
      const double dtfm = dtf / mass[i];
      const double dtirotate = dtfrotate / (rad[i] * rad[i] * mass[i]);
      for (std::size_t c = 0; c < 3; ++c) {
        const double vc = v[3 * i + c] + dtfm * f[3 * i + c];
        v[3 * i + c] = moves ? vc : v[3 * i + c];
        if constexpr (Drift) x[3 * i + c] = moves ? x[3 * i + c] + dt * vc : x[3 * i + c];
        const double wc = w[3 * i + c] + dtirotate * t[3 * i + c];
        w[3 * i + c] = moves ? wc : w[3 * i + c];
      }
    }
    if (!watch) return;
    // The positions just written are in this core's cache.
    bool any = false;
    for (std::size_t i = lo; i < hi && !any; ++i) any = watch->far(p, i);
    if (any) far.store(true, std::memory_order_relaxed);
  });
  return far.load(std::memory_order_relaxed);
}

}  // namespace

void Integrator::resize(std::size_t n) {
  if (kind_ != IntegratorKind::gear3) return;
  r2_.resize(n);
  r3_.resize(n);
  w1_.resize(n);
  w2_.resize(n);
}

void Integrator::save(BinaryWriter& out) const {
  out.vec(r2_);
  out.vec(r3_);
  out.vec(w1_);
  out.vec(w2_);
}

void Integrator::load(BinaryReader& in) {
  in.vec(r2_);
  in.vec(r3_);
  in.vec(w1_);
  in.vec(w2_);
}

void Integrator::permute(const std::vector<std::uint32_t>& order) {
  if (kind_ != IntegratorKind::gear3) return;
  permute_array(r2_, order);
  permute_array(r3_, order);
  permute_array(w1_, order);
  permute_array(w2_, order);
}

void Integrator::start(const Particles& p, double dt, std::size_t from) {
  if (kind_ != IntegratorKind::gear3) return;
  resize(p.size());
  for (std::size_t i = from; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    r2_[i] = p.f[i] * (0.5 * dt * dt / p.mass[i]);
    r3_[i] = {};
    w1_[i] = p.torque[i] * (dt / p.inertia(i));
    w2_[i] = {};
  }
}

bool Integrator::before_forces(Particles& p, double dt, Asleep asleep, const RebuildWatch* watch) {
  const std::size_t n = p.size();
  if (kind_ == IntegratorKind::verlet) {
    const double dtf = 0.5 * dt;
    const double dtfrotate = dtf / kInertiaFactor;
    if (!asleep.flag && !asleep.active) return verlet_half_all<true>(p, asleep, dtf, dtfrotate, dt, watch);
    return for_each_moving(p, asleep, watch, [&](std::size_t i) {
      verlet_half_velocity(p, i, dtf);
      p.x[i].x += dt * p.v[i].x;
      p.x[i].y += dt * p.v[i].y;
      p.x[i].z += dt * p.v[i].z;
      verlet_half_spin(p, i, dtf);
    });
  }
  resize(n);
  parallel_for(n, [&](std::size_t i) {
    if (p.fixed[i]) return;
    Vec3 r1 = p.v[i] * dt;
    p.x[i] += r1 + r2_[i] + r3_[i];
    r1 += r2_[i] * 2.0 + r3_[i] * 3.0;
    r2_[i] += r3_[i] * 3.0;
    p.v[i] = r1 * (1.0 / dt);
    Vec3 w0 = p.omega[i] + w1_[i] + w2_[i];
    w1_[i] += w2_[i] * 2.0;
    p.omega[i] = w0;
  });
  return watch && parallel_any(n, [&](std::size_t i) { return watch->far(p, i); });
}

void Integrator::after_forces(Particles& p, double dt, Asleep asleep) {
  const std::size_t n = p.size();
  if (kind_ == IntegratorKind::verlet) {
    const double dtf = 0.5 * dt;
    const double dtfrotate = dtf / kInertiaFactor;
    if (!asleep.flag && !asleep.active) {
      verlet_half_all<false>(p, asleep, dtf, dtfrotate, dt);
      return;
    }
    for_each_moving(p, asleep, nullptr, [&](std::size_t i) { verlet_half_kick(p, i, dtf); });
    return;
  }
  parallel_for(n, [&](std::size_t i) {
    if (p.fixed[i]) return;
    const Vec3 corr = p.f[i] * (0.5 * dt * dt / p.mass[i]) - r2_[i];
    p.x[i] += corr * g0;
    p.v[i] += corr * (g1 / dt);
    r2_[i] += corr * g2;
    r3_[i] += corr * g3;
    const Vec3 wcorr = p.torque[i] * (dt / p.inertia(i)) - w1_[i];
    p.omega[i] += wcorr * h0;
    w1_[i] += wcorr * h1;
    w2_[i] += wcorr * h2;
  });
}

}  // namespace hscell::dem
