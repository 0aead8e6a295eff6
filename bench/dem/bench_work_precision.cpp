// Run time against error for the time step and the integrator (the mission's "work-precision"):
// the two-grain and grain-wall head-on collisions of docs/physics.md, restitution and contact time
// against their analytic values, for dt from t_c/10 to t_c/100 (and beyond), Verlet and
// Gear-3, with the cost in steps per contact and measured time per collision.
// Prints a table (CSV on stdout); bench/README.md holds the latest one.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "../../tests/dem/collision_probe.hpp"

using namespace hscell::dem;

int main() {
  std::printf("pair,integrator,dt_over_tc,steps_per_contact,restitution_rel_error,contact_time_rel_error,us_per_collision\n");
  for (bool wall : {false, true}) {
    const double meff = wall ? 1.0 : 0.5;
    const double omega = std::sqrt(2000.0 / meff - 50.0 * 50.0 / 4.0);
    const double tc = std::numbers::pi / omega, e = std::exp(-50.0 * tc / 2.0);
    for (IntegratorKind kind : {IntegratorKind::verlet, IntegratorKind::gear3})
      for (int div : {10, 14, 20, 27, 40, 60, 100, 200}) {
        const int phases = 16;
        double de = 0, dtc = 0;
        auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < phases; ++k) {
          auto r = hscell::dem::testing::head_on_collision(wall, tc / div, kind, {}, (k + 0.5) / phases);
          de += std::fabs(r.restitution - e) / e / phases;
          dtc += std::fabs(r.contact_time - tc) / tc / phases;
        }
        double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / phases;
        std::printf("%s,%s,1/%d,%d,%.3e,%.3e,%.1f\n", wall ? "grain-wall" : "grain-grain",
                    kind == IntegratorKind::verlet ? "verlet" : "gear3", div, div, de, dtc, us);
      }
  }
}
