#pragma once
// Rolling resistance added to a sliding-friction evaluator: the elastic-plastic spring-dashpot
// model (EPSD, "type C" of Ai, Chen, Rotter & Ooi, Powder Technology 206 (2011) 269; LIGGGHTS
// rolling_friction epsd/epsd2, MercuryDPM). Per contact, with n the unit normal (from j to i),
// R_r the effective radius and w_r the rolling part of the relative angular velocity,
//   w_r = (w_i - w_j) - ((w_i - w_j).n) n        (twisting about n is not resisted)
//   M_k <- M_k - k_r w_r dt, kept in the tangent plane, |M_k| <= mu_r R_r |F_n|
//   M_d = -C_r w_r while the spring is below that limit, 0 once it is fully mobilised
//   k_r = k k_t R_r^2,  C_r = eta 2 sqrt(I_r k_r),  1/I_r = 1/(I_i + m_i R_i^2) + 1/(I_j + m_j R_j^2)
// i gets the torque M_k + M_d and j its opposite. On a plane, a rolling sphere decelerates at
// (5/7) mu_r g, and a sphere at rest stays at rest on a slope up to tan(alpha) = mu_r.
// The history is M_k itself, one Vec3 after the base law's history.
#include <cmath>
#include <vector>

#include "dem/contact/contact.hpp"
#include "dem/contact/params.hpp"

namespace hscell::dem {

template <class Base>
struct EpsdRolling {
  static constexpr std::size_t kHistoryWidth = Base::kHistoryWidth + 1;
  static constexpr std::size_t kRollSlot = Base::kHistoryWidth;
  static constexpr bool kRolling = true;
  // Rolling contacts take the scalar path (the block loop stages only the base law's inputs).
  static constexpr bool kBlockLoop = false;
  static constexpr const char* kLammpsStyle = Base::kLammpsStyle;

  static double rolling_stiffness(const ContactParams& p, double factor, double reff) {
    return p.roll.k * p.kt * factor * reff * reff;
  }

  template <bool Friction>
  static ContactResult evaluate(const ContactParams& p, double dt, bool advance, const ContactGeometry& g,
                                const ContactKinematics& k, Vec3* history) {
    NormalState normal;
    ContactResult out = Base::template evaluate<Friction>(p, dt, advance, g, k, history, normal);
    out.roll = rolling_torque(p, dt, advance, g, k, normal, history[kRollSlot]);
    return out;
  }

  static Vec3 rolling_torque(const ContactParams& p, double dt, bool advance, const ContactGeometry& g,
                             const ContactKinematics& k, const NormalState& normal, Vec3& spring) {
    const Vec3 n = g.del * (1.0 / std::sqrt(g.rsq));
    const Vec3 w = k.wdiff - n * dot(k.wdiff, n);
    const double kr = rolling_stiffness(p, normal.factor, g.reff);
    Vec3 m = spring;
    if (advance) {
      m -= w * (kr * dt);
      m -= n * dot(m, n);
    }
    const double limit = p.roll.mu * g.reff * normal.force;
    const double mag = norm(m);
    const bool mobilised = mag > limit;
    if (mobilised) m = m * (limit / mag);
    spring = m;
    if (mobilised) return m;
    return m - w * (p.roll.eta * 2.0 * std::sqrt(k.irot * kr));
  }

  static double normal_energy(const ContactParams& p, double delta, double reff) {
    return Base::normal_energy(p, delta, reff);
  }
  // The base law's springs and the rolling spring, |M_k|^2 / (2 k_r).
  static double history_energy(const ContactParams& p, double delta, double reff, const Vec3* history) {
    double e = Base::history_energy(p, delta, reff, history);
    const double kr = rolling_stiffness(p, Base::Normal::factor(delta, reff), reff);
    if (kr > 0.0) e += 0.5 * norm2(history[kRollSlot]) / kr;
    return e;
  }
  static double history_energy_bound(const ContactParams& p, double delta, double reff) {
    double e = Base::history_energy_bound(p, delta, reff);
    const double factor = Base::Normal::factor(delta, reff);
    const double kr = rolling_stiffness(p, factor, reff);
    const double m = p.roll.mu * reff * p.kn * factor * delta;
    if (kr > 0.0) e += 0.5 * m * m / kr;
    return e;
  }

  // The base law's modes and the rocking of the rolling spring, omega_0 = sqrt(k_r / I_r),
  // damped at c = C_r / I_r = 2 eta omega_0.
  static std::vector<ContactMode> modes(const ContactParams& p, const ModeScale& s) {
    std::vector<ContactMode> out = Base::modes(p, s);
    const double omega0 = std::sqrt(rolling_stiffness(p, Base::Normal::factor(s.delta, s.reff), s.reff) / s.irot);
    out.push_back({omega0, 2.0 * p.roll.eta * omega0});
    return out;
  }
};

}  // namespace hscell::dem
