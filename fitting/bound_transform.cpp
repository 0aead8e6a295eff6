#include "fitting/bound_transform.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hscell::fitting {
namespace {

// e^u stays finite and non-zero, so a wild trial step gives a finite (if bad) model.
constexpr double kMaxExponent = 700.0;
double clamped_exp(double u) { return std::exp(std::clamp(u, -kMaxExponent, kMaxExponent)); }

enum class Kind { None, Lower, ClosedLower, Upper, Both };
Kind kind(const Bound& b) {
  bool lo = std::isfinite(b.lower), hi = std::isfinite(b.upper);
  if (lo && hi) return Kind::Both;
  if (lo) return b.closed_lower ? Kind::ClosedLower : Kind::Lower;
  if (hi) return Kind::Upper;
  return Kind::None;
}

}  // namespace

double to_internal(const Bound& b, double p) {
  if (!b.contains(p)) throw std::invalid_argument("to_internal: value outside its bounds");
  switch (kind(b)) {
    case Kind::None: return p;
    case Kind::Lower: return std::log(p - b.lower);
    case Kind::ClosedLower: return std::sqrt(p - b.lower);
    case Kind::Upper: return std::log(b.upper - p);
    case Kind::Both: {
      double s = (p - b.lower) / (b.upper - b.lower);
      return std::log(s / (1.0 - s));
    }
  }
  return p;
}

double to_external(const Bound& b, double u) {
  switch (kind(b)) {
    case Kind::None: return u;
    case Kind::Lower: return b.lower + clamped_exp(u);
    case Kind::ClosedLower: return b.lower + u * u;
    case Kind::Upper: return b.upper - clamped_exp(u);
    case Kind::Both: return b.lower + (b.upper - b.lower) / (1.0 + clamped_exp(-u));
  }
  return u;
}

double external_derivative(const Bound& b, double u) {
  switch (kind(b)) {
    case Kind::None: return 1.0;
    case Kind::Lower: return std::abs(u) < kMaxExponent ? clamped_exp(u) : 0.0;
    case Kind::ClosedLower: return 2.0 * u;
    case Kind::Upper: return std::abs(u) < kMaxExponent ? -clamped_exp(u) : 0.0;
    case Kind::Both: {
      double e = clamped_exp(-u);
      return (b.upper - b.lower) * e / ((1.0 + e) * (1.0 + e));
    }
  }
  return 1.0;
}

}  // namespace hscell::fitting
