#include "continuum/janssen_law.hpp"

#include <cmath>

#include "common/csv_table.hpp"
#include "common/input_error.hpp"
#include "continuum/parameters.hpp"

namespace hscell::continuum {

JanssenLaw JanssenLaw::for_geometry(const ColumnGeometry& geometry, double rho, double kappa,
                                    double mu_w) {
  JanssenLaw law;
  law.perimeter_over_area = geometry.perimeter_over_area;
  law.rho = rho;
  law.kappa = kappa;
  law.mu_w = mu_w;
  return law;
}

void JanssenLaw::validate() const {
  require_positive("rho", rho);
  require_positive("g", g);
  require_non_negative("mu_w", mu_w);
  if (!kappa_fn) require_non_negative("kappa", kappa);
  require_positive("perimeter_over_area", perimeter_over_area);
  require_non_negative("z0", z0);
}

double JanssenLaw::kappa_at(double z, double sigma_zz) const {
  if (!kappa_fn) return kappa;
  double k = kappa_fn(z, sigma_zz);
  // A fit may wander into unphysical values; say where instead of integrating nonsense.
  if (!std::isfinite(k) || k < 0.0)
    throw_input_error("kappa(z, sigma_zz)", "must be finite and >= 0, got " + format_double(k) +
                                                " at z = " + format_double(z));
  return k;
}

double JanssenLaw::loss_rate(double z, double sigma_zz) const {
  if (z < z0) return 0.0;
  return perimeter_over_area * mu_w * kappa_at(z, sigma_zz);
}

double JanssenLaw::dsigma_dz(double z, double sigma_zz) const {
  return rho * g - loss_rate(z, sigma_zz) * sigma_zz;
}

double JanssenLaw::decay_length() const {
  if (kappa_fn) throw std::logic_error("decay_length: kappa is not constant");
  double k = perimeter_over_area * mu_w * kappa;
  return k > 0.0 ? 1.0 / k : infinite_length;
}

double janssen_sigma(double z, double rho_g, double l) {
  if (std::isinf(l)) return rho_g * z;
  return -rho_g * l * std::expm1(-z / l);
}

double hydrostatic_janssen_sigma(double z, double rho_g, double l, double z0) {
  if (z <= z0) return rho_g * z;
  if (std::isinf(l)) return rho_g * z;
  // Written as hydrostatic value plus the Janssen deficit, both terms without cancellation.
  double dz = z - z0;
  return rho_g * z0 * std::exp(-dz / l) + janssen_sigma(dz, rho_g, l);
}

double analytic_sigma(const JanssenLaw& law, double z) {
  return hydrostatic_janssen_sigma(z, law.rho * law.g, law.decay_length(), law.z0);
}

}  // namespace hscell::continuum
