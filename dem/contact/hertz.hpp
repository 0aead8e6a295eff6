#pragma once
// Hertz: the Hooke springs and dashpots each scaled by sqrt(delta R_eff) (LAMMPS
// gran/hertz/history, fix wall/gran hertz/history), F_n = k_n sqrt(R_eff) delta^(3/2) - ...
#include <cmath>

#include "dem/contact/lammps_law.hpp"

namespace hscell::dem {

struct HertzNormal {
  static constexpr bool kScaled = true;
  static constexpr const char* kLammpsStyle = "hertz/history";
  static double factor(double delta, double reff) { return std::sqrt(delta * reff); }
  // The work of k_n sqrt(R_eff) delta^(3/2): (2/5) k_n sqrt(R_eff) delta^(5/2).
  static double normal_energy(double kn, double delta, double reff) {
    return 0.4 * kn * std::sqrt(reff) * delta * delta * std::sqrt(delta);
  }
  static double stiffness(double kn, double delta, double reff) { return kn * (1.5 * std::sqrt(delta * reff)); }
};

using Hertz = LammpsEvaluator<HertzNormal>;

}  // namespace hscell::dem
