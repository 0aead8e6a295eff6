#pragma once
// The laws of the study. Angles are in DEGREES throughout (the tables give theta_deg); lengths
// and x are in whatever unit the data use (d, grains, sqrt(grains)).
#include <string>
#include <vector>

#include "fitting/model.hpp"

namespace hscell::fitting {

// y = y_sat (1 - exp(-x / l)): sigma_b against fill height, mass or N.
Model janssen();
// y = y_sat (1 - exp(-sqrt(x) / l)), x = N: the pile's linear sizes grow like sqrt(N), so the
// depth Janssen's law sees is proportional to sqrt(N); l is in units of sqrt(grains).
Model janssen_sqrt();
// Janssen below a hydrostatic layer of depth z0, continuous in value and slope at z0:
//   y = y_sat x / (l + z0)                                 for x <= z0,
//   y = y_sat (1 - l / (l + z0) exp(-(x - z0) / l))        for x >  z0,
// so the hydrostatic slope is y_sat / (l + z0) (rho g for a depth profile) and z0 = 0 is Janssen.
Model hydrostatic();
// theta_w = theta_inf (1 + alpha exp(-w / Delta)).
Model exponential();
// Courrech du Pont et al.: (sin theta_w - sin theta_inf) / cos theta_w = 1 - (w/B)(1 - exp(-B/w)),
// fitted in theta_w through the law's closed-form solution (courrech_law.hpp).
Model courrech();

std::vector<std::string> model_names();
// Throws InputError naming the unknown model, with "did you mean" and the list of models.
Model model_by_name(const std::string& name);

}  // namespace hscell::fitting
