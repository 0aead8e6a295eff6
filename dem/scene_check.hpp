#pragma once
// Everything that is wrong with a scene, caught before anything runs: each problem is an
// InputError naming the key and the reason. Warnings (legal but suspect) are returned.
#include <string>
#include <vector>

#include "dem/scene.hpp"

namespace hscell::dem {

// Largest overlap, as a fraction of the smaller diameter, that explicit particles may have with
// each other or with a wall. Resting contacts overlap by F / k_n: 5e-4 d for one grain's weight,
// up to 0.035 d at the walls of a settled 10 000-grain pile and 0.055 d in force chains of a
// settled 40 000-grain one (k_n = 2000; two of its 101 587 contacts above 0.05); more than 8% of
// a diameter (README) is no pile but a mistake: a grain at 9.9% was launched with kinetic energy
// 0.17.
inline constexpr double kMaxInitialOverlap = 0.08;

// Fills the defaults that depend on other keys (kt = 2/7 kn where unset).
void resolve_defaults(Scene& s);

// Throws InputError on the first problem; returns warnings (e.g. dt above t_c / 10).
std::vector<std::string> validate_scene(const Scene& s);
// The checks on particles (sizes, masses, inside every plane, overlaps), for the scene's explicit
// particles and for those read from particles.from. `source` names them in messages.
void validate_particles(const Scene& s, const std::vector<ParticleSpec>& particles, const std::string& source);

// The stability limit of velocity Verlet for the stiffest contact of the scene with its damping:
// (2 / omega_0)(sqrt(1 + zeta^2) - zeta), which is the undamped 2 / omega_0 of docs/physics.md when undamped. A dt
// at or above it is an error.
double stability_limit_dt(const Scene& s);
// The same bound for a grain in the densest corner of a packing (12 grains, 3 walls; Gershgorin):
// a warning above it, since a pile's stiffest modes are faster than one contact's.
double packing_limit_dt(const Scene& s);
// The shortest contact time of the scene (docs/physics.md: pi / omega).
double shortest_contact_time(const Scene& s);

// Gear-3's predictor-corrector (one correction, hscell's coefficients) on a dashpot alone,
// x'' = -c x' or w' = -c w, is stable for c dt below this (Verlet as LAMMPS runs it: 2). A test
// measures it on the integrator itself (tests/dem/test_integrator_stability.cpp).
constexpr double kGearDashpotLimit = 0.546;
// The time step above which Gear-3 lets a pile chatter instead of coming to rest: the fastest
// damped motion of a grain is its contacts' sliding (and spinning) against their tangential
// dashpot, c = gamma_t m_eff (1/m_i + 1/m_j + R_i^2/I_i + R_j^2/I_j) per contact, 175 for
// Table 1, and a grain of a pile at rest has about 6 contacts: kGearDashpotLimit / (6 c).
double gear_dashpot_limit_dt(const Scene& s);

}  // namespace hscell::dem
