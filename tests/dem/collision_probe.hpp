#pragma once
// Runs one head-on collision (two grains, or a grain onto a wall) with no gravity and measures
// the contact time (overlap zero crossings interpolated linearly between steps) and the
// normal restitution coefficient.
#include "dem/world.hpp"

namespace hscell::dem::testing {

struct CollisionResult {
  double contact_time;
  double restitution;
};

inline CollisionResult head_on_collision(bool with_wall, double dt, IntegratorKind integrator,
                                         ContactParams prm = {}, double phase = 0.3) {
  prm.mu = 0.0;
  WorldConfig cfg;
  cfg.pair = prm;
  cfg.dt = dt;
  cfg.gravity = {};
  cfg.integrator = integrator;
  std::vector<Wall> walls;
  const double v0 = 1.0;
  World world(cfg, {});
  if (with_wall) {
    Wall w;
    w.name = "bottom";
    w.point = {0, 0, 0};
    w.normal = {0, 0, 1};
    w.params = prm;
    world = World(cfg, {w});
    // Start just out of contact: the first overlap appears within the first step.
    world.add_particle({{0, 0, 0.5 + phase * dt * v0}, {0, 0, -v0}, {}, 1.0, 1.0});
  } else {
    world.add_particle({{0, 0, -0.5 - phase * dt * v0 / 2}, {0, 0, v0 / 2}, {}, 1.0, 1.0});
    world.add_particle({{0, 0, 0.5 + phase * dt * v0 / 2}, {0, 0, -v0 / 2}, {}, 1.0, 1.0});
  }
  auto overlap = [&] {
    const Particles& p = world.particles();
    if (with_wall) return p.radius[0] - p.x[0].z;
    return p.radius[0] + p.radius[1] - (p.x[1].z - p.x[0].z);
  };
  auto rel_velocity = [&] {
    const Particles& p = world.particles();
    return with_wall ? p.v[0].z : p.v[1].z - p.v[0].z;
  };
  const double vin = rel_velocity();
  double prev = overlap(), prev_t = 0.0, t_start = -1.0, t_end = -1.0;
  for (int s = 0; s < 100000 && t_end < 0; ++s) {
    world.step();
    double ov = overlap(), t = world.time();
    if (t_start < 0 && prev <= 0 && ov > 0) t_start = prev_t + (t - prev_t) * (-prev) / (ov - prev);
    if (t_start >= 0 && prev > 0 && ov <= 0) t_end = prev_t + (t - prev_t) * prev / (prev - ov);
    prev = ov;
    prev_t = t;
  }
  // Let the last contact force act out, then read the separation velocity.
  for (int s = 0; s < 3; ++s) world.step();
  return {t_end - t_start, -rel_velocity() / vin};
}

}  // namespace hscell::dem::testing
