#pragma once
// Janssen's force balance on a horizontal slice of a column at depth z below the free surface:
//
//   d sigma_zz / dz = rho g - (U / A) mu_w kappa sigma_zz        (below the hydrostatic layer)
//   d sigma_zz / dz = rho g                                      (z < z0)
//
// kappa is either a constant or a function kappa(z, sigma_zz) (model 5, for fits of depth
// profiles). See continuum/README.md for the derivation.
#include <functional>
#include <limits>

#include "continuum/geometry.hpp"

namespace hscell::continuum {

using KappaFn = std::function<double(double z, double sigma_zz)>;

struct JanssenLaw {
  double rho = 0.6 * 6.0 / 3.141592653589793;  // bulk density: packing fraction x 6/pi
  double g = 1.0;
  double mu_w = 0.5;
  double kappa = 0.5;                 // used when kappa_fn is empty
  KappaFn kappa_fn;                   // kappa(z, sigma_zz) >= 0; overrides `kappa`
  double perimeter_over_area = 1.0 / 3.0;  // U / A of the geometry (w = 6 slab by default)
  double z0 = 0.0;                    // depth of the hydrostatic layer (0: classic Janssen)

  static JanssenLaw for_geometry(const ColumnGeometry& geometry, double rho, double kappa,
                                 double mu_w);

  // InputError naming the offending parameter.
  void validate() const;

  double kappa_at(double z, double sigma_zz) const;
  // Friction coefficient of the loss term: (U/A) mu_w kappa below z0, zero above.
  double loss_rate(double z, double sigma_zz) const;
  double dsigma_dz(double z, double sigma_zz) const;

  // l = A / (U kappa mu_w) for constant kappa; infinity when kappa mu_w = 0.
  double decay_length() const;
  bool constant_kappa() const { return !kappa_fn; }
};

// sigma_zz(z) = rho g l (1 - exp(-z/l)); l = infinity gives rho g z. Written with expm1 so that
// it keeps full relative precision for z << l.
double janssen_sigma(double z, double rho_g, double l);
// Hydrostatic down to z0, then Janssen from sigma(z0) = rho g z0:
// sigma = rho g l + (rho g z0 - rho g l) exp(-(z - z0)/l) for z > z0.
double hydrostatic_janssen_sigma(double z, double rho_g, double l, double z0);
// Analytic profile of a constant-kappa law (any of models 1-3).
double analytic_sigma(const JanssenLaw& law, double z);

inline constexpr double infinite_length = std::numeric_limits<double>::infinity();

}  // namespace hscell::continuum
