#include "dem/scene_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/input_error.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/scene_release_box.hpp"
#include "dem/scene_world.hpp"
#include "dem/scene_rough_walls.hpp"

namespace hscell::dem {
namespace {

[[noreturn]] void bad(const std::string& key, const std::string& why) { throw_input_error(key, why); }

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void positive(const std::string& key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) bad(key, "must be positive and finite, is " + num(v));
}
void non_negative(const std::string& key, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) bad(key, "must be zero or positive, is " + num(v));
}

void check_contact(const std::string& prefix, const ContactSpec& c) {
  positive(prefix + ".kn", c.kn);
  non_negative(prefix + ".kt", c.kt);
  non_negative(prefix + ".gamma_n", c.gamma_n);
  non_negative(prefix + ".gamma_t", c.gamma_t);
  non_negative(prefix + ".mu", c.mu);
  if (c.mu > 0.0 && c.gamma_t > 0.0 && !(c.kt > 0.0))
    bad(prefix + ".kt", "must be positive when " + prefix + ".mu and " + prefix + ".gamma_t are (the Coulomb rescale divides by it)");
  non_negative(prefix + ".mu_roll", c.roll.mu);
  non_negative(prefix + ".eta_roll", c.roll.eta);
  if (c.roll.mu > 0.0) {
    positive(prefix + ".k_roll", c.roll.k);
    if (!(c.kt > 0.0)) bad(prefix + ".kt", "must be positive when " + prefix + ".mu_roll is (the rolling stiffness is k_roll kt R^2)");
  }
}

struct MassRange {
  double min_mass, max_diameter, min_diameter;
};

MassRange mass_range(const Scene& s) {
  MassRange r{1.0, 1.0, 1.0};
  if (s.protocol == Protocol::free && !s.particles.empty()) {
    r = {s.particles[0].mass, s.particles[0].diameter, s.particles[0].diameter};
    for (const auto& p : s.particles) {
      r.min_mass = std::min(r.min_mass, p.mass);
      r.max_diameter = std::max(r.max_diameter, p.diameter);
      r.min_diameter = std::min(r.min_diameter, p.diameter);
    }
  }
  return r;
}

// The contacts as the integrator sees them (ContactMode: omega_0 = sqrt(k/m_eff) and damping
// rate c), from the evaluator: the lightest and largest grains; overlap-dependent laws (Hertz)
// at an overlap of 5% of a diameter. The first mode of each is the normal one.
struct ContactModes {
  std::vector<ContactMode> pair, wall;
};

ContactModes contact_modes(const Scene& s, const ContactSpec& wall_contact) {
  MassRange m = mass_range(s);
  const double d = m.max_diameter;
  // A solid sphere's I + m R^2 = 7/5 m R^2 about its contact point; half that for a pair.
  const double irot = 1.4 * m.min_mass * 0.25 * d * d;
  const ModeScale pair{0.5 * m.min_mass, 0.25 * d, 0.05 * d, 0.5 * irot}, wall{m.min_mass, 0.5 * d, 0.05 * d, irot};
  const ContactParams cp = contact_params(s.contact), cw = contact_params(wall_contact);
  return {with_evaluator(s.contact.model, cp.has_rolling(), [&]<class E>() { return E::modes(cp, pair); }),
          with_evaluator(s.contact.model, cw.has_rolling(), [&]<class E>() { return E::modes(cw, wall); })};
}

// Velocity Verlet (central differences with the dashpot fed the half-step velocity, as LAMMPS
// does) on a damped oscillator is stable for dt < (2/omega_0)(sqrt(1 + zeta^2) - zeta), zeta =
// c/(2 omega_0) (Belytschko, Liu & Moran, Nonlinear Finite Elements, sec. 6.3): the damping lowers
// the undamped 2/omega_0 of docs/physics.md, by a third for Table 1's grain-grain contact.
double damped_limit(const ContactMode& m) {
  const double zeta = m.c / (2.0 * m.omega0);
  return 2.0 / m.omega0 * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

// The shortest cell that can hold the pour's grains: a heap against the spacer as steep (35
// deg, above any repose angle the study or these runs saw) and as dense (0.64, random close
// packing) as monodisperse spheres get, so a cell shorter than this loses grains off the end
// whatever happens. Area under the slope: L^2 tan(theta) / 2 = N (pi/6) / (phi w).
double shortest_cell_for(const Scene& s) {
  const double theta = 35.0 * std::numbers::pi / 180.0, phi = 0.64;
  const double area = static_cast<double>(s.pour.grains) * std::numbers::pi / 6.0 / (phi * s.cell.w);
  return std::sqrt(2.0 * area / std::tan(theta));
}

}  // namespace

void resolve_defaults(Scene& s) {
  if (std::isnan(s.contact.kt)) s.contact.kt = s.contact.kn * 2.0 / 7.0;
  if (std::isnan(s.wall.kt)) s.wall.kt = s.wall.kn * 2.0 / 7.0;
}

// Each bound is the lowest over the scene's grain-wall laws ([wall] and each plane's own).
double stability_limit_dt(const Scene& s) {
  double dt = INFINITY;
  for (const ContactSpec& wall : wall_contacts(s)) {
    const ContactModes modes = contact_modes(s, wall);
    for (const auto* list : {&modes.pair, &modes.wall})
      for (const ContactMode& m : *list) dt = std::min(dt, damped_limit(m));
  }
  return dt;
}

double packing_limit_dt(const Scene& s) {
  // Gershgorin's bound on the highest frequency (and on its damping) of a grain touching 12
  // others and 3 walls, the most a monodisperse packing in a cell corner allows: a pair contact
  // adds 2 k_pair/m to the row sum (omega_0^2 = 2 k_pair/m), a wall k_wall/m.
  double dt = INFINITY;
  for (const ContactSpec& wall : wall_contacts(s)) {
    const ContactModes modes = contact_modes(s, wall);
    const ContactMode m[2] = {modes.pair[0], modes.wall[0]};
    const double omega2 = 12.0 * 2.0 * 0.5 * m[0].omega0 * m[0].omega0 + 3.0 * m[1].omega0 * m[1].omega0;
    dt = std::min(dt, damped_limit({std::sqrt(omega2), 12.0 * m[0].c + 3.0 * m[1].c}));
  }
  return dt;
}

double gear_dashpot_limit_dt(const Scene& s) {
  constexpr double kPileContacts = 6.0;
  constexpr double kSpin = 2.5;  // R^2 m / I of a solid sphere
  // Grain-grain (equal grains, m_eff = m/2) and grain-wall (m_eff = m): the same rate.
  double c = std::max(s.contact.gamma_t * 0.5 * (2.0 + 2.0 * kSpin), s.contact.gamma_n);
  for (const ContactSpec& wall : wall_contacts(s)) c = std::max({c, wall.gamma_t * (1.0 + kSpin), wall.gamma_n});
  return c > 0 ? kGearDashpotLimit / (kPileContacts * c) : INFINITY;
}

double shortest_contact_time(const Scene& s) {
  MassRange m = mass_range(s);
  auto tc = [](double k, double meff, double g) {
    double w2 = k / meff - g * g / 4.0;
    return w2 > 0 ? std::numbers::pi / std::sqrt(w2) : INFINITY;
  };
  double t = tc(s.contact.kn, 0.5 * m.min_mass, s.contact.gamma_n);
  for (const ContactSpec& wall : wall_contacts(s)) t = std::min(t, tc(wall.kn, m.min_mass, wall.gamma_n));
  return t;
}

namespace {

void check_contacts_run_and_outputs(const Scene& s) {
  check_contact("contact", s.contact);
  check_contact("wall", s.wall);
  for (std::size_t i = 0; i < s.planes.size(); ++i)
    if (s.planes[i].own.any()) check_contact("plane[" + std::to_string(i) + "]", plane_contact(s, s.planes[i]));
  positive("run.dt", s.run.dt);
  positive("run.skin", s.run.skin);
  if (s.run.sort_every < 0 || s.run.sort_every > 1000000) bad("run.sort_every", "must be between 0 (never) and 1000000");
  if (!std::isfinite(s.gravity.x) || !std::isfinite(s.gravity.y) || !std::isfinite(s.gravity.z))
    bad("gravity", "must be finite");
  if (s.output.trajectory_every < 0) bad("output.trajectory_every", "must be zero or positive");
  if (s.output.walls_every < 0) bad("output.walls_every", "must be zero or positive");
  if (s.output.snapshot_every < 0) bad("output.snapshot_every", "must be zero or positive");
  if (s.output.dump_every < 0) bad("output.dump_every", "must be zero (no frames) or a positive number of steps");
  if (s.output.contacts_every < 0) bad("output.contacts_every", "must be zero (no frames) or a positive number of steps");
  if (!s.output.trajectory_ids.empty() && s.output.trajectory_every == 0)
    bad("output.trajectory_ids", "names the particles of trajectory.csv, which output.trajectory_every = 0 does not write; "
                                 "set output.trajectory_every (steps, free run)");
  for (std::int64_t id : s.output.trajectory_ids)
    if (id < 1)
      bad("output.trajectory_ids", "ids are 1-based, as trajectory.csv and the dumps write them (before 2026-12 they "
                                   "were 0-based); " + std::to_string(id) + " names no particle");
  non_negative("output.profile_x0", s.output.profile_x0);
  if (!(s.output.profile_x1 > s.output.profile_x0) || !std::isfinite(s.output.profile_x1))
    bad("output.profile_x1", "must be larger than output.profile_x0 = " + num(s.output.profile_x0) + ", is " +
                                 num(s.output.profile_x1));
  positive("output.profile_width", s.output.profile_width);
  if (s.output.field_every < 0) bad("output.field_every", "must be zero (no fields) or a positive number of batches");
  positive("output.field_width", s.output.field_width);
  positive("output.field_grid", s.output.field_grid);
  // A coarser grid than that holds too few nodes in the kernel's disc (radius 3 widths) to
  // sample it: the fields would alias the grid rather than average the grains.
  if (s.output.field_grid > 2.0 * s.output.field_width)
    bad("output.field_grid", num(s.output.field_grid) + " is more than twice output.field_width = " +
                                 num(s.output.field_width) + ": the grid would not resolve the kernel");
}

void check_sleep(const Scene& s) {
  if (s.sleep.enabled) {
    if (s.run.integrator != IntegratorKind::verlet) bad("sleep.enabled", "sleeping grains need run.integrator = verlet");
    if (!(norm(s.gravity) > 0)) bad("sleep.enabled", "sleeping grains need gravity (their thresholds are in m g)");
  }
  positive("sleep.speed", s.sleep.speed);
  positive("sleep.force", s.sleep.force);
  positive("sleep.time", s.sleep.time);
  if (!(s.sleep.relax_time >= 0.0) || !std::isfinite(s.sleep.relax_time)) bad("sleep.relax_time", "must be zero or positive");
  if (s.sleep.relax_time > 0.0 && (!s.sleep.enabled || s.protocol != Protocol::pour))
    bad("sleep.relax_time", "wakes a sleeping pour's grains before each batch is measured: it needs sleep.enabled = true and protocol = \"pour\"");
  if (!(s.sleep.wake_force > s.sleep.force) || !std::isfinite(s.sleep.wake_force))
    bad("sleep.wake_force", "must be larger than sleep.force = " + num(s.sleep.force) + " (or grains wake as they fall asleep), is " +
                                num(s.sleep.wake_force));
}

// The time step against the stability bounds: refused above them, warned near them.
void check_time_step(const Scene& s, std::vector<std::string>& warnings) {
  // Masses and sizes first: the stability limit below depends on them.
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    positive("particle[" + std::to_string(i) + "].diameter", s.particles[i].diameter);
    positive("particle[" + std::to_string(i) + "].mass", s.particles[i].mass);
  }
  const double dt_max = stability_limit_dt(s);
  if (s.run.dt >= dt_max)
    bad("run.dt", num(s.run.dt) + " is above the stability limit " + num(dt_max) +
                      " (of the stiffest contact with its damping: (2/omega_0)(sqrt(1+zeta^2)-zeta))");
  const double tc = shortest_contact_time(s);
  if (s.run.dt > tc / 10.0)
    warnings.push_back("run.dt = " + num(s.run.dt) + " resolves the shortest contact (t_c = " + num(tc) +
                       ") with fewer than 10 steps");
  const double dt_packing = packing_limit_dt(s);
  const std::string above_packing =
      num(s.run.dt) + " is above " + num(dt_packing) + ", the stability bound of a grain with 12 neighbours and 3 walls";
  // A pour is always a dense pile: above this bound one heats up or chatters (README,
  // numerical stability), which no measurement at rest survives.
  if (s.protocol == Protocol::pour && s.run.dt > dt_packing)
    bad("run.dt", above_packing + " (a pour is a dense pile)");
  // Gear-3 pours of the default scene at dt 0.002 came to rest at theta 14 deg where Verlet
  // gives 25, and at 0.001 did not come to rest (weight balance off by 1-2%): both above this.
  const double dt_gear = gear_dashpot_limit_dt(s);
  if (s.protocol == Protocol::pour && s.run.integrator == IntegratorKind::gear3 && s.run.dt > dt_gear)
    warnings.push_back("run.dt = " + num(s.run.dt) + " with run.integrator = gear3 is above " + num(dt_gear) +
                       ", where Gear-3's predictor-corrector becomes unstable on the tangential dashpots of a grain with "
                       "6 contacts: the pile chatters instead of coming to rest (README, numerical stability); use a smaller dt");
  if (s.run.dt > dt_packing)
    warnings.push_back("run.dt = " + above_packing +
                       ": a dense pile may chatter or be stopped by the watchdog (README, numerical stability)");
}

void check_pour(const Scene& s) {
  positive("cell.w", s.cell.w);
  positive("cell.length", s.cell.length);
  positive("cell.height", s.cell.height);
  if (s.cell.w <= 1.0) bad("cell.w", num(s.cell.w) + " is not wider than a grain (diameter 1)");
  if (s.pour.grains <= 0) bad("pour.grains", "must be positive");
  if (s.pour.batch <= 0) bad("pour.batch", "must be positive");
  positive("pour.settle_ke", s.pour.settle_ke);
  non_negative("pour.min_settle_time", s.pour.min_settle_time);
  positive("pour.max_batch_time", s.pour.max_batch_time);
  positive("pour.release_gap", s.pour.release_gap);
  positive("pour.measure_window", s.pour.measure_window);
  positive("pour.roller_distance", s.pour.roller_distance);
  non_negative("pour.interval", s.pour.interval);
  if (s.pour.box_length < 1.5 || s.pour.box_length > s.cell.length)
    bad("pour.box_length", num(s.pour.box_length) + " must hold a grain and fit in the cell (1.5 to cell.length)");
  // Streams a pour does not write are refused, not ignored (a user would wait for them).
  if (s.output.trajectory_every > 0)
    bad("output.trajectory_every", "a pour (protocol = \"pour\") writes no trajectory; it writes particle snapshots "
                                   "every output.snapshot_every batches, or run its final.data with protocol = \"free\"");
  if (s.output.walls_every > 0)
    bad("output.walls_every", "a pour (protocol = \"pour\") writes no walls.csv; its wall forces at rest are the "
                              "F_b, F_v, F_s columns of batches.csv, or run its final.data with protocol = \"free\"");
  if (!(s.pour.max_lost_share >= 0.0 && s.pour.max_lost_share <= 1.0))
    bad("pour.max_lost_share", "must be a share between 0 and 1, is " + num(s.pour.max_lost_share));
  if (const double shortest = shortest_cell_for(s); s.cell.length < shortest)
    bad("cell.length", num(s.cell.length) + " cannot hold pour.grains = " + std::to_string(s.pour.grains) + " in cell.w = " +
                           num(s.cell.w) + ": even a heap as steep (35 deg) and dense (packing fraction 0.64) as spheres get "
                           "reaches " + num(shortest) + " from the spacer; make cell.length at least that or pour fewer grains");
  if (!s.particles.empty()) bad("particle", "explicit particles need protocol = \"free\"");
  if (!(s.gravity.z < 0.0)) bad("gravity", "a pour needs gravity pointing down (negative z)");
  if (s.pour.release == ReleaseMode::top && s.cell.height < 6.0) bad("cell.height", "too low to hold the release box");
  non_negative("pour.box_height", s.pour.box_height);
  if (s.pour.release == ReleaseMode::box) {
    if (s.pour.box_height > 0 && s.pour.box_height < 2.0)
      bad("pour.box_height", num(s.pour.box_height) + " cannot hold a grain: 0 (as tall as a batch needs) or at least 2");
    const ReleaseBox box = release_box_footprint(s);
    const double tall = s.pour.box_height > 0 ? s.pour.box_height : fill_height(box, static_cast<int>(std::min<std::int64_t>(s.pour.batch, s.pour.grains)), 1.0) + 1.0;
    const double floor = floor_height(s);
    if (s.cell.height - tall < floor + 2.0)
      bad("cell.height", num(s.cell.height) + " leaves no room below a release box " + num(tall) +
                             " tall (pour.release = box hangs the box from cell.height)");
  }
}

void check_free_run(const Scene& s) {
  if (s.cell.named) {
    positive("cell.w", s.cell.w);
    positive("cell.length", s.cell.length);
  }
  positive("run.duration", s.run.duration);
  if (s.output.snapshot_every > 0)
    bad("output.snapshot_every", "counts batches, which a free run (protocol = \"free\") has none of; use "
                                 "output.trajectory_every (steps) and final.data");
  if (s.output.field_every > 0)
    bad("output.field_every", "counts batches, which a free run (protocol = \"free\") has none of");
  if (s.particles.empty() && s.particles_from.empty()) bad("particle", "a free run needs particles ([[particle]] or particles.from)");
}

}  // namespace

std::vector<std::string> validate_scene(const Scene& s) {
  std::vector<std::string> warnings;
  check_contacts_run_and_outputs(s);
  check_sleep(s);
  check_time_step(s, warnings);
  if (s.protocol == Protocol::pour) check_pour(s);
  else check_free_run(s);
  for (std::size_t i = 0; i < s.planes.size(); ++i) {
    const PlaneSpec& pl = s.planes[i];
    if (norm(pl.normal) < 1e-12) bad("plane[" + std::to_string(i) + "].normal", "must not be zero");
  }

  validate_particles(s, s.particles, "particle");
  return warnings;
}

void validate_particles(const Scene& s, const std::vector<ParticleSpec>& particles, const std::string& source) {
  Particles parts;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const ParticleSpec& p = particles[i];
    std::string key = source + "[" + std::to_string(i) + "]";
    positive(key + ".diameter", p.diameter);
    positive(key + ".mass", p.mass);
    for (auto [name, v] : {std::pair{".x", p.x}, std::pair{".v", p.v}, std::pair{".omega", p.omega}})
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) bad(key + name, "must be finite");
    if (std::fabs(p.x.x) > 1e9 || std::fabs(p.x.y) > 1e9 || std::fabs(p.x.z) > 1e9)
      bad(key + ".x", "is more than 1e9 diameters from the origin");
    for (std::size_t k = 0; k < s.planes.size(); ++k) {
      const PlaneSpec& pl = s.planes[k];
      Vec3 n = pl.normal * (1.0 / norm(pl.normal));
      double h = dot(p.x - pl.point, n);
      // Fixed grains (a rough bottom) may sit in a wall; moving ones only touch it.
      if (h <= 0.0 || (!p.fixed && 0.5 * p.diameter - h > kMaxInitialOverlap * p.diameter))
        bad(key + ".x", "lies outside the cell: behind or too deep in wall '" + pl.name + "'");
    }
    parts.add({p.x, p.v, p.omega, p.diameter, p.mass, p.fixed});
  }
  // Overlaps among explicit particles, through the neighbour list (a pile read from a file may
  // hold tens of thousands).
  if (parts.size() > 1) {
    NeighborList nl(0.0);
    nl.build(parts);
    for (std::size_t i = 0; i < parts.size(); ++i)
      for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
        std::uint32_t j = nl.partner()[k];
        double r = norm(parts.x[i] - parts.x[j]);
        double overlap = parts.radius[i] + parts.radius[j] - r;
        double dmin = 2.0 * std::min(parts.radius[i], parts.radius[j]);
        if (overlap > kMaxInitialOverlap * dmin)
          bad(source + "[" + std::to_string(i) + "]", "overlaps " + source + "[" + std::to_string(j) + "] by " + num(overlap / dmin) +
                                                         " of a diameter (at most " + num(kMaxInitialOverlap) + " allowed)");
      }
  }
}

}  // namespace hscell::dem
