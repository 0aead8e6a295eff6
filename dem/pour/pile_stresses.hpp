#pragma once
// Global wall stresses of the study (docs/measurements.md): sigma_b = F_b/(L w), sigma_s = F_s/(H w),
// sigma_v = 2 F_v/(L H) (the side-wall area of a triangular pile is L H / 2), kappa = sigma_v/sigma_b.

namespace hscell::dem {

struct WallForces {
  double F_b = 0;              // normal force of the bottom plate on the grains (+z)
  double F_v_front = 0;        // normal force of the front wall (magnitude)
  double F_v_rear = 0;         // normal force of the rear wall (magnitude)
  double F_s = 0;              // normal force of the spacer (magnitude)
  double wall_friction_z = 0;  // vertical friction of front, rear and spacer on the grains
  double F_v() const { return 0.5 * (F_v_front + F_v_rear); }
};

struct PileStresses {
  double sigma_b = 0, sigma_v = 0, sigma_s = 0, kappa = 0;
};

PileStresses pile_stresses(const WallForces& f, double L, double H, double w);

}  // namespace hscell::dem
