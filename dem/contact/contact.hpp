#pragma once
// What an evaluator (hooke.hpp, hertz.hpp, rolling_epsd.hpp) is given for one contact and
// what it returns. Grain-grain and grain-wall contacts are the same to it: a wall is a partner
// of infinite radius and mass that does not move.
//
// An evaluator E provides, as static members (no state, no virtual calls; the kernels in
// forces.cpp are templates on E, chosen once per run by with_evaluator in models.hpp):
//   kHistoryWidth          Vec3s of history per contact, every one oriented like del (it
//                          changes sign when the pair is taken the other way round)
//   kRolling               whether it needs ContactKinematics::wdiff and ::irot
//   kBlockLoop             whether advance_lane exists (the vectorised block loop)
//   evaluate<Friction>     force and torques of one contact, LAMMPS's order of operations
//   advance_lane           the same law for a stepping block loop (scalars, branch free)
//   normal_energy          energy in the normal spring at an overlap
//   history_energy         energy in the springs that hold history (tangential, rolling)
//   history_energy_bound   the most those can hold at an overlap (at the Coulomb limits)
//   modes                  the stiff modes the time-step bound must resolve
//   kLammpsStyle           "hooke/history" or "hertz/history": pair_style gran/..., wall/gran
#include <cstddef>

#include "dem/vec3.hpp"

namespace hscell::dem {

struct ContactGeometry {
  Vec3 del;       // x_i - x_j (or x_i - wall contact point): points from j to i
  double rsq;     // |del|^2
  double radsum;  // R_i + R_j (R_i for a wall)
  double reff;    // R_i R_j / (R_i + R_j) (R_i for a wall)
};

struct ContactKinematics {
  Vec3 vr;     // v_i - v_j
  Vec3 wsum;   // R_i w_i + R_j w_j  (R_i w_i for a wall)
  double meff;
  // Read by rolling evaluators only (the kernels fill them only for those).
  Vec3 wdiff{};       // w_i - w_j (w_i for a wall)
  double irot = 0.0;  // moment of inertia of the relative rolling about the contact point
};

struct ContactResult {
  Vec3 force;   // on i; j gets -force
  Vec3 torque;  // n x F_t; i gets -R_i * torque, j gets -R_j * torque
  Vec3 roll{};  // a torque as it is: i gets +roll, j gets -roll (rolling resistance)
};

// What the normal law found, for laws added on top of it (the rolling torque's limit).
struct NormalState {
  double force = 0.0;   // |F_n|, dashpot included (as the Coulomb limit takes it)
  double factor = 1.0;  // Hertz's sqrt(delta R_eff) on the springs and dashpots, 1 for Hooke
};

// A mode of one contact as the integrator sees it: undamped angular frequency omega_0 and
// damping rate c (x'' + c x' + omega_0^2 x = 0).
struct ContactMode {
  double omega0, c;
};

// The masses and sizes a time-step bound is taken at.
struct ModeScale {
  double meff;   // effective mass (half the lightest grain for a pair, the grain for a wall)
  double reff;   // effective radius
  double delta;  // overlap the overlap-dependent laws are evaluated at
  double irot;   // rolling moment of inertia about the contact point
};

}  // namespace hscell::dem
