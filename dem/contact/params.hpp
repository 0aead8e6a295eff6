#pragma once
// Parameters of one kind of contact (grain-grain or grain-wall): LAMMPS pair gran/*/history and
// fix wall/gran's Kn Kt gamma_n gamma_t mu, and the rolling resistance of rolling_epsd.hpp.
namespace hscell::dem {

// Elastic-plastic spring-dashpot rolling resistance (rolling_epsd.hpp). mu = 0: none, and
// the evaluators without rolling run (today's engine, bit for bit).
struct RollingParams {
  double mu = 0.0;   // rolling friction coefficient: the torque is at most mu R_r |F_n|
  double k = 1.0;    // rolling stiffness k_r = k k_t R_r^2 (1: LIGGGHTS epsd2's k_t R_r^2)
  double eta = 0.0;  // rolling viscous damping ratio: C_r = eta 2 sqrt(I_r k_r)
};

struct ContactParams {
  double kn = 2000.0;
  double kt = 2000.0 * 2.0 / 7.0;
  double gamma_n = 50.0;
  double gamma_t = 50.0;
  double mu = 0.5;
  RollingParams roll;

  // Tangential forces can be non-zero only with friction and a tangential spring or dashpot.
  bool has_friction() const { return mu > 0.0 && (kt > 0.0 || gamma_t > 0.0); }
  bool has_rolling() const { return roll.mu > 0.0; }
};

}  // namespace hscell::dem
