#pragma once
// Models 1, 2, 3 and 5: sigma_zz(z) down one column, integrated with CVODE.
#include <span>
#include <vector>

#include "continuum/janssen_law.hpp"
#include "continuum/ode_solver.hpp"

namespace hscell::continuum {

struct DepthProfile {
  std::vector<double> z;         // depth below the free surface
  std::vector<double> sigma_zz;  // vertical stress there
  SolverStats stats;             // summed over the integration segments
};

// `points` depths evenly from 0 to `depth` inclusive (points >= 2).
std::vector<double> depth_grid(double depth, int points);

// Dense output of the law at increasing depths z >= 0. The hydrostatic layer's edge z0 is a
// kink of sigma_zz, so the integration stops there and restarts instead of stepping across it.
DepthProfile solve_depth_profile(const JanssenLaw& law, std::span<const double> z,
                                 const SolverOptions& options);

}  // namespace hscell::continuum
