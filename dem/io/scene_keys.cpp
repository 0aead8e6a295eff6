#include "dem/io/scene_keys.hpp"

namespace hscell::dem {

#define HS_REAL(path, member, help) \
  SceneKey { path, RealRef{+[](Scene& s) -> double& { return s.member; }}, "", help }
#define HS_INT(path, member, help) \
  SceneKey { path, IntRef{+[](Scene& s) -> std::int64_t& { return s.member; }}, "", help }
#define HS_TEXT(path, member, choices, help) \
  SceneKey { path, TextRef{+[](Scene& s) -> std::string& { return s.member; }}, choices, help }
#define HS_CHOICE(path, member, Enum, choices, help)                                                 \
  SceneKey {                                                                                        \
    path, ChoiceRef{+[](const Scene& s) { return static_cast<int>(s.member); },                     \
                    +[](Scene& s, int v) { s.member = static_cast<Enum>(v); }},                     \
        choices, help                                                                               \
  }
#define HS_BOOL(path, member, help) \
  SceneKey { path, BoolRef{+[](Scene& s) -> bool& { return s.member; }}, "", help }
#define HS_VEC3(path, member, help) \
  SceneKey { path, Vec3Ref{+[](Scene& s) -> Vec3& { return s.member; }}, "", help }
#define HS_INTLIST(path, member, help) \
  SceneKey { path, IntListRef{+[](Scene& s) -> std::vector<std::int64_t>& { return s.member; }}, "", help }

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = {
      HS_TEXT("protocol", protocol, "pour|free", "pour: the study's protocol; free: explicit particles for run.duration"),
      HS_VEC3("gravity", gravity, "gravitational acceleration (units of g)"),
      HS_REAL("cell.w", cell.w, "thickness: front wall y = 0 to rear wall y = w"),
      HS_REAL("cell.length", cell.length, "length of the bottom plate from the spacer (x = 0); open beyond"),
      HS_REAL("cell.height", cell.height, "height of the cell (top of the release box for pour.release = box, follow's fall height)"),
      HS_CHOICE("contact.model", contact.model, ContactModel, kContactModelNames, "contact law, grain-grain and grain-wall"),
      HS_REAL("contact.kn", contact.kn, "grain-grain normal stiffness"),
      HS_REAL("contact.kt", contact.kt, "grain-grain tangential stiffness (default 2/7 kn)"),
      HS_REAL("contact.gamma_n", contact.gamma_n, "grain-grain normal damping"),
      HS_REAL("contact.gamma_t", contact.gamma_t, "grain-grain tangential damping"),
      HS_REAL("contact.mu", contact.mu, "grain-grain friction mu_p"),
      HS_REAL("contact.mu_roll", contact.roll.mu, "grain-grain rolling friction mu_r: torque at most mu_r R_eff F_n (0: none)"),
      HS_REAL("contact.k_roll", contact.roll.k, "grain-grain rolling stiffness k_r = k_roll kt R_eff^2"),
      HS_REAL("contact.eta_roll", contact.roll.eta, "grain-grain rolling damping ratio: C_r = eta_roll 2 sqrt(I_r k_r)"),
      HS_REAL("wall.kn", wall.kn, "grain-wall normal stiffness"),
      HS_REAL("wall.kt", wall.kt, "grain-wall tangential stiffness (default 2/7 kn)"),
      HS_REAL("wall.gamma_n", wall.gamma_n, "grain-wall normal damping"),
      HS_REAL("wall.gamma_t", wall.gamma_t, "grain-wall tangential damping"),
      HS_REAL("wall.mu", wall.mu, "grain-wall friction mu_w"),
      HS_REAL("wall.mu_roll", wall.roll.mu, "grain-wall rolling friction: torque at most mu_roll R F_n (0: none)"),
      HS_REAL("wall.k_roll", wall.roll.k, "grain-wall rolling stiffness k_r = k_roll kt R^2"),
      HS_REAL("wall.eta_roll", wall.roll.eta, "grain-wall rolling damping ratio: C_r = eta_roll 2 sqrt(I_r k_r)"),
      HS_REAL("run.dt", run.dt, "time step"),
      HS_CHOICE("run.integrator", run.integrator, IntegratorKind, "verlet|gear3", "time integrator"),
      HS_INT("run.seed", run.seed, "random seed (grain placement)"),
      HS_REAL("run.duration", run.duration, "simulated time of a free run"),
      HS_REAL("run.skin", run.skin, "Verlet-list skin"),
      HS_INT("run.sort_every", run.sort_every, "sort particles along a Morton curve every n-th neighbour rebuild (0: never)"),
      HS_BOOL("sleep.enabled", sleep.enabled, "put still grains to sleep and skip the frozen pile (README, Sleeping)"),
      HS_REAL("sleep.speed", sleep.speed, "a grain slower than this (and spinning slower, omega r) may sleep"),
      HS_REAL("sleep.force", sleep.force, "... if the net force on it is below this (units of m g)"),
      HS_REAL("sleep.time", sleep.time, "... for this long"),
      HS_REAL("sleep.wake_force", sleep.wake_force, "a sleeping grain pushed by more than this (m g) wakes"),
      HS_INT("pour.grains", pour.grains, "total number of grains N"),
      HS_INT("pour.batch", pour.batch, "grains per batch"),
      HS_REAL("pour.settle_ke", pour.settle_ke, "kinetic energy per pile grain below which the pile is at rest"),
      HS_REAL("pour.min_settle_time", pour.min_settle_time, "least time a batch is given to settle"),
      HS_REAL("pour.max_batch_time", pour.max_batch_time, "a batch that is not at rest by then is measured anyway (and flagged)"),
      HS_TEXT("pour.release", pour.release, "follow|rest|box|top",
              "follow: a gap above the pile at the speed of a fall from cell.height; rest: there at rest; box: at rest "
              "in a box hanging from cell.height (the study's); top: at rest from cell.height - 4 up"),
      HS_REAL("pour.release_gap", pour.release_gap, "height of the release box's bottom above the pile top"),
      HS_REAL("pour.box_length", pour.box_length, "length along x of the release box at the spacer"),
      HS_REAL("pour.box_height", pour.box_height,
              "release = box: height of the box below cell.height (0: as tall as a batch needs, a quarter filled)"),
      HS_REAL("pour.interval", pour.interval, "> 0: continuous pouring, a batch at this interval"),
      HS_REAL("pour.measure_window", pour.measure_window, "time over which wall forces are averaged at rest"),
      HS_REAL("pour.roller_distance", pour.roller_distance, "flat plate: grains touching no grain, on the plate, this far beyond the foot are deleted (checked every t0)"),
      HS_BOOL("pour.rough_bottom", pour.rough_bottom, "bottom plate covered with fixed grains"),
      HS_INT("output.trajectory_every", output.trajectory_every, "steps between trajectory rows (0: none)"),
      HS_INT("output.walls_every", output.walls_every, "steps between wall-force rows (0: none)"),
      HS_INTLIST("output.trajectory_ids", output.trajectory_ids, "ids of the particles to trace (empty: all)"),
      HS_INT("output.snapshot_every", output.snapshot_every, "batches between particle snapshots (0: none)"),
      HS_BOOL("output.profile", output.profile, "write profile.csv, the coarse-grained sigma_zz against depth (pour)"),
      HS_REAL("output.profile_x0", output.profile_x0, "the profile's slab starts at this x"),
      HS_REAL("output.profile_x1", output.profile_x1, "the profile's slab ends at this x"),
      HS_REAL("output.profile_width", output.profile_width, "standard deviation of the profile's Gaussian kernel"),
      SceneKey{"particles.from", TextRef{+[](Scene& s) -> std::string& { return s.particles_from; }}, "",
               "start from a LAMMPS data or dump file"},
  };
  return keys;
}

#undef HS_REAL
#undef HS_INT
#undef HS_TEXT
#undef HS_CHOICE
#undef HS_BOOL
#undef HS_VEC3
#undef HS_INTLIST

int choice_index(std::string_view choices, std::string_view value) {
  int index = 0;
  for (std::size_t at = 0;; ++index) {
    const std::size_t bar = choices.find('|', at);
    if (choices.substr(at, bar == std::string_view::npos ? bar : bar - at) == value) return index;
    if (bar == std::string_view::npos) return -1;
    at = bar + 1;
  }
}

std::string_view choice_name(std::string_view choices, int index) {
  std::size_t at = 0;
  for (int k = 0; k < index; ++k) at = choices.find('|', at) + 1;
  return choices.substr(at, choices.find('|', at) - at);
}

const SceneKey* find_scene_key(std::string_view name) {
  for (const SceneKey& k : scene_keys())
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> scene_key_names() {
  std::vector<std::string> out;
  for (const SceneKey& k : scene_keys()) out.emplace_back(k.name);
  return out;
}

}  // namespace hscell::dem
