#include "dem/scene_world.hpp"

#include "dem/scene_rough_walls.hpp"

namespace hscell::dem {

ContactParams contact_params(const ContactSpec& c) { return {c.kn, c.kt, c.gamma_n, c.gamma_t, c.mu, c.roll}; }

WorldConfig world_config(const Scene& s) {
  WorldConfig cfg;
  cfg.pair = contact_params(s.contact);
  cfg.model = s.contact.model;
  cfg.dt = s.run.dt;
  cfg.skin = s.run.skin;
  cfg.sort_every = static_cast<int>(s.run.sort_every);
  cfg.sort_order = s.run.sort_order;
  cfg.flight_group = s.run.flight_group;
  cfg.gravity = s.gravity;
  cfg.sleep = s.sleep;
  cfg.integrator = s.run.integrator;
  return cfg;
}

std::vector<Wall> cell_walls(const Scene& s) {
  const ContactParams p = contact_params(s.wall);
  Wall bottom{"bottom", {0, 0, 0}, {0, 0, 1}, s.cell.length, p};
  Wall front{"front", {0, 0, 0}, {0, 1, 0}, INFINITY, p};
  Wall rear{"rear", {0, s.cell.w, 0}, {0, -1, 0}, INFINITY, p};
  Wall spacer{"spacer", {0, 0, 0}, {1, 0, 0}, INFINITY, p};
  // A pour's fixed grains are its rough bottom and walls: each wall's load includes its layer's.
  // (A free run's fixed grains, from a pour's final.data, stay grains of their own.)
  for (Wall* w : {&bottom, &front, &rear, &spacer}) w->carries_grains = s.protocol == Protocol::pour;
  return {bottom, front, rear, spacer};
}

ContactSpec plane_contact(const Scene& s, const PlaneSpec& pl) {
  ContactSpec c = s.wall;
  const PlaneContact& o = pl.own;
  if (o.kn) c.kn = *o.kn, c.kt = *o.kn * 2.0 / 7.0;
  if (o.kt) c.kt = *o.kt;
  if (o.gamma_n) c.gamma_n = *o.gamma_n;
  if (o.gamma_t) c.gamma_t = *o.gamma_t;
  if (o.mu) c.mu = *o.mu;
  if (o.mu_roll) c.roll.mu = *o.mu_roll;
  if (o.k_roll) c.roll.k = *o.k_roll;
  if (o.eta_roll) c.roll.eta = *o.eta_roll;
  return c;
}

std::vector<ContactSpec> wall_contacts(const Scene& s) {
  std::vector<ContactSpec> out{s.wall};
  for (const PlaneSpec& pl : s.planes)
    if (pl.own.any()) out.push_back(plane_contact(s, pl));
  return out;
}

std::vector<Wall> plane_walls(const Scene& s) {
  std::vector<Wall> out;
  for (const PlaneSpec& pl : s.planes)
    out.push_back({pl.name, pl.point, pl.normal * (1.0 / norm(pl.normal)), INFINITY, contact_params(plane_contact(s, pl))});
  return out;
}

bool has_cell_walls(const Scene& s) { return s.protocol == Protocol::pour || s.cell.named; }

std::vector<Wall> scene_walls(const Scene& s) {
  if (s.protocol == Protocol::pour) return cell_walls(s);
  std::vector<Wall> out = s.cell.named ? cell_walls(s) : std::vector<Wall>{};
  for (Wall& w : plane_walls(s)) out.push_back(std::move(w));
  return out;
}

World make_world(const Scene& s, const std::vector<ParticleSpec>& particles) {
  World w(world_config(s), scene_walls(s));
  if (lays_rough_walls(s)) {
    RandomStream rng(static_cast<std::uint64_t>(s.run.seed));
    for (const Vec3& x : rough_wall_grains(s, rng)) w.add_particle({x, {}, {}, 1.0, 1.0, true});
  }
  for (const ParticleSpec& p : particles) w.add_particle({p.x, p.v, p.omega, p.diameter, p.mass, p.fixed});
  return w;
}

}  // namespace hscell::dem
