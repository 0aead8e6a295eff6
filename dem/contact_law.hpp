#pragma once
// The contact law of LAMMPS gran/hooke/history, gran/hertz/history and fix wall/gran, written
// term by term in LAMMPS's own order of operations so that trajectories agree to rounding.
// A pure function of one contact: grain-grain and grain-wall contacts both call it.
#include "dem/contact_params.hpp"
#include "dem/vec3.hpp"

namespace hscell::dem {

struct ContactGeometry {
  Vec3 del;       // x_i - x_j (or x_i - wall contact point): points from j to i
  double rsq;     // |del|^2
  double radsum;  // R_i + R_j (R_i for a wall)
  double reff;    // R_i R_j / (R_i + R_j) (R_i for a wall): Hertz only
};

struct ContactKinematics {
  Vec3 vr;     // v_i - v_j
  Vec3 wsum;   // R_i w_i + R_j w_j  (R_i w_i for a wall)
  double meff;
};

struct ContactResult {
  Vec3 force;   // on i; j gets -force
  Vec3 torque;  // n x F_t; i gets -R_i * torque, j gets -R_j * torque
};

// update_history is false in the set-up force evaluation before the first step, as in LAMMPS
// (update->setupflag), where the history is not advanced but the Coulomb rescale still applies.
template <bool Friction, bool Hertz>
inline ContactResult contact_law(const ContactParams& p, double dt, bool update_history,
                                 const ContactGeometry& g, const ContactKinematics& k, Vec3& shear) {
  const Vec3 del = g.del;
  const double r = std::sqrt(g.rsq);
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / g.rsq;

  const double vnnr = k.vr.x * del.x + k.vr.y * del.y + k.vr.z * del.z;
  const double damp = k.meff * p.gamma_n * vnnr * rsqinv;
  double ccel = p.kn * (g.radsum - r) * rinv - damp;
  double polyhertz = 1.0;
  if constexpr (Hertz) {
    polyhertz = std::sqrt((g.radsum - r) * g.reff);
    ccel *= polyhertz;
  }
  ContactResult out;
  if constexpr (!Friction) {
    out.force = {del.x * ccel, del.y * ccel, del.z * ccel};
    return out;
  } else {
    const Vec3 vn{del.x * vnnr * rsqinv, del.y * vnnr * rsqinv, del.z * vnnr * rsqinv};
    const Vec3 vt{k.vr.x - vn.x, k.vr.y - vn.y, k.vr.z - vn.z};
    const Vec3 wr{k.wsum.x * rinv, k.wsum.y * rinv, k.wsum.z * rinv};
    const Vec3 vtr{vt.x - (del.z * wr.y - del.y * wr.z), vt.y - (del.x * wr.z - del.z * wr.x),
                   vt.z - (del.y * wr.x - del.x * wr.y)};
    if (update_history) {
      shear.x += vtr.x * dt;
      shear.y += vtr.y * dt;
      shear.z += vtr.z * dt;
    }
    const double shrmag = std::sqrt(shear.x * shear.x + shear.y * shear.y + shear.z * shear.z);
    // Rotate the history into the current tangent plane.
    const double rsht = (shear.x * del.x + shear.y * del.y + shear.z * del.z) * rsqinv;
    if (update_history) {
      shear.x -= rsht * del.x;
      shear.y -= rsht * del.y;
      shear.z -= rsht * del.z;
    }
    const double mg = k.meff * p.gamma_t;
    Vec3 fs{-polyhertz * (p.kt * shear.x + mg * vtr.x), -polyhertz * (p.kt * shear.y + mg * vtr.y),
            -polyhertz * (p.kt * shear.z + mg * vtr.z)};
    const double fsmag = std::sqrt(fs.x * fs.x + fs.y * fs.y + fs.z * fs.z);
    const double fn = p.mu * std::fabs(ccel * r);
    if (fsmag > fn) {
      if (shrmag != 0.0) {
        const double s = fn / fsmag;
        shear.x = s * (shear.x + mg * vtr.x / p.kt) - mg * vtr.x / p.kt;
        shear.y = s * (shear.y + mg * vtr.y / p.kt) - mg * vtr.y / p.kt;
        shear.z = s * (shear.z + mg * vtr.z / p.kt) - mg * vtr.z / p.kt;
        fs.x *= s;
        fs.y *= s;
        fs.z *= s;
      } else {
        fs = {0.0, 0.0, 0.0};
      }
    }
    out.force = {del.x * ccel + fs.x, del.y * ccel + fs.y, del.z * ccel + fs.z};
    out.torque = {rinv * (del.y * fs.z - del.z * fs.y), rinv * (del.z * fs.x - del.x * fs.z),
                  rinv * (del.x * fs.y - del.y * fs.x)};
    return out;
  }
}

// The same law for a step that advances the history (update_history = true), written without
// branches so that a loop over contacts vectorises: the Coulomb rescale becomes a blend, and
// LAMMPS's "shrmag != 0" test is dropped because, after the history has been advanced by
// v_s dt, |u| = 0 implies v_s = 0 and hence F_t = 0, which never exceeds the limit. The
// results are bit for bit those of contact_law<true, Hertz>(..., true, ...) (a test checks it).
template <bool Hertz>
inline void contact_law_advance(const ContactParams& p, double dt, double dx, double dy, double dz, double rsq,
                                double radsum, double reff, double vrx, double vry, double vrz, double wsx,
                                double wsy, double wsz, double meff, double& ux, double& uy, double& uz,
                                double& fx, double& fy, double& fz, double& tx, double& ty, double& tz) {
  const double r = std::sqrt(rsq);
  const double rinv = 1.0 / r;
  const double rsqinv = 1.0 / rsq;
  const double vnnr = vrx * dx + vry * dy + vrz * dz;
  const double damp = meff * p.gamma_n * vnnr * rsqinv;
  double ccel = p.kn * (radsum - r) * rinv - damp;
  double polyhertz = 1.0;
  if constexpr (Hertz) {
    polyhertz = std::sqrt((radsum - r) * reff);
    ccel *= polyhertz;
  }
  const double vtx = vrx - dx * vnnr * rsqinv, vty = vry - dy * vnnr * rsqinv, vtz = vrz - dz * vnnr * rsqinv;
  const double wrx = wsx * rinv, wry = wsy * rinv, wrz = wsz * rinv;
  const double vtrx = vtx - (dz * wry - dy * wrz);
  const double vtry = vty - (dx * wrz - dz * wrx);
  const double vtrz = vtz - (dy * wrx - dx * wry);
  double sx = ux + vtrx * dt, sy = uy + vtry * dt, sz = uz + vtrz * dt;
  const double rsht = (sx * dx + sy * dy + sz * dz) * rsqinv;
  sx -= rsht * dx;
  sy -= rsht * dy;
  sz -= rsht * dz;
  const double mg = meff * p.gamma_t;
  double fsx = -polyhertz * (p.kt * sx + mg * vtrx);
  double fsy = -polyhertz * (p.kt * sy + mg * vtry);
  double fsz = -polyhertz * (p.kt * sz + mg * vtrz);
  const double fsmag = std::sqrt(fsx * fsx + fsy * fsy + fsz * fsz);
  const double fn = p.mu * std::fabs(ccel * r);
  const bool slip = fsmag > fn;
  const double scale = slip ? fn / fsmag : 1.0;
  ux = slip ? scale * (sx + mg * vtrx / p.kt) - mg * vtrx / p.kt : sx;
  uy = slip ? scale * (sy + mg * vtry / p.kt) - mg * vtry / p.kt : sy;
  uz = slip ? scale * (sz + mg * vtrz / p.kt) - mg * vtrz / p.kt : sz;
  fsx *= scale;
  fsy *= scale;
  fsz *= scale;
  fx = dx * ccel + fsx;
  fy = dy * ccel + fsy;
  fz = dz * ccel + fsz;
  tx = rinv * (dy * fsz - dz * fsy);
  ty = rinv * (dz * fsx - dx * fsz);
  tz = rinv * (dx * fsy - dy * fsx);
}

}  // namespace hscell::dem
