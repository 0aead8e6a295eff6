#include "dem/forces.hpp"
#include "dem/parallel.hpp"

#include <algorithm>

#include "dem/contact_law.hpp"

namespace hscell::dem {
namespace {

inline double effective_mass(const Particles& p, std::size_t i, std::size_t j) {
  if (p.fixed[i]) return p.mass[j];
  if (p.fixed[j]) return p.mass[i];
  return p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
}

template <bool Friction, bool Hertz>
void pair_kernel(const Particles& p, NeighborList& nl, const ContactParams& prm, const StepContext& ctx,
                 PairForceBuffer& buf) {
  const std::size_t n = p.size();
  buf.force.resize(nl.pairs());
  buf.torque.resize(nl.pairs());
  const auto& partner = nl.partner();
  auto& shear = nl.shear();
  auto& touch = nl.touching();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 del = xi - p.x[j];
      const double rsq = norm2(del);
      const double radsum = ri + p.radius[j];
      if (rsq >= radsum * radsum) {
        touch[k] = 0;
        shear[k] = {};
        buf.force[k] = {};
        buf.torque[k] = {};
        continue;
      }
      touch[k] = 1;
      ContactGeometry g{del, rsq, radsum, ri * p.radius[j] / radsum};
      ContactKinematics kin{p.v[i] - p.v[j], p.omega[i] * ri + p.omega[j] * p.radius[j], effective_mass(p, i, j)};
      ContactResult r = contact_law<Friction, Hertz>(prm, ctx.dt, ctx.update_history, g, kin, shear[k]);
      buf.force[k] = r.force;
      buf.torque[k] = r.torque;
    }
  }
}

// Wall loads are summed per fixed chunk of particles and the chunks then in order, so the sums
// do not depend on the number of threads.
constexpr std::size_t kWallChunk = 512;

template <bool Friction, bool Hertz>
void wall_kernel(Particles& p, const std::vector<Wall>& walls, WallHistory& hist, const StepContext& ctx,
                 std::vector<WallLoad>& loads) {
  const std::size_t n = p.size();
  const std::size_t nw = walls.size();
  const std::size_t chunks = (n + kWallChunk - 1) / kWallChunk;
  std::vector<WallLoad> partial(chunks * nw);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t end = std::min(n, (c + 1) * kWallChunk);
    for (std::size_t i = c * kWallChunk; i < end; ++i) {
      if (p.fixed[i]) continue;
      const double ri = p.radius[i];
      for (std::size_t w = 0; w < nw; ++w) {
        const Wall& wall = walls[w];
        Vec3& shear = hist.shear[w][i];
        const double h = dot(p.x[i] - wall.point, wall.normal);
        if (h >= ri || p.x[i].x > wall.x_max) {
          shear = {};
          continue;
        }
        ContactGeometry g{wall.normal * h, h * h, ri, ri};
        ContactKinematics kin{p.v[i], p.omega[i] * ri, p.mass[i]};
        ContactResult r = contact_law<Friction, Hertz>(wall.params, ctx.dt, ctx.update_history, g, kin, shear);
        p.f[i] += r.force;
        p.torque[i] -= r.torque * ri;
        WallLoad& L = partial[c * nw + w];
        const Vec3 fn = wall.normal * dot(r.force, wall.normal);
        L.normal += fn;
        L.tangential += r.force - fn;
        ++L.contacts;
      }
    }
  }
  loads.assign(nw, WallLoad{});
  for (std::size_t c = 0; c < chunks; ++c)
    for (std::size_t w = 0; w < nw; ++w) {
      loads[w].normal += partial[c * nw + w].normal;
      loads[w].tangential += partial[c * nw + w].tangential;
      loads[w].contacts += partial[c * nw + w].contacts;
    }
}

}  // namespace

void WallHistory::resize(std::size_t walls, std::size_t particles) {
  shear.resize(walls);
  for (auto& s : shear) s.resize(particles);
}

void WallHistory::permute(const std::vector<std::uint32_t>& order) {
  for (auto& s : shear) permute_array(s, order);
}

PairKernel select_pair_kernel(ContactModel model, bool friction) {
  if (model == ContactModel::hertz) return friction ? pair_kernel<true, true> : pair_kernel<false, true>;
  return friction ? pair_kernel<true, false> : pair_kernel<false, false>;
}

WallKernel select_wall_kernel(ContactModel model, bool friction) {
  if (model == ContactModel::hertz) return friction ? wall_kernel<true, true> : wall_kernel<false, true>;
  return friction ? wall_kernel<true, false> : wall_kernel<false, false>;
}

void gather_pair_forces(Particles& p, const NeighborList& nl, const PairForceBuffer& buf) {
  const std::size_t n = p.size();
  const auto& rpair = nl.rpair();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f{}, t{};
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      f += buf.force[k];
      t += buf.torque[k];
    }
    for (std::uint32_t m = nl.rbegin(i); m < nl.rend(i); ++m) {
      const std::uint32_t k = rpair[m];
      f -= buf.force[k];
      t += buf.torque[k];
    }
    p.f[i] = f;
    p.torque[i] = t * (-p.radius[i]);
  }
}

void add_gravity(Particles& p, Vec3 g) {
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i)
    if (!p.fixed[i]) p.f[i] += g * p.mass[i];
}

}  // namespace hscell::dem
