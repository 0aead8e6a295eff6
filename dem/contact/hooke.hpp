#pragma once
// Hooke: linear normal and tangential springs and dashpots (LAMMPS gran/hooke/history,
// fix wall/gran hooke/history), F_n = k_n delta - m_eff gamma_n v_n.
#include "dem/contact/lammps_law.hpp"

namespace hscell::dem {

struct HookeNormal {
  static constexpr bool kScaled = false;
  static constexpr const char* kLammpsStyle = "hooke/history";
  static double factor(double, double) { return 1.0; }
  static double normal_energy(double kn, double delta, double) { return 0.5 * kn * delta * delta; }
  static double stiffness(double kn, double, double) { return kn; }
};

using Hooke = LammpsEvaluator<HookeNormal>;

}  // namespace hscell::dem
