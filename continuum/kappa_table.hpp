#pragma once
// Model 5's kappa from data: a piecewise-linear kappa(z) or kappa(sigma_zz) through tabulated
// points (for example a fit of a DEM depth profile), held constant beyond the ends.
#include <filesystem>
#include <vector>

#include "continuum/janssen_law.hpp"

namespace hscell::continuum {

enum class KappaArgument { depth, stress };

class KappaTable {
 public:
  // x strictly increasing, kappa >= 0, at least one point; InputError otherwise.
  KappaTable(KappaArgument argument, std::vector<double> x, std::vector<double> kappa);

  // A CSV with columns `z,kappa` (kappa of depth) or `sigma_zz,kappa` (kappa of stress).
  static KappaTable read_csv(const std::filesystem::path& path);

  double operator()(double z, double sigma_zz) const;
  KappaFn function() const { return *this; }
  KappaArgument argument() const { return argument_; }

 private:
  KappaArgument argument_;
  std::vector<double> x_;
  std::vector<double> kappa_;
};

}  // namespace hscell::continuum
