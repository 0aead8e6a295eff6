#include "dem/watchdog.hpp"
#include "dem/parallel.hpp"

#include <cmath>
#include <sstream>

namespace hscell::dem {
namespace {

bool finite(Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

std::string vec(Vec3 a) {
  std::ostringstream s;
  s << "(" << a.x << ", " << a.y << ", " << a.z << ")";
  return s.str();
}

[[noreturn]] void fail(const World& w, const std::string& what) {
  std::ostringstream s;
  s << "watchdog: at step " << w.steps() << " (t = " << w.time() << "): " << what
    << "; the run is stopped, results and the last checkpoint hold only what came before";
  throw SimulationError(s.str());
}

}  // namespace

void check_world(const World& w, const WatchdogLimits& limits) {
  const Particles& p = w.particles();
  double ke = 0, potential = 0;
  std::size_t moving = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!finite(p.x[i]) || !finite(p.v[i]) || !finite(p.omega[i]) || !finite(p.f[i]))
      fail(w, "particle " + std::to_string(p.id[i]) + " is not finite: x " + vec(p.x[i]) + ", v " + vec(p.v[i]) +
                  ", omega " + vec(p.omega[i]) + ", f " + vec(p.f[i]));
    if (p.fixed[i]) continue;
    ++moving;
    ke += 0.5 * p.mass[i] * norm2(p.v[i]) + 0.5 * p.inertia(i) * norm2(p.omega[i]);
    potential -= p.mass[i] * dot(w.config().gravity, p.x[i]);
  }
  // Overlaps are looked at for the grains not frozen (all, without sleeping): a frozen grain and
  // its neighbours have not moved since its contacts were last computed (dem/sleep.hpp), and a
  // grain too deep in another is not still enough to freeze.
  const std::vector<std::uint32_t>* active = w.sleep().active();
  const ParticleRange grain{active ? active->data() : nullptr, 0, active ? active->size() : p.size()};
  const NeighborList& nl = w.neighbors();
  // Rows of the list's own particles (those added since its build have none yet).
  const std::size_t rows = nl.owner().size() == nl.pairs() && !nl.offsets().empty() ? nl.offsets().size() - 1 : 0;
  for (std::size_t a = grain.lo; a < grain.hi; ++a) {
    const std::size_t i = grain[a];
    if (i >= rows) continue;
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.partner()[k];
      if (!nl.touching()[k] || j >= p.size()) continue;
      const double overlap = p.radius[i] + p.radius[j] - norm(p.x[i] - p.x[j]);
      const double d = 2 * std::min(p.radius[i], p.radius[j]);
      if (overlap > limits.max_overlap * d) {
        std::ostringstream s;
        s << "particles " << p.id[i] << " and " << p.id[j] << " overlap by " << overlap / d << " of a diameter (at x "
          << vec(p.x[i]) << " and " << vec(p.x[j]) << ", v " << vec(p.v[i]) << " and " << vec(p.v[j])
          << "): the time step is too large for these velocities or stiffness";
        fail(w, s.str());
      }
    }
  }
  for (const Wall& wall : w.walls())
    for (std::size_t a = grain.lo; a < grain.hi; ++a) {
      const std::size_t i = grain[a];
      if (p.fixed[i] || !wall.covers(p.x[i])) continue;
      const double overlap = p.radius[i] - wall.gap(p.x[i]);
      if (overlap > limits.max_overlap * 2 * p.radius[i])
        fail(w, "particle " + std::to_string(p.id[i]) + " is " + std::to_string(overlap / (2 * p.radius[i])) +
                    " of a diameter deep in wall '" + wall.name + "' (x " + vec(p.x[i]) + ", v " + vec(p.v[i]) + ")");
    }
  if (ke + potential > limits.max_energy)
    fail(w, "mechanical energy " + std::to_string(ke + potential) + " exceeds " + std::to_string(limits.max_energy) +
                ", what the contacts held when energy last came in: the integrator is adding energy (unstable time "
                "step; README, numerical stability)");
  if (moving && ke / moving > limits.max_ke_per_grain)
    fail(w, "kinetic energy per grain " + std::to_string(ke / moving) + " exceeds " +
                std::to_string(limits.max_ke_per_grain) + ", more than the scene can give (no source): unstable");
}

double mechanical_energy(const World& w) {
  const Particles& p = w.particles();
  double potential = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) potential -= p.mass[i] * dot(w.config().gravity, p.x[i]);
  return w.kinetic_energy() + potential;
}

double energy_ceiling(const World& w) {
  const Particles& p = w.particles();
  const ContactModel model = w.config().model;
  double elastic = 0.0;
  const NeighborList& nl = w.neighbors();
  const ContactParams& cp = w.config().pair;
  // The springs of each contact as its evaluator holds them.
  with_evaluator(model, cp.has_rolling(), [&]<class E>() {
    if (nl.owner().size() != nl.pairs() || nl.history_width() != E::kHistoryWidth) return;
    for (std::size_t k = 0; k < nl.pairs(); ++k) {
      const std::uint32_t i = nl.owner()[k], j = nl.partner()[k];
      if (i >= p.size() || j >= p.size()) continue;
      const double delta = p.radius[i] + p.radius[j] - norm(p.x[i] - p.x[j]);
      if (delta <= 0.0) continue;
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      elastic += E::normal_energy(cp, delta, r_eff);
      if (nl.touching()[k]) elastic += E::history_energy(cp, delta, r_eff, &nl.history()[E::kHistoryWidth * k]);
    }
  });
  // Wall histories are not looked at: their springs are bounded by the Coulomb limits.
  with_evaluator(model, any_wall_rolling(w.walls()), [&]<class E>() {
    for (const Wall& wall : w.walls())
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.fixed[i] || !wall.covers(p.x[i])) continue;
        const double delta = p.radius[i] - wall.gap(p.x[i]);
        if (delta <= 0.0) continue;
        elastic += E::normal_energy(wall.params, delta, p.radius[i]);
        elastic += E::history_energy_bound(wall.params, delta, p.radius[i]);
      }
  });
  double floor = 0.0;
  const double g = norm(w.config().gravity);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) floor += 1e-3 * p.mass[i] * g * 2.0 * p.radius[i];
  return mechanical_energy(w) + elastic + 0.05 * (w.kinetic_energy() + elastic) + floor;
}

}  // namespace hscell::dem
