#include "dem/forces.hpp"
#include "dem/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <omp.h>


namespace hscell::dem {
namespace {

inline double effective_mass(const Particles& p, std::size_t i, std::size_t j) {
  if (p.fixed[i]) return p.mass[j];
  if (p.fixed[j]) return p.mass[i];
  return p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
}

// Moment of inertia of the relative rolling about the contact point, 1/I_r = 1/(I_i + m_i R_i^2)
// + 1/(I_j + m_j R_j^2); a fixed grain's is infinite.
inline double rolling_inertia(const Particles& p, std::size_t i) { return p.inertia(i) + p.mass[i] * p.radius[i] * p.radius[i]; }
inline double rolling_inertia(const Particles& p, std::size_t i, std::size_t j) {
  if (p.fixed[i]) return rolling_inertia(p, j);
  if (p.fixed[j]) return rolling_inertia(p, i);
  const double a = rolling_inertia(p, i), b = rolling_inertia(p, j);
  return a * b / (a + b);
}

// The set-up evaluation (history not advanced), scenes without friction and evaluators without
// a block loop: one pass, one pair at a time.
template <class E, bool Friction>
void pair_kernel_scalar(Particles& p, NeighborList& nl, const ContactParams& prm, const StepContext& ctx,
                        PairForceBuffer& buf) {
  constexpr std::size_t W = E::kHistoryWidth;
  const std::size_t n = p.size();
  const auto& partner = nl.partner();
  Vec3* hist = nl.history().data();
  auto& touch = nl.touching();
  const std::uint32_t* act = ctx.active ? ctx.active->data() : nullptr;
  const std::size_t m = act ? ctx.active->size() : n;
  parallel_for(m, [&](std::size_t a) {
    const std::size_t i = act ? act[a] : a;
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = partner[k];
      const Vec3 del = xi - p.x[j];
      const double rsq = norm2(del);
      const double radsum = ri + p.radius[j];
      if (rsq >= radsum * radsum) {
        touch[k] = 0;
        for (std::size_t s = 0; s < W; ++s) hist[W * k + s] = {};
        buf.force[k] = {};
        buf.torque[k] = {};
        if constexpr (E::kRolling) buf.roll[k] = {};
        continue;
      }
      touch[k] = 1;
      ContactGeometry g{del, rsq, radsum, ri * p.radius[j] / radsum};
      ContactKinematics kin{p.v[i] - p.v[j], p.omega[i] * ri + p.omega[j] * p.radius[j], effective_mass(p, i, j)};
      if constexpr (E::kRolling) kin.wdiff = p.omega[i] - p.omega[j], kin.irot = rolling_inertia(p, i, j);
      ContactResult r = E::template evaluate<Friction>(prm, ctx.dt, ctx.update_history, g, kin, hist + W * k);
      buf.force[k] = r.force;
      buf.torque[k] = r.torque;
      if constexpr (E::kRolling) buf.roll[k] = r.roll;
      fi += r.force;
      ti += r.torque;
    }
    p.f[i] = fi;
    p.torque[i] = ti;
  });
}

// The arrays of a frictional step, as raw pointers: each stage copies them into locals, which no
// store can alias (a lambda's captures can be, by the byte stores to `touch`: 10% slower, measured).
struct StepArrays {
  const std::uint32_t* partner;
  const std::uint32_t* owner;
  Vec3* shear;
  std::uint8_t* touch;
  Vec3* force;
  Vec3* torque;
  const Vec3* x;
  const Vec3* v;
  const Vec3* w;
  const double* rad;
  const double* mass;
  const std::uint8_t* fixed;
  Vec3* f;
  Vec3* t;
};

StepArrays step_arrays(Particles& p, NeighborList& nl, PairForceBuffer& buf) {
  return {nl.partner().data(), nl.owner().data(), nl.history().data(), nl.touching().data(), buf.force.data(),
          buf.torque.data(), p.x.data(), p.v.data(), p.omega.data(), p.radius.data(), p.mass.data(), p.fixed.data(),
          p.f.data(), p.torque.data()};
}

// The first pass: the pairs of the owners in `range` that touch, in pair order, written to
// contacts[0, count) (it grows as needed), and the owners' sums zeroed. A pair that does not
// touch has its history and forces cleared. Once a list has had one such pass, a pair that does
// not touch is clear already, so later passes write only where a pair begins or ends touching:
// the test is then branch-free and the rare change a well-predicted branch (whether a pair
// touches follows no pattern a predictor learns, and the stores of zeros were a third of it).
// With Flags false, the touch flags are not looked at (a step on kept contacts leaves them
// stale, for PairForceBuffer::settle to set).
template <bool Flags>
std::size_t list_contacts(const StepArrays& arr, const NeighborList& nl, const ParticleRange& range, bool fresh_list,
                          std::vector<std::uint32_t>& contacts) {
  const std::uint32_t* partner = arr.partner;
  Vec3* shear = arr.shear;
  std::uint8_t* touch = arr.touch;
  Vec3* force = arr.force;
  Vec3* torque = arr.torque;
  const Vec3* x = arr.x;
  const double* rad = arr.rad;
  Vec3* f = arr.f;
  Vec3* t = arr.t;
  std::size_t count = 0;
  for (std::size_t a = range.lo; a < range.hi; ++a) {
    const std::size_t i = range[a];
    const Vec3 xi = x[i];
    const double ri = rad[i];
    f[i] = {};
    t[i] = {};
    const std::uint32_t k0 = nl.begin(i), k1 = nl.end(i);
    if (contacts.size() < count + (k1 - k0)) contacts.resize(2 * (count + (k1 - k0)));
    std::uint32_t* out = contacts.data();
    for (std::uint32_t k = k0; k < k1; ++k) {
      const std::uint32_t j = partner[k];
      const double dx = xi.x - x[j].x, dy = xi.y - x[j].y, dz = xi.z - x[j].z;
      const double radsum = ri + rad[j];
      const bool touching = dx * dx + dy * dy + dz * dz < radsum * radsum;
      out[count] = k;
      count += touching;
      if constexpr (Flags) {
        if (fresh_list || touching != (touch[k] != 0)) {
          touch[k] = touching;
          if (!touching) shear[k] = force[k] = torque[k] = {};
        }
      }
    }
  }
  return count;
}

// The second pass: the branch-free law over blocks of contacts staged as structure of arrays
// (gathering by index is slow, and not generated, on this CPU; contiguous lanes are not), each
// contact's force summed onto its owner.
template <class E>
void law_over_contacts(const StepArrays& arr, const ContactParams& prm, double dt, const std::uint32_t* contacts,
                       std::size_t nc, ContactBlock& blk) {
  static_assert(E::kHistoryWidth == 1, "the block loop stages one history vector per contact");
  const std::uint32_t* partner = arr.partner;
  const std::uint32_t* owner = arr.owner;
  Vec3* shear = arr.shear;
  Vec3* force = arr.force;
  Vec3* torque = arr.torque;
  const Vec3* x = arr.x;
  const Vec3* v = arr.v;
  const Vec3* w = arr.w;
  const double* rad = arr.rad;
  const double* mass = arr.mass;
  const std::uint8_t* fixed = arr.fixed;
  Vec3* f = arr.f;
  Vec3* t = arr.t;
  for (std::size_t b0 = 0; b0 < nc; b0 += ContactBlock::kSize) {
    const std::size_t nb = std::min(ContactBlock::kSize, nc - b0);
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t k = contacts[b0 + m];
      const std::uint32_t i = owner[k], j = partner[k];
      const double ri = rad[i], rj = rad[j];
      blk.stage_kinematics(m, x[i], x[j], v[i], v[j], w[i], w[j], ri, rj);
      blk.ri[m] = ri;
      blk.rj[m] = rj;
      const double mi = mass[i], mj = mass[j];
      blk.meff[m] = fixed[i] ? mj : fixed[j] ? mi : mi * mj / (mi + mj);
      blk.ux[m] = shear[k].x;
      blk.uy[m] = shear[k].y;
      blk.uz[m] = shear[k].z;
    }
#pragma omp simd
    for (std::size_t m = 0; m < nb; ++m) {
      const double rsq = blk.dx[m] * blk.dx[m] + blk.dy[m] * blk.dy[m] + blk.dz[m] * blk.dz[m];
      const double radsum = blk.ri[m] + blk.rj[m];
      E::advance_lane(prm, dt, blk.dx[m], blk.dy[m], blk.dz[m], rsq, radsum, blk.ri[m] * blk.rj[m] / radsum, blk.vx[m],
                      blk.vy[m], blk.vz[m], blk.wx[m], blk.wy[m], blk.wz[m], blk.meff[m], blk.ux[m], blk.uy[m],
                      blk.uz[m], blk.fx[m], blk.fy[m], blk.fz[m], blk.tx[m], blk.ty[m], blk.tz[m]);
    }
    // Each pair's owner was handled by this thread, so its sums are this thread's to write;
    // contacts come in pair order, the order of the owner's own list.
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t k = contacts[b0 + m];
      const std::uint32_t i = owner[k];
      const Vec3 fk{blk.fx[m], blk.fy[m], blk.fz[m]}, tk{blk.tx[m], blk.ty[m], blk.tz[m]};
      shear[k] = {blk.ux[m], blk.uy[m], blk.uz[m]};
      force[k] = fk;
      torque[k] = tk;
      f[i] += fk;
      t[i] += tk;
    }
  }
}

// The law over a thread's kept contacts: the kinematics staged from the grains, the constants
// and histories read and written where they lie, each contact's outputs written by pair and
// summed onto its owner in slot order (pair order: the sums of law_over_contacts).
template <class E>
void law_over_kept(const StepArrays& arr, const ContactParams& prm, double dt, KeptContacts& kc, ContactBlock& blk) {
  const Vec3* x = arr.x;
  const Vec3* v = arr.v;
  const Vec3* w = arr.w;
  Vec3* f = arr.f;
  Vec3* t = arr.t;
  Vec3* force = arr.force;
  Vec3* torque = arr.torque;
  for (std::size_t b = 0; b < kc.blocks(); ++b) {
    const std::size_t s0 = b * KeptContacts::kBlock, nb = kc.used[b];
    const std::uint32_t* ci = kc.owner.data() + s0;
    const std::uint32_t* cj = kc.partner.data() + s0;
    const double* cri = kc.ri.data() + s0;
    const double* crj = kc.rj.data() + s0;
    const double* meff = kc.meff.data() + s0;
    double* ux = kc.ux.data() + s0;
    double* uy = kc.uy.data() + s0;
    double* uz = kc.uz.data() + s0;
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t i = ci[m], j = cj[m];
      blk.stage_kinematics(m, x[i], x[j], v[i], v[j], w[i], w[j], cri[m], crj[m]);
    }
#pragma omp simd
    for (std::size_t m = 0; m < nb; ++m) {
      const double rsq = blk.dx[m] * blk.dx[m] + blk.dy[m] * blk.dy[m] + blk.dz[m] * blk.dz[m];
      const double radsum = cri[m] + crj[m];
      E::advance_lane(prm, dt, blk.dx[m], blk.dy[m], blk.dz[m], rsq, radsum, cri[m] * crj[m] / radsum, blk.vx[m],
                      blk.vy[m], blk.vz[m], blk.wx[m], blk.wy[m], blk.wz[m], meff[m], ux[m], uy[m], uz[m], blk.fx[m],
                      blk.fy[m], blk.fz[m], blk.tx[m], blk.ty[m], blk.tz[m]);
    }
    const std::uint32_t* ck = kc.pair.data() + s0;
    for (std::size_t m = 0; m < nb; ++m) {
      const std::uint32_t i = ci[m], k = ck[m];
      const Vec3 fk{blk.fx[m], blk.fy[m], blk.fz[m]}, tk{blk.tx[m], blk.ty[m], blk.tz[m]};
      force[k] = fk;
      torque[k] = tk;
      f[i] += fk;
      t[i] += tk;
    }
  }
}

// A step with friction, part `me` of `team`: each thread a run of owners with an equal share of
// the pairs (results do not depend on the split: every pair is computed alone and summed onto its
// owner in pair order). With `keep`, on the thread's kept contacts: edited when they are the
// last evaluation's on this list and owners (`kept_before`), else laid out anew from the pair
// arrays.
template <class E>
void frictional_step_part(Particles& p, NeighborList& nl, const ContactParams& prm, const StepContext& ctx,
                          PairForceBuffer& buf, std::size_t me, std::size_t team, bool keep, bool kept_before) {
  // A thread's staging block is made by that thread: made by the main thread for the other one,
  // the other's staging ran 1.5 times slower (measured on the plain 10 003-grain pile).
  if (!buf.blocks[me]) buf.blocks[me] = std::make_unique<ContactBlock>();
  const StepArrays arr = step_arrays(p, nl, buf);
  const bool fresh_list = buf.cleared_list != nl.generation();
  const ParticleRange range = particle_range(nl.offsets(), ctx.active, me, team);
  std::vector<std::uint32_t>& contacts = buf.contacts[me];
  if (!keep) {
    const std::size_t nc = list_contacts<true>(arr, nl, range, fresh_list, contacts);
    return law_over_contacts<E>(arr, prm, ctx.dt, contacts.data(), nc, *buf.blocks[me]);
  }
  KeptContacts& kc = buf.kept[me];
  const ContactSource src{arr.owner, arr.partner, arr.rad, arr.mass, arr.fixed};
  if (kept_before) {
    const std::size_t nc = list_contacts<false>(arr, nl, range, false, contacts);
    kc.edit(contacts.data(), nc, src, {arr.force, arr.torque});
  } else {
    // The pair arrays hold the state (settled): the contacts and their histories from there.
    const std::size_t nc = list_contacts<true>(arr, nl, range, fresh_list, contacts);
    kc.merged.clear();
    for (std::size_t c = 0; c < nc; ++c) kc.merged.push_back(src.contact(contacts[c], arr.shear[contacts[c]]));
    kc.lay_out(kc.merged, nl.offsets()[range.lo], nl.offsets()[range.hi]);
  }
  law_over_kept<E>(arr, prm, ctx.dt, kc, *buf.blocks[me]);
  kc.generation = nl.generation(), kc.lo = range.lo, kc.hi = range.hi, kc.evaluation = buf.evaluations;
}

// Whether each of the team's kept lists is the last evaluation's, on this list and owners.
bool kept_lists_hold(const PairForceBuffer& buf, const NeighborList& nl, std::size_t team) {
  for (std::size_t t = 0; t < team; ++t) {
    const KeptContacts& kc = buf.kept[t];
    const ParticleRange range = particle_range(nl.offsets(), nullptr, t, team);
    if (kc.evaluation + 1 != buf.evaluations || kc.generation != nl.generation() || kc.lo != range.lo || kc.hi != range.hi)
      return false;
  }
  return true;
}

template <class E>
void pair_kernel_frictional_step(Particles& p, NeighborList& nl, const ContactParams& prm,
                                 const StepContext& ctx, PairForceBuffer& buf) {
  const std::size_t m = ctx.active ? ctx.active->size() : p.size();
  const std::size_t team = worth_a_team(m) ? static_cast<std::size_t>(omp_get_max_threads()) : 1;
  buf.reserve_threads(team);
  // With grains asleep the owners change from step to step, and the pair arrays are the state
  // that frozen grains keep: no kept lists. Nor when the team may not be the one planned here
  // (OpenMP free to change it, or a step called inside a parallel region), whose lists would
  // not be the threads'.
  const bool keep = !ctx.active && !omp_get_dynamic() && !omp_in_parallel();
  // (Settled since, held 0, the kept lists still hold what the pair arrays now do; a team of
  // another size finds some list of another split or evaluation.)
  const bool kept_before = keep && kept_lists_hold(buf, nl, team);
  if (!kept_before) buf.settle(nl);
  parallel_team(m, [&](std::size_t me, std::size_t t) {
    frictional_step_part<E>(p, nl, prm, ctx, buf, me, t, keep, kept_before);
  });
  buf.cleared_list = nl.generation();
  buf.held = keep ? team : 0;
}

template <class E, bool Friction>
void pair_kernel(Particles& p, NeighborList& nl, const ContactParams& prm, const StepContext& ctx,
                 PairForceBuffer& buf) {
  buf.force.resize(nl.pairs());
  buf.torque.resize(nl.pairs());
  if constexpr (E::kRolling) buf.roll.resize(nl.pairs());
  ++buf.evaluations;  // the contacts of the evaluation before this one are now the last
  if constexpr (Friction && E::kBlockLoop) {
    if (ctx.update_history) return pair_kernel_frictional_step<E>(p, nl, prm, ctx, buf);
  }
  buf.settle(nl);
  pair_kernel_scalar<E, Friction>(p, nl, prm, ctx, buf);
}

// A grain wall's grains are fixed: what the moving grains put on them (their net force: the pair
// forces, summed by the pair kernel and the gather, kept when frozen) the wall exerts back.
void add_grain_wall_load(const Particles& p, const Wall& wall, const std::vector<std::uint32_t>& grains, WallLoad& load) {
  for (const std::uint32_t i : grains) {
    const Vec3 f = p.f[i] * -1.0;
    const Vec3 fn = wall.normal * dot(f, wall.normal);
    load.normal += fn;
    load.tangential += f - fn;
    load.contacts += norm2(f) > 0.0;
  }
}

// Wall loads are summed per fixed chunk of candidates and the chunks then in order, so the sums
// do not depend on the number of threads.
constexpr std::size_t kWallChunk = 512;

// The stepping wall contacts of a run of candidates, staged as the pair kernel stages its
// contacts and run through the same branch-free law (a wall is a partner of infinite mass at
// rest: R_eff = r_i). Each candidate's force on the wall goes to `kept`, the loads are summed
// from there.
struct WallBlock {
  static constexpr std::size_t kSize = 64;
  alignas(64) double dx[kSize], dy[kSize], dz[kSize], rsq[kSize], r[kSize];
  alignas(64) double vx[kSize], vy[kSize], vz[kSize], wx[kSize], wy[kSize], wz[kSize], m[kSize];
  alignas(64) double ux[kSize], uy[kSize], uz[kSize];
  alignas(64) double fx[kSize], fy[kSize], fz[kSize], tx[kSize], ty[kSize], tz[kSize];
  std::uint32_t slot[kSize];  // the lane's place in the wall's candidate list
  std::size_t lanes = 0;
};

template <class E>
void flush_wall_block(Particles& p, const Wall& wall, double dt, const std::vector<std::uint32_t>& list,
                      Vec3* hist_w, WallCandidates::Kept* kept, WallBlock& blk) {
  const std::size_t nb = blk.lanes;
  const ContactParams& prm = wall.params;
#pragma omp simd
  for (std::size_t m = 0; m < nb; ++m)
    E::advance_lane(prm, dt, blk.dx[m], blk.dy[m], blk.dz[m], blk.rsq[m], blk.r[m], blk.r[m], blk.vx[m], blk.vy[m],
                    blk.vz[m], blk.wx[m], blk.wy[m], blk.wz[m], blk.m[m], blk.ux[m], blk.uy[m], blk.uz[m], blk.fx[m],
                    blk.fy[m], blk.fz[m], blk.tx[m], blk.ty[m], blk.tz[m]);
  for (std::size_t m = 0; m < nb; ++m) {
    const std::uint32_t c = blk.slot[m], i = list[c];
    hist_w[i] = {blk.ux[m], blk.uy[m], blk.uz[m]};
    const Vec3 force{blk.fx[m], blk.fy[m], blk.fz[m]};
    p.f[i] += force;
    p.torque[i] -= Vec3{blk.tx[m], blk.ty[m], blk.tz[m]} * blk.r[m];
    const Vec3 fn = wall.normal * dot(force, wall.normal);
    kept[c] = {fn, force - fn, 1};
  }
  blk.lanes = 0;
}

// Candidates [from, to) of a wall, stepped with friction through the block law.
template <class E>
void wall_run_blocks(Particles& p, const Wall& wall, const std::vector<std::uint32_t>& list, std::size_t from,
                     std::size_t to, Vec3* hist_w, WallCandidates::Kept* kept, const StepContext& ctx) {
  static_assert(E::kHistoryWidth == 1, "the block loop stages one history vector per contact");
  WallBlock blk;
  for (std::size_t c = from; c < to; ++c) {
    const std::uint32_t i = list[c];
    if (ctx.frozen && ctx.frozen[i]) continue;  // its kept force still counts
    const double ri = p.radius[i];
    const double h = wall.gap(p.x[i]);
    if (!(h < ri && wall.covers(p.x[i]))) {
      hist_w[i] = {};
      kept[c] = {};
      continue;
    }
    const std::size_t m = blk.lanes++;
    blk.slot[m] = static_cast<std::uint32_t>(c);
    blk.dx[m] = wall.normal.x * h;
    blk.dy[m] = wall.normal.y * h;
    blk.dz[m] = wall.normal.z * h;
    blk.rsq[m] = h * h;
    blk.r[m] = ri;
    blk.vx[m] = p.v[i].x;
    blk.vy[m] = p.v[i].y;
    blk.vz[m] = p.v[i].z;
    blk.wx[m] = p.omega[i].x * ri;
    blk.wy[m] = p.omega[i].y * ri;
    blk.wz[m] = p.omega[i].z * ri;
    blk.m[m] = p.mass[i];
    blk.ux[m] = hist_w[i].x;
    blk.uy[m] = hist_w[i].y;
    blk.uz[m] = hist_w[i].z;
    if (blk.lanes == WallBlock::kSize) flush_wall_block<E>(p, wall, ctx.dt, list, hist_w, kept, blk);
  }
  if (blk.lanes) flush_wall_block<E>(p, wall, ctx.dt, list, hist_w, kept, blk);
}

// Candidates [from, to) of a wall, one at a time (the set-up evaluation, no friction, evaluators
// without a block loop).
template <class E, bool Friction>
void wall_run_scalar(Particles& p, const Wall& wall, const std::vector<std::uint32_t>& list, std::size_t from,
                     std::size_t to, Vec3* hist_w, WallCandidates::Kept* kept, const StepContext& ctx) {
  constexpr std::size_t W = E::kHistoryWidth;
  for (std::size_t c = from; c < to; ++c) {
    const std::uint32_t i = list[c];
    if (ctx.frozen && ctx.frozen[i]) continue;
    const double ri = p.radius[i];
    Vec3* history = hist_w + W * i;
    const double h = wall.gap(p.x[i]);
    if (!(h < ri && wall.covers(p.x[i]))) {
      for (std::size_t s = 0; s < W; ++s) history[s] = {};
      kept[c] = {};
      continue;
    }
    ContactGeometry g{wall.normal * h, h * h, ri, ri};
    ContactKinematics kin{p.v[i], p.omega[i] * ri, p.mass[i]};
    if constexpr (E::kRolling) kin.wdiff = p.omega[i], kin.irot = rolling_inertia(p, i);
    ContactResult r = E::template evaluate<Friction>(wall.params, ctx.dt, ctx.update_history, g, kin, history);
    p.f[i] += r.force;
    p.torque[i] -= r.torque * ri;
    if constexpr (E::kRolling) p.torque[i] += r.roll;
    const Vec3 fn = wall.normal * dot(r.force, wall.normal);
    kept[c] = {fn, r.force - fn, 1};
  }
}

// The particle indices [lo, hi) that part `me` of `team` steps: the force stages' split
// (particle_range over ctx.split and ctx.active), widened to cover every index, frozen ones too.
std::pair<std::uint32_t, std::uint32_t> team_indices(std::size_t n, const StepContext& ctx, std::size_t me,
                                                     std::size_t team) {
  auto bound = [&](std::size_t t) -> std::size_t {
    if (t == 0) return 0;
    if (t >= team) return n;
    const ParticleRange part = particle_range(ctx.split, ctx.active, n, t, team);
    if (!ctx.active) return part.lo;
    return part.lo < ctx.active->size() ? part[part.lo] : n;  // a frozen grain goes with the run after it
  };
  return {static_cast<std::uint32_t>(bound(me)), static_cast<std::uint32_t>(bound(me + 1))};
}

// The summed loads of a wall's candidates [chunk c0, c1) from their kept forces.
void sum_wall_chunks(const WallCandidates::Kept* kept, std::size_t n, std::size_t c0, std::size_t c1, WallLoad* partial) {
  for (std::size_t c = c0; c < c1; ++c) {
    WallLoad& L = partial[c];
    L = {};
    for (std::size_t m = c * kWallChunk, e = std::min(n, (c + 1) * kWallChunk); m < e; ++m) {
      if (!kept[m].touching) continue;
      L.normal += kept[m].normal;
      L.tangential += kept[m].tangential;
      ++L.contacts;
    }
  }
}

// Walls on the team of the other stages, each thread over the candidates it steps (the lists are
// in index order), so that a grain's data stay on its core. Each grain adds its wall forces in
// wall order whatever the split (the same sums as a loop over grains and then walls). The loads
// are then summed from each candidate's kept force, per fixed chunk and chunks in order.
template <class E, bool Friction>
void wall_kernel(Particles& p, const std::vector<Wall>& walls, WallCandidates& cand, WallHistory& hist,
                 const StepContext& ctx, std::vector<WallLoad>& loads) {
  const std::size_t nw = walls.size(), n = p.size();
  cand.kept.resize(nw);
  std::vector<std::size_t>& first_chunk = cand.first_chunk;
  first_chunk.assign(nw + 1, 0);
  for (std::size_t w = 0; w < nw; ++w) {
    const std::size_t size = cand.of_wall[w].size();
    cand.kept[w].resize(size);  // sized here after a build that did not carry them: nothing is frozen then
    first_chunk[w + 1] = first_chunk[w] + (size + kWallChunk - 1) / kWallChunk;
  }
  cand.partial.resize(first_chunk[nw]);
  parallel_team(ctx.active ? ctx.active->size() : n, [&](std::size_t me, std::size_t team) {
    const std::pair<std::uint32_t, std::uint32_t> bounds = team_indices(n, ctx, me, team);
    const std::uint32_t lo = bounds.first, hi = bounds.second;  // named, not bound: clang 14 captures no bindings
    // This part's run of a wall's candidates.
    auto own_run = [&](const std::vector<std::uint32_t>& list) {
      return std::pair{static_cast<std::size_t>(std::lower_bound(list.begin(), list.end(), lo) - list.begin()),
                       static_cast<std::size_t>(std::lower_bound(list.begin(), list.end(), hi) - list.begin())};
    };
    for (std::size_t w = 0; w < nw; ++w) {
      const std::vector<std::uint32_t>& list = cand.of_wall[w];
      const auto [from, to] = own_run(list);
      Vec3* hist_w = hist.shear[w].data();
      WallCandidates::Kept* kept = cand.kept[w].data();
      if constexpr (Friction && E::kBlockLoop) {
        if (ctx.update_history) {
          wall_run_blocks<E>(p, walls[w], list, from, to, hist_w, kept, ctx);
          continue;
        }
      }
      wall_run_scalar<E, Friction>(p, walls[w], list, from, to, hist_w, kept, ctx);
    }
#pragma omp barrier
    // The chunks that begin among this part's candidates.
    for (std::size_t w = 0; w < nw; ++w) {
      const std::vector<std::uint32_t>& list = cand.of_wall[w];
      const auto [from, to] = own_run(list);
      sum_wall_chunks(cand.kept[w].data(), list.size(), (from + kWallChunk - 1) / kWallChunk,
                      (to + kWallChunk - 1) / kWallChunk, cand.partial.data() + first_chunk[w]);
    }
  });
  loads.assign(nw, WallLoad{});
  for (std::size_t w = 0; w < nw; ++w) {
    for (std::size_t c = first_chunk[w]; c < first_chunk[w + 1]; ++c) {
      loads[w].normal += cand.partial[c].normal;
      loads[w].tangential += cand.partial[c].tangential;
      loads[w].contacts += cand.partial[c].contacts;
    }
    if (w < cand.grains_of.size()) add_grain_wall_load(p, walls[w], cand.grains_of[w], loads[w]);
  }
  if (cand.recording) cand.record = cand.kept;
}

}  // namespace

void PairForceBuffer::reserve_threads(std::size_t threads) {
  if (contacts.size() < threads) contacts.resize(threads);
  if (kept.size() < threads) kept.resize(threads);
  if (blocks.size() < threads) blocks.resize(threads);  // each made by its thread, on first use
}

void PairForceBuffer::settle(NeighborList& nl) {
  if (held == 0) return;
  // Every pair not in a kept list is clear: the kept lists are all the contacts there are.
  std::fill(nl.history().begin(), nl.history().end(), Vec3{});
  std::fill(nl.touching().begin(), nl.touching().end(), std::uint8_t{0});
  for (std::size_t t = 0; t < held; ++t) kept[t].scatter(nl.history().data(), nl.touching().data());
  held = 0;
}

PairForceBuffer& PairForceBuffer::operator=(const PairForceBuffer& o) {
  force = o.force;
  torque = o.torque;
  roll = o.roll;
  contacts = o.contacts;
  cleared_list = o.cleared_list;
  kept = o.kept;
  held = o.held;
  evaluations = o.evaluations;
  blocks.resize(o.blocks.size());
  return *this;
}

void WallHistory::resize(std::size_t walls, std::size_t particles) {
  shear.resize(walls);
  for (auto& s : shear) s.resize(particles * width);
}

void WallHistory::permute(const std::vector<std::uint32_t>& order) {
  if (width == 1) {
    for (auto& s : shear) permute_array(s, order);
    return;
  }
  for (auto& s : shear) {
    std::vector<Vec3> out(order.size() * width);
    for (std::size_t k = 0; k < order.size(); ++k)
      for (std::size_t c = 0; c < width; ++c) out[k * width + c] = s[order[k] * width + c];
    s.swap(out);
  }
}

void WallCandidates::assign_grains(const Particles& p, const std::vector<Wall>& walls) {
  grains_of.assign(walls.size(), {});
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (!p.fixed[i]) continue;
    std::size_t nearest = walls.size();
    double gap = 2.0 * p.radius[i];  // a grain wall's grains lie within a diameter of its plane
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (!walls[w].carries_grains || !walls[w].covers(p.x[i])) continue;
      const double h = std::abs(walls[w].gap(p.x[i]));
      if (h < gap) gap = h, nearest = w;
    }
    if (nearest < walls.size()) grains_of[nearest].push_back(i);
  }
}

void WallCandidates::build(const Particles& p, const std::vector<Wall>& walls, double skin, bool carry_kept,
                           const std::vector<std::uint32_t>* moved) {
  assign_grains(p, walls);
  const bool looked_at_before = moved && of_wall.size() == walls.size();
  of_wall.resize(walls.size());
  next_list.resize(walls.size());
  next_kept.resize(walls.size());
  carry_kept = carry_kept && kept.size() == walls.size();
  // Each wall's list on its own: walls over the team.
  parallel_for(walls.size(), p.size(), [&](std::size_t w) {
    const Wall& wall = walls[w];
    const std::vector<std::uint32_t>& list = of_wall[w];
    std::vector<std::uint32_t>& out = next_list[w];
    out.clear();
    auto reaches = [&](std::uint32_t i) { return !p.fixed[i] && wall.reaches(p.x[i], p.radius[i], skin); };
    if (looked_at_before) {
      // Only the moved are looked at: a grain that has not moved reaches the wall or not as
      // before. The list and the moved are both in index order: a merge.
      const std::vector<std::uint32_t>& m = *moved;
      std::size_t o = 0;
      for (std::size_t a = 0; a < m.size(); ++a) {
        for (; o < list.size() && list[o] < m[a]; ++o) out.push_back(list[o]);
        if (o < list.size() && list[o] == m[a]) ++o;
        if (reaches(m[a])) out.push_back(m[a]);
      }
      out.insert(out.end(), list.begin() + static_cast<std::ptrdiff_t>(o), list.end());
    } else {
      for (std::uint32_t i = 0; i < p.size(); ++i)
        if (reaches(i)) out.push_back(i);
    }
    if (carry_kept && kept[w].size() == list.size()) {
      // Both lists are in index order: a merge.
      std::vector<Kept>& carried = next_kept[w];
      carried.assign(out.size(), Kept{});
      for (std::size_t c = 0, o = 0; c < out.size(); ++c) {
        while (o < list.size() && list[o] < out[c]) ++o;
        if (o < list.size() && list[o] == out[c]) carried[c] = kept[w][o];
      }
      kept[w].swap(carried);
    }
    of_wall[w].swap(out);
  });
}

bool any_wall_friction(const std::vector<Wall>& walls) {
  for (const Wall& w : walls)
    if (w.params.has_friction()) return true;
  return false;
}

bool any_wall_rolling(const std::vector<Wall>& walls) {
  for (const Wall& w : walls)
    if (w.params.has_rolling()) return true;
  return false;
}

// The instantiations: every evaluator of with_evaluator, with and without friction.
PairKernel select_pair_kernel(ContactModel model, const ContactParams& pair) {
  const bool friction = pair.has_friction();
  return with_evaluator(model, pair.has_rolling(), [&]<class E>() -> PairKernel {
    return friction ? pair_kernel<E, true> : pair_kernel<E, false>;
  });
}

WallKernel select_wall_kernel(ContactModel model, const std::vector<Wall>& walls) {
  const bool friction = any_wall_friction(walls);
  return with_evaluator(model, any_wall_rolling(walls), [&]<class E>() -> WallKernel {
    return friction ? wall_kernel<E, true> : wall_kernel<E, false>;
  });
}

namespace {

// With Rolling, each pair's rolling torque too: +roll on its owner, -roll on its partner.
template <bool Rolling>
void gather_pairs(Particles& p, const NeighborList& nl, const PairForceBuffer& buf, Vec3 g,
                  const std::vector<std::uint32_t>* active) {
  const std::size_t n = active ? active->size() : p.size();
  const auto& rpair = nl.rpair();
  parallel_team(n, [&](std::size_t me, std::size_t team) {
    const ParticleRange range = particle_range(nl.offsets(), active, me, team);
    // Raw pointers in locals: through the vectors, each store to a grain's force made the
    // compiler load the arrays' addresses again.
    const std::uint32_t* rp = rpair.data();
    const std::uint32_t* rstart = nl.roffsets().data();
    const Vec3* force = buf.force.data();
    const Vec3* torque = buf.torque.data();
    Vec3* pf = p.f.data();
    Vec3* pt = p.torque.data();
    const double* rad = p.radius.data();
    const double* mass = p.mass.data();
    const std::uint8_t* fixed = p.fixed.data();
    for (std::size_t a = range.lo; a < range.hi; ++a) {
      const std::size_t i = range[a];
      Vec3 f = pf[i], t = pt[i];  // the sums over i's own pairs, from the pair kernel
      for (std::uint32_t m = rstart[i], e = rstart[i + 1]; m < e; ++m) {
        const std::uint32_t k = rp[m];
        f -= force[k];
        t += torque[k];
      }
      pf[i] = fixed[i] ? f : f + g * mass[i];
      pt[i] = t * (-rad[i]);
      if constexpr (Rolling) {
        Vec3 roll{};
        for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) roll += buf.roll[k];
        for (std::uint32_t m = nl.rbegin(i); m < nl.rend(i); ++m) roll -= buf.roll[rp[m]];
        pt[i] += roll;
      }
    }
  });
}

}  // namespace

void gather_pair_forces(Particles& p, const NeighborList& nl, const PairForceBuffer& buf, Vec3 g,
                        const std::vector<std::uint32_t>* active) {
  if (buf.roll.size() == nl.pairs() && nl.pairs() > 0) return gather_pairs<true>(p, nl, buf, g, active);
  gather_pairs<false>(p, nl, buf, g, active);
}

}  // namespace hscell::dem
