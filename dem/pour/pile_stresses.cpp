#include "dem/pour/pile_stresses.hpp"

#include <cmath>

namespace hscell::dem {

PileStresses pile_stresses(const WallForces& f, double L, double H, double w) {
  PileStresses s;
  const double nan = std::nan("");
  s.sigma_b = L > 0 ? f.F_b / (L * w) : nan;
  s.sigma_s = H > 0 ? f.F_s / (H * w) : nan;
  s.sigma_v = L > 0 && H > 0 ? 2.0 * f.F_v() / (L * H) : nan;
  s.kappa = s.sigma_b != 0 ? s.sigma_v / s.sigma_b : nan;
  return s;
}

}  // namespace hscell::dem
