#include "dem/io/scene_keys.hpp"

namespace hscell::dem {

#define HS_REAL(path, member, unit, help) \
  SceneKey { path, RealRef{+[](Scene& s) -> double& { return s.member; }}, "", unit, help }
#define HS_INT(path, member, unit, help) \
  SceneKey { path, IntRef{+[](Scene& s) -> std::int64_t& { return s.member; }}, "", unit, help }
#define HS_TEXT(path, member, choices, unit, help) \
  SceneKey { path, TextRef{+[](Scene& s) -> std::string& { return s.member; }}, choices, unit, help }
#define HS_CHOICE(path, member, Enum, choices, unit, help)                                           \
  SceneKey {                                                                                        \
    path, ChoiceRef{+[](const Scene& s) { return static_cast<int>(s.member); },                     \
                    +[](Scene& s, int v) { s.member = static_cast<Enum>(v); }},                     \
        choices, unit, help                                                                         \
  }
#define HS_BOOL(path, member, unit, help) \
  SceneKey { path, BoolRef{+[](Scene& s) -> bool& { return s.member; }}, "", unit, help }
#define HS_VEC3(path, member, unit, help) \
  SceneKey { path, Vec3Ref{+[](Scene& s) -> Vec3& { return s.member; }}, "", unit, help }
#define HS_INTLIST(path, member, unit, help) \
  SceneKey { path, IntListRef{+[](Scene& s) -> std::vector<std::int64_t>& { return s.member; }}, "", unit, help }

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = {
      HS_CHOICE("protocol", protocol, Protocol, kProtocolNames, "-", "pour: the study's protocol; free: explicit particles for run.duration"),
      HS_VEC3("gravity", gravity, "g", "gravitational acceleration"),
      HS_REAL("cell.w", cell.w, "d", "thickness: front wall y = 0 to rear wall y = w (a free run naming a cell key gets the cell's walls)"),
      HS_REAL("cell.length", cell.length, "d", "length of the bottom plate from the spacer (x = 0); open beyond"),
      HS_REAL("cell.height", cell.height, "d", "height of the cell (top of the release box for pour.release = box, follow's fall height)"),
      HS_CHOICE("contact.model", contact.model, ContactModel, kContactModelNames, "-", "contact law, grain-grain and grain-wall"),
      HS_REAL("contact.kn", contact.kn, "m g/d", "grain-grain normal stiffness"),
      HS_REAL("contact.kt", contact.kt, "m g/d", "grain-grain tangential stiffness (default 2/7 kn)"),
      HS_REAL("contact.gamma_n", contact.gamma_n, "1/t0", "grain-grain normal damping"),
      HS_REAL("contact.gamma_t", contact.gamma_t, "1/t0", "grain-grain tangential damping"),
      HS_REAL("contact.mu", contact.mu, "-", "grain-grain friction mu_p"),
      HS_REAL("contact.mu_roll", contact.roll.mu, "-", "grain-grain rolling friction mu_r: torque at most mu_r R_eff F_n (0: none)"),
      HS_REAL("contact.k_roll", contact.roll.k, "-", "grain-grain rolling stiffness k_r = k_roll kt R_eff^2"),
      HS_REAL("contact.eta_roll", contact.roll.eta, "-", "grain-grain rolling damping ratio: C_r = eta_roll 2 sqrt(I_r k_r)"),
      HS_REAL("wall.kn", wall.kn, "m g/d", "grain-wall normal stiffness"),
      HS_REAL("wall.kt", wall.kt, "m g/d", "grain-wall tangential stiffness (default 2/7 kn)"),
      HS_REAL("wall.gamma_n", wall.gamma_n, "1/t0", "grain-wall normal damping"),
      HS_REAL("wall.gamma_t", wall.gamma_t, "1/t0", "grain-wall tangential damping"),
      HS_REAL("wall.mu", wall.mu, "-", "grain-wall friction mu_w"),
      HS_REAL("wall.mu_roll", wall.roll.mu, "-", "grain-wall rolling friction: torque at most mu_roll R F_n (0: none)"),
      HS_REAL("wall.k_roll", wall.roll.k, "-", "grain-wall rolling stiffness k_r = k_roll kt R^2"),
      HS_REAL("wall.eta_roll", wall.roll.eta, "-", "grain-wall rolling damping ratio: C_r = eta_roll 2 sqrt(I_r k_r)"),
      HS_REAL("run.dt", run.dt, "t0", "time step"),
      HS_CHOICE("run.integrator", run.integrator, IntegratorKind, "verlet|gear3", "-", "time integrator"),
      HS_INT("run.seed", run.seed, "-", "random seed (grain placement)"),
      HS_REAL("run.duration", run.duration, "t0", "simulated time of a free run"),
      HS_REAL("run.skin", run.skin, "d", "Verlet-list skin"),
      HS_INT("run.sort_every", run.sort_every, "rebuilds", "sort particles for locality every n-th neighbour rebuild (0: never)"),
      HS_CHOICE("run.sort_order", run.sort_order, SortOrder, kSortOrderNames, "-", "how: morton (a Z-order curve) or slabs (across the longest side)"),
      HS_BOOL("run.flight_group", run.flight_group, "-", "grains falling in one piece rebuild the neighbour list only as they near others (false: LAMMPS's test alone)"),
      HS_BOOL("sleep.enabled", sleep.enabled, "-", "put still grains to sleep and skip the frozen pile (README, Sleeping)"),
      HS_REAL("sleep.speed", sleep.speed, "sqrt(g d)", "a grain slower than this (and spinning slower, omega r) may sleep"),
      HS_REAL("sleep.force", sleep.force, "m g", "... if the net force on it is below this"),
      HS_REAL("sleep.time", sleep.time, "t0", "... for this long"),
      HS_REAL("sleep.wake_force", sleep.wake_force, "m g", "a sleeping grain pushed by more than this wakes"),
      HS_REAL("sleep.relax_time", sleep.relax_time, "t0", "a pour wakes every grain this long before measuring a batch, kept awake through it (0: measured asleep)"),
      HS_INT("pour.grains", pour.grains, "grains", "total number of grains N"),
      HS_INT("pour.batch", pour.batch, "grains", "grains per batch"),
      HS_REAL("pour.settle_ke", pour.settle_ke, "m g d", "kinetic energy per pile grain below which the pile is at rest"),
      HS_REAL("pour.min_settle_time", pour.min_settle_time, "t0", "least time a batch is given to settle"),
      HS_REAL("pour.max_batch_time", pour.max_batch_time, "t0", "a batch that is not at rest by then is measured anyway (and flagged)"),
      HS_CHOICE("pour.release", pour.release, ReleaseMode, kReleaseModeNames, "-",
              "follow: a gap above the pile at the speed of a fall from cell.height; rest: there at rest; box: at rest "
              "in a box hanging from cell.height (the study's); top: at rest from cell.height - 4 up"),
      HS_REAL("pour.release_gap", pour.release_gap, "d", "height of the release box's bottom above the pile top"),
      HS_REAL("pour.box_length", pour.box_length, "d", "length along x of the release box at the spacer"),
      HS_REAL("pour.box_height", pour.box_height, "d",
              "release = box: height of the box below cell.height (0: as tall as a batch needs, a quarter filled)"),
      HS_REAL("pour.interval", pour.interval, "t0", "> 0: continuous pouring, a batch at this interval"),
      HS_REAL("pour.measure_window", pour.measure_window, "t0", "time over which wall forces are averaged at rest"),
      HS_REAL("pour.roller_distance", pour.roller_distance, "d",
              "flat plate: grains touching no grain, on the plate, this far beyond the foot are deleted (checked every t0)"),
      HS_BOOL("pour.rough_bottom", pour.rough_bottom, "-", "bottom plate covered with fixed grains"),
      HS_BOOL("pour.rough_front", pour.rough_front, "-", "front wall (y = 0) covered with fixed grains up to cell.height"),
      HS_BOOL("pour.rough_rear", pour.rough_rear, "-", "rear wall (y = cell.w) covered with fixed grains up to cell.height"),
      HS_BOOL("pour.rough_spacer", pour.rough_spacer, "-", "spacer wall (x = 0) covered with fixed grains up to cell.height"),
      HS_REAL("pour.max_lost_share", pour.max_lost_share, "-", "a pour losing more than this share of its grains exits 1"),
      HS_INT("output.trajectory_every", output.trajectory_every, "steps", "steps between trajectory.csv rows, free run (0: none)"),
      HS_INT("output.walls_every", output.walls_every, "steps", "steps between walls.csv rows, free run (0: none)"),
      HS_INTLIST("output.trajectory_ids", output.trajectory_ids, "-", "ids of the particles to trace, 1-based as in trajectory.csv and the dumps (empty: all)"),
      HS_INT("output.snapshot_every", output.snapshot_every, "batches", "batches between particle snapshots, pour (0: none)"),
      HS_INT("output.dump_every", output.dump_every, "steps",
             "steps between particle frames (frames/particles.dump, .vtp, .pvd), any protocol, pours while settling too (0: none)"),
      HS_INT("output.contacts_every", output.contacts_every, "steps",
             "steps between contact-network frames (frames/contacts.dump, wall_contacts.dump, .vtp of lines) (0: none)"),
      HS_BOOL("output.profile", output.profile, "-", "write profile.csv, the coarse-grained sigma_zz against depth (pour)"),
      HS_REAL("output.profile_x0", output.profile_x0, "d", "the profile's slab starts at this x"),
      HS_REAL("output.profile_x1", output.profile_x1, "d", "the profile's slab ends at this x"),
      HS_REAL("output.profile_width", output.profile_width, "d", "standard deviation of the profile's Gaussian kernel"),
      HS_INT("output.field_every", output.field_every, "batches",
             "batches between 2-D coarse-grained fields (fields/batch_NNNNN.csv, .vti), pour (0: none)"),
      HS_REAL("output.field_grid", output.field_grid, "d", "grid spacing of the 2-D fields, in x and z (at most 2 field_width)"),
      HS_REAL("output.field_width", output.field_width, "d",
              "standard deviation of the 2-D fields' Gaussian kernel (cut off at 3 of it)"),
      SceneKey{"particles.from", TextRef{+[](Scene& s) -> std::string& { return s.particles_from; }}, "", "path",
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

std::string_view scene_key_type(const SceneKey& key) {
  struct Name {
    std::string_view operator()(RealRef) const { return "number"; }
    std::string_view operator()(IntRef) const { return "integer"; }
    std::string_view operator()(TextRef) const { return "string"; }
    std::string_view operator()(BoolRef) const { return "true|false"; }
    std::string_view operator()(Vec3Ref) const { return "[x, y, z]"; }
    std::string_view operator()(IntListRef) const { return "[integers]"; }
    std::string_view operator()(ChoiceRef) const { return "string"; }
  };
  return std::visit(Name{}, key.ref);
}

std::vector<std::string> scene_key_names() {
  std::vector<std::string> out;
  for (const SceneKey& k : scene_keys()) out.emplace_back(k.name);
  return out;
}

std::string_view protocol_name(Protocol p) { return choice_name(kProtocolNames, static_cast<int>(p)); }
std::string_view release_name(ReleaseMode m) { return choice_name(kReleaseModeNames, static_cast<int>(m)); }

}  // namespace hscell::dem
