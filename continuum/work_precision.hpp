#pragma once
// Work against precision on the Hele-Shaw slab, whose closed form is known: shared by the test
// that asserts error follows tolerance and by the benchmark that prints the table.
#include <vector>

#include "continuum/janssen_law.hpp"
#include "continuum/ode_solver.hpp"

namespace hscell::continuum {

struct WorkPrecisionRow {
  Method method = Method::bdf;
  double rtol = 0;
  double max_relative_error = 0;  // over the output depths, against janssen_sigma
  SolverStats stats;
  double seconds = 0;             // best of `repeats` wall-clock runs
};

// The study's base slab (w = 6, kappa = 0.51, mu_w = 0.5, packing 0.6) down to 10 decay
// lengths with 101 output depths; atol = 1e-3 rtol rho g l.
JanssenLaw work_precision_law();
WorkPrecisionRow measure_work_precision(Method method, double rtol, int repeats = 1);

}  // namespace hscell::continuum
