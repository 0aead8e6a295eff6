#pragma once
// The contact law of LAMMPS gran/hooke/history, gran/hertz/history and fix wall/gran, written
// term by term in LAMMPS's own order of operations so that trajectories agree to rounding, on
// scalars so that one source serves a single contact and the vectorised block loop of the
// stepping kernel. The normal model (hooke.hpp, hertz.hpp) says how the overlap scales the
// springs and dashpots; the Coulomb rescale is a policy:
//   LammpsRescale  LAMMPS's branches, with its "shrmag != 0" test; advances the history or,
//                  in the set-up evaluation (update->setupflag), only rescales it
//   BlendRescale   a step, without branches: the rescale is a blend, so a loop over contacts
//                  vectorises. The "shrmag != 0" test is dropped: after the history has been
//                  advanced by v_s dt, |u| = 0 means v_s = 0 for any contact that has been
//                  touching since (or was fresh), so F_t = 0, which never exceeds the limit.
// Both give the same bits (test ContactLaw.BranchFreeStepLawIsBitForBitTheLammpsLaw).
#include <cmath>
#include <vector>

#include "dem/contact/contact.hpp"
#include "dem/contact/params.hpp"

namespace hscell::dem {

struct LammpsRescale {
  static constexpr bool kTestsZeroHistory = true;
  bool advance;
  static void apply(double fsmag, double fn, double shrmag, double mg, double kt, double vtrx, double vtry,
                    double vtrz, double& sx, double& sy, double& sz, double& fsx, double& fsy, double& fsz) {
    if (fsmag > fn) {
      if (shrmag != 0.0) {
        const double s = fn / fsmag;
        sx = s * (sx + mg * vtrx / kt) - mg * vtrx / kt;
        sy = s * (sy + mg * vtry / kt) - mg * vtry / kt;
        sz = s * (sz + mg * vtrz / kt) - mg * vtrz / kt;
        fsx *= s;
        fsy *= s;
        fsz *= s;
      } else {
        fsx = fsy = fsz = 0.0;
      }
    }
  }
};

struct BlendRescale {
  static constexpr bool kTestsZeroHistory = false;
  static constexpr bool advance = true;
  static void apply(double fsmag, double fn, double, double mg, double kt, double vtrx, double vtry, double vtrz,
                    double& sx, double& sy, double& sz, double& fsx, double& fsy, double& fsz) {
    const bool slip = fsmag > fn;
    const double scale = slip ? fn / fsmag : 1.0;
    sx = slip ? scale * (sx + mg * vtrx / kt) - mg * vtrx / kt : sx;
    sy = slip ? scale * (sy + mg * vtry / kt) - mg * vtry / kt : sy;
    sz = slip ? scale * (sz + mg * vtrz / kt) - mg * vtrz / kt : sz;
    fsx *= scale;
    fsy *= scale;
    fsz *= scale;
  }
};

// One contact: del = (dx, dy, dz), history u = (ux, uy, uz) updated in place, force f on i and
// n x F_t in t (see ContactResult). Without Friction the history is not touched and t is zero.
template <class Normal, bool Friction, class Rescale>
inline void lammps_history_law(const ContactParams& p, double dt, Rescale rescale, double dx, double dy, double dz,
                               double rsq, double radsum, double reff, double vrx, double vry, double vrz, double wsx,
                               double wsy, double wsz, double meff, double& ux, double& uy, double& uz, double& fx,
                               double& fy, double& fz, double& tx, double& ty, double& tz, NormalState& normal) {
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / rsq;
  const double vnnr = vrx * dx + vry * dy + vrz * dz;
  const double damp = meff * p.gamma_n * vnnr * rsqinv;
  double ccel = p.kn * (radsum - r) * rinv - damp;
  double polyhertz = 1.0;
  if constexpr (Normal::kScaled) {
    polyhertz = Normal::factor(radsum - r, reff);
    ccel *= polyhertz;
  }
  normal.factor = polyhertz;
  if constexpr (!Friction) {
    fx = dx * ccel;
    fy = dy * ccel;
    fz = dz * ccel;
    tx = ty = tz = 0.0;
    normal.force = std::fabs(ccel * r);
  } else {
    const double vtx = vrx - dx * vnnr * rsqinv, vty = vry - dy * vnnr * rsqinv, vtz = vrz - dz * vnnr * rsqinv;
    const double wrx = wsx * rinv, wry = wsy * rinv, wrz = wsz * rinv;
    const double vtrx = vtx - (dz * wry - dy * wrz);
    const double vtry = vty - (dx * wrz - dz * wrx);
    const double vtrz = vtz - (dy * wrx - dx * wry);
    double sx = ux, sy = uy, sz = uz;
    if (rescale.advance) {
      sx += vtrx * dt;
      sy += vtry * dt;
      sz += vtrz * dt;
    }
    double shrmag = 0.0;
    if constexpr (Rescale::kTestsZeroHistory) shrmag = std::sqrt(sx * sx + sy * sy + sz * sz);
    // Rotate the history into the current tangent plane.
    const double rsht = (sx * dx + sy * dy + sz * dz) * rsqinv;
    if (rescale.advance) {
      sx -= rsht * dx;
      sy -= rsht * dy;
      sz -= rsht * dz;
    }
    const double mg = meff * p.gamma_t;
    double fsx = -polyhertz * (p.kt * sx + mg * vtrx);
    double fsy = -polyhertz * (p.kt * sy + mg * vtry);
    double fsz = -polyhertz * (p.kt * sz + mg * vtrz);
    const double fsmag = std::sqrt(fsx * fsx + fsy * fsy + fsz * fsz);
    normal.force = std::fabs(ccel * r);
    const double fn = p.mu * normal.force;
    Rescale::apply(fsmag, fn, shrmag, mg, p.kt, vtrx, vtry, vtrz, sx, sy, sz, fsx, fsy, fsz);
    ux = sx;
    uy = sy;
    uz = sz;
    fx = dx * ccel + fsx;
    fy = dy * ccel + fsy;
    fz = dz * ccel + fsz;
    tx = rinv * (dy * fsz - dz * fsy);
    ty = rinv * (dz * fsx - dx * fsz);
    tz = rinv * (dx * fsy - dy * fsx);
  }
}

// The evaluator of a LAMMPS granular law with tangential history, on a normal model N that
// provides: kScaled, factor(delta, reff) (the sqrt(delta R_eff) of Hertz), normal_energy(kn,
// delta, reff), stiffness(kn, delta, reff) (dF_n/d delta at delta), kLammpsStyle.
template <class N>
struct LammpsEvaluator {
  using Normal = N;
  static constexpr std::size_t kHistoryWidth = 1;  // the tangential spring's displacement u
  static constexpr bool kRolling = false;
  static constexpr bool kBlockLoop = true;
  static constexpr const char* kLammpsStyle = N::kLammpsStyle;

  // `advance` is false in the set-up evaluation before the first step, as in LAMMPS, where the
  // history is not advanced but the Coulomb rescale still applies.
  template <bool Friction>
  static ContactResult evaluate(const ContactParams& p, double dt, bool advance, const ContactGeometry& g,
                                const ContactKinematics& k, Vec3* history, NormalState& normal) {
    ContactResult out;
    Vec3& u = history[0];
    lammps_history_law<N, Friction>(p, dt, LammpsRescale{advance}, g.del.x, g.del.y, g.del.z, g.rsq, g.radsum,
                                    g.reff, k.vr.x, k.vr.y, k.vr.z, k.wsum.x, k.wsum.y, k.wsum.z, k.meff, u.x, u.y,
                                    u.z, out.force.x, out.force.y, out.force.z, out.torque.x, out.torque.y,
                                    out.torque.z, normal);
    return out;
  }
  template <bool Friction>
  static ContactResult evaluate(const ContactParams& p, double dt, bool advance, const ContactGeometry& g,
                                const ContactKinematics& k, Vec3* history) {
    NormalState normal;
    return evaluate<Friction>(p, dt, advance, g, k, history, normal);
  }

  // A stepping contact with friction, one lane of the block loop.
  static void advance_lane(const ContactParams& p, double dt, double dx, double dy, double dz, double rsq,
                           double radsum, double reff, double vrx, double vry, double vrz, double wsx, double wsy,
                           double wsz, double meff, double& ux, double& uy, double& uz, double& fx, double& fy,
                           double& fz, double& tx, double& ty, double& tz) {
    NormalState normal;
    lammps_history_law<N, true>(p, dt, BlendRescale{}, dx, dy, dz, rsq, radsum, reff, vrx, vry, vrz, wsx, wsy, wsz,
                                meff, ux, uy, uz, fx, fy, fz, tx, ty, tz, normal);
  }

  static double normal_energy(const ContactParams& p, double delta, double reff) {
    return N::normal_energy(p.kn, delta, reff);
  }
  // The tangential spring, 1/2 k_t u^2 (scaled as the law scales it).
  static double history_energy(const ContactParams& p, double delta, double reff, const Vec3* history) {
    return 0.5 * p.kt * N::factor(delta, reff) * norm2(history[0]);
  }
  // The most the tangential spring holds at this overlap: at the Coulomb limit.
  static double history_energy_bound(const ContactParams& p, double delta, double reff) {
    const double kt = p.kt * N::factor(delta, reff);
    const double fn = p.kn * N::factor(delta, reff) * delta;
    return kt > 0.0 ? 0.5 * (p.mu * fn) * (p.mu * fn) / kt : 0.0;
  }

  // The normal mode: stiffness and dashpot at the scale's overlap (LAMMPS's dashpot is
  // m_eff gamma_n v, so c = gamma_n, times Hertz's factor).
  static std::vector<ContactMode> modes(const ContactParams& p, const ModeScale& s) {
    return {{std::sqrt(N::stiffness(p.kn, s.delta, s.reff) / s.meff), p.gamma_n * N::factor(s.delta, s.reff)}};
  }
};

}  // namespace hscell::dem
