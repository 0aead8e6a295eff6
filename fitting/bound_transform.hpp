#pragma once
// GSL's trust region is unconstrained, so a bounded parameter p is solved for through an
// unbounded u with p = P(u): a + e^u for an open lower bound, a + u^2 for a closed one,
// b - e^u for an upper bound, a logistic between two bounds. Errors are never taken in u: the
// covariance is computed from the Jacobian in p at the solution.
#include "fitting/model.hpp"

namespace hscell::fitting {

double to_internal(const Bound& b, double p);   // u for p (p must lie inside b)
double to_external(const Bound& b, double u);   // p for u
double external_derivative(const Bound& b, double u);  // dp/du

}  // namespace hscell::fitting
