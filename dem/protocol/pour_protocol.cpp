#include "dem/protocol/pour_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "dem/pour/batch_eta.hpp"
#include "dem/pour/contact_clusters.hpp"
#include "dem/pour/flat_plate_rollers.hpp"
#include "dem/pour/release_box.hpp"
#include "dem/scene_rough_walls.hpp"
#include "dem/scene_world.hpp"
#include "dem/watchdog.hpp"

namespace hscell::dem {
namespace {

constexpr double kCheckInterval = 0.1;  // time between looks at the pile while it settles
constexpr double kRollerSpeed = 0.01;   // sqrt(g d): slower lone grains are taken as at rest
constexpr double kRollerCheckInterval = 1.0;  // t0: how often the flat plate's rollers are deleted

// `floor`: the height grains rest on (the plate, or the top of the rough layer).
bool touches_bottom(const Particles& p, std::size_t i, double floor) { return p.x[i].z - floor < 1.5 * p.radius[i]; }

// The line a finished batch prints; `computed`: the share of the batch's particle-steps whose
// forces were computed (sleeping grains only: what the frozen pile saved).
std::string batch_line(const BatchRecord& rec, const World& world, double computed) {
  char line[256];
  std::snprintf(line, sizeof line, "batch %d: N = %zu, t = %.1f, L = %.2f, H = %.2f, theta = %.1f deg, kappa = %.3f%s",
                rec.batch, rec.N, rec.t, rec.shape.L, rec.shape.H, rec.shape.theta_deg, rec.stresses.kappa,
                rec.at_rest ? "" : " (not at rest)");
  std::string said = line;
  if (world.sleep().enabled()) {
    said += ", asleep " + std::to_string(world.sleep().sleeping()) + " (frozen " + std::to_string(world.sleep().frozen_count()) + ")";
    if (computed >= 0.0) said += ", " + std::to_string(static_cast<int>(std::lround(100.0 * computed))) + "% computed";
  }
  return said;
}

}  // namespace

PourProtocol::PourProtocol(const Scene& s)
    : s_(s), rng_(random_stream_after_rough_walls(s)), g_(norm(s.gravity)) {
  // No grain can gain more than a fall from the top of the cell gives it; ten times that is
  // energy from nowhere.
  limits_.max_ke_per_grain = 10.0 * g_ * (s.cell.height + 10.0);
}

WallForces cell_wall_forces(const World& world) {
  const auto& L = world.wall_loads();
  return {L[kBottom].normal.z, L[kFront].normal.y, -L[kRear].normal.y, L[kSpacer].normal.x,
          L[kFront].tangential.z + L[kRear].tangential.z + L[kSpacer].tangential.z};
}

void PourProtocol::step(World& world) {
  world.step();
  if (on_step_) on_step_(world);
}

ReleaseBox release_box_of(const Scene& s, int count, double pile_top) {
  const double r = 0.5;
  ReleaseBox box = release_box_footprint(s);
  const double floor = floor_height(s);
  if (s.pour.release == ReleaseMode::follow || s.pour.release == ReleaseMode::rest) {
    box.z0 = std::max(pile_top, floor) + s.pour.release_gap + r;
  } else if (s.pour.release == ReleaseMode::box) {
    // The box hangs from the top of the cell: its walls at cell.height - box_height and cell.height.
    box.height = s.pour.box_height > 0 ? s.pour.box_height - 2 * r : fill_height(box, count, 2 * r);
    box.z0 = s.cell.height - r - box.height;
    if (box.z0 - r < pile_top)
      throw std::runtime_error("the pile (top at z = " + std::to_string(pile_top) + ") has grown into the release box (bottom at z = " +
                               std::to_string(box.z0 - r) + "): raise cell.height");
  } else {
    box.z0 = s.cell.height - 4.0;
  }
  return box;
}

void PourProtocol::release_batch(World& world, int count) {
  const bool follow = s_.pour.release == ReleaseMode::follow;
  const ReleaseBox box = release_box_of(s_, count, pile_top_);
  const double z0 = box.z0;
  std::vector<Vec3> near;
  const Particles& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i].z > z0 - 1.0 && p.x[i].x < s_.pour.box_length + 1.0) near.push_back(p.x[i]);
  std::vector<Vec3> pos = place_batch(box, count, 1.0, rng_, near);
  for (const Vec3& c : pos) {
    // Released lower than the top of the cell, a grain gets the speed of a fall from there: the
    // impact is the same, the flight time is skipped.
    double fall = follow ? std::max(0.0, s_.cell.height - c.z) : 0.0;
    Vec3 v = g_ > 0 ? s_.gravity * std::sqrt(2.0 * fall / g_) : Vec3{};
    world.add_particle({c, v, {}, 1.0, 1.0});
  }
  released_ += count;
  ++batch_;
}

PourProtocol::PileState PourProtocol::inspect(World& world, bool remove_rollers, bool locate) {
  Particles& p = world.particles();
  PileState st;
  const double floor = floor_height(s_);
  locate = locate || !s_.pour.rough_bottom;
  if (locate) st.in_pile = largest_contact_cluster(p, world.neighbors());
  for (std::size_t i = 0; i < st.in_pile.size(); ++i)
    if (st.in_pile[i]) {
      if (touches_bottom(p, i, floor)) st.foot = std::max(st.foot, p.x[i].x + p.radius[i]);
      st.top = std::max(st.top, p.x[i].z + p.radius[i]);
    }
  std::vector<std::uint8_t> remove(p.size(), 0);
  bool any = false;
  double ke = 0;
  std::size_t counted = 0;
  // The flat plate's rule of the LAMMPS pour for grains that roll away, once per time unit (on a
  // rough bottom lone grains stop by themselves and are waited for).
  const bool roller_check = remove_rollers && !s_.pour.rough_bottom &&
                            std::floor(world.time() / kRollerCheckInterval) !=
                                std::floor((world.time() - kCheckInterval) / kRollerCheckInterval);
  const std::vector<std::uint8_t> gone =
      roller_check ? rolled_away(p, grain_contacts(p, world.neighbors()), floor, st.foot, s_.pour.roller_distance)
                   : std::vector<std::uint8_t>(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    if (p.x[i].x > s_.cell.length + p.radius[i] || p.x[i].z < -1.0) {
      remove[i] = 1, any = true, ++off_plate_;
      continue;
    }
    if (gone[i]) {
      remove[i] = 1, any = true, ++rollers_;
      continue;
    }
    // A lone grain still moving along a flat floor beyond the foot is a roller: the pile's rest
    // does not wait for it. A lone grain at rest there is part of the heap's scatter and counts.
    const bool roller = !s_.pour.rough_bottom && !st.in_pile[i] && p.x[i].z - floor < 2.5 * p.radius[i] && p.x[i].x > st.foot &&
                        norm2(p.v[i]) > kRollerSpeed * kRollerSpeed;
    if (roller) continue;
    ke += 0.5 * p.mass[i] * norm2(p.v[i]) + 0.5 * p.inertia(i) * norm2(p.omega[i]);
    ++counted;
  }
  st.ke_per_grain = counted ? ke / counted : 0.0;
  if (any) {
    world.remove_particles(remove);
    world.setup();
    return inspect(world, false, locate);
  }
  return st;
}

BatchRecord PourProtocol::measure(World& world, const std::atomic<bool>& stop, bool at_rest) {
  // sleep.relax_time: the pile measured awake, after the forces its frozen contacts held relaxed.
  const bool relax = world.sleep().enabled() && s_.sleep.relax_time > 0.0;
  if (relax) {
    world.wake_all_and_hold();
    const auto relax_steps = std::llround(s_.sleep.relax_time / s_.run.dt);
    for (std::int64_t k = 0; k < relax_steps && !stop.load(std::memory_order_relaxed); ++k) {
      step(world);
    }
  }
  const auto steps = std::max<std::int64_t>(1, std::llround(s_.pour.measure_window / s_.run.dt));
  WallForces sum;
  std::int64_t n = 0;
  for (; n < steps && !stop.load(std::memory_order_relaxed); ++n) {
    step(world);
    const WallForces now = cell_wall_forces(world);
    sum.F_b += now.F_b;
    sum.F_v_front += now.F_v_front;
    sum.F_v_rear += now.F_v_rear;
    sum.F_s += now.F_s;
    sum.wall_friction_z += now.wall_friction_z;
  }
  n = std::max<std::int64_t>(n, 1);
  if (relax) world.release_sleep();
  BatchRecord rec;
  rec.forces = {sum.F_b / n, sum.F_v_front / n, sum.F_v_rear / n, sum.F_s / n, sum.wall_friction_z / n};
  // The rough bottom's F_b is its load at the last step of the window, not the window's mean as
  // for the other walls: so it was measured when the layer was protocol code, and so the long
  // runs of this study (issue 15) measure it to their end (README "The bottom").
  if (s_.pour.rough_bottom) rec.forces.F_b = world.wall_loads()[kBottom].normal.z;
  const Particles& p = world.particles();
  PileState st = inspect(world, false, true);
  std::vector<double> x, z, r;
  double weight = 0;
  std::size_t moving = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    ++moving;
    weight += p.mass[i] * g_;
    if (!st.in_pile[i]) continue;
    x.push_back(p.x[i].x);
    z.push_back(p.x[i].z - floor_height(s_));
    r.push_back(p.radius[i]);
  }
  rec.batch = batch_;
  rec.N = moving;
  rec.t = world.time();
  rec.shape = pile_shape(x, z, r);
  rec.stresses = pile_stresses(rec.forces, rec.shape.L, rec.shape.H, s_.cell.w);
  rec.line = fit_surface_line(surface_profile(x, z, r));
  rec.stresses_fit = pile_stresses(rec.forces, rec.line.L_fit, rec.line.H_fit, s_.cell.w);
  rec.ke_per_grain = st.ke_per_grain;
  rec.weight = weight;
  rec.balance_residual = weight > 0 ? (rec.forces.F_b + rec.forces.wall_friction_z - weight) / weight : 0.0;
  rec.packing_fraction =
      rec.shape.area > 0 ? static_cast<double>(x.size()) * std::numbers::pi / 6.0 / (rec.shape.area * s_.cell.w) : 0.0;
  rec.at_rest = at_rest;
  rec.grains_off_plate = off_plate_;
  rec.rollers_removed = rollers_;
  rec.asleep = world.sleep().sleeping();
  pile_top_ = st.top;
  return rec;
}

void PourProtocol::save(BinaryWriter& out) const {
  out.str(rng_.state());
  out.pod(batch_);
  out.pod(released_);
  out.pod<std::uint64_t>(off_plate_);
  out.pod<std::uint64_t>(rollers_);
  out.pod(pile_top_);
  out.pod(true);  // was "the rough bottom is laid", when the pour laid it: kept for the format
  out.pod(settling_);
  out.pod(batch_t0_);
}

void PourProtocol::load(BinaryReader& in) {
  rng_.set_state(in.str());
  in.pod(batch_);
  in.pod(released_);
  off_plate_ = in.pod<std::uint64_t>();
  rollers_ = in.pod<std::uint64_t>();
  in.pod(pile_top_);
  in.pod<bool>();
  in.pod(settling_);
  in.pod(batch_t0_);
  if (released_ < 0 || released_ > s_.pour.grains) in.fail("made for another scene (pour.grains)");
}

void PourProtocol::prepare(World&) { rebase_energy_ = true; }

PourAdvance PourProtocol::advance(World& world, const std::atomic<bool>& stop) {
  PourAdvance out;
  if (done()) return out;
  if (!settling_) {
    const int count = static_cast<int>(std::min<std::int64_t>(s_.pour.batch, s_.pour.grains - released_));
    release_batch(world, count);
    // Energy enters only with a batch; from the first look after it (neighbours and forces then
    // fresh) until the next batch, it can only fall.
    rebase_energy_ = true;
    batch_t0_ = world.time();
    settling_ = true;
    out.released = true;
  }
  const bool last = released_ >= s_.pour.grains;
  const auto check_steps = std::max<std::int64_t>(1, std::llround(kCheckInterval / s_.run.dt));
  for (std::int64_t k = 0; k < check_steps; ++k) {
    step(world);
  }
  const double elapsed = world.time() - batch_t0_;
  if (rebase_energy_) limits_.max_energy = energy_ceiling(world), rebase_energy_ = false;
  check_world(world, limits_);
  const PileState st = inspect(world, elapsed >= s_.pour.min_settle_time, false);
  const bool at_rest = elapsed >= s_.pour.min_settle_time && st.ke_per_grain < s_.pour.settle_ke;
  const bool interval_up = s_.pour.interval > 0 && !last && elapsed >= s_.pour.interval;
  if (!interval_up && !at_rest && elapsed < s_.pour.max_batch_time) return out;
  BatchRecord rec = measure(world, stop, at_rest && !interval_up);
  if (stop.load(std::memory_order_relaxed)) {
    out.stopped = true;
    return out;
  }
  check_world(world, limits_);
  settling_ = false;
  out.batch = rec;
  return out;
}

bool PourProtocol::run(World& world, const std::atomic<bool>& stop, const BatchCallback& on_batch, Progress& progress,
                       const CheckpointCallback& on_checkpoint) {
  prepare(world);
  const double grains = static_cast<double>(s_.pour.grains), batch = static_cast<double>(s_.pour.batch);
  progress.start_at(static_cast<double>(released_) / grains);
  BatchEta eta;
  bool partial_batch = settling_;  // resumed while a batch settled: this process sees only its end
  // Where this process began the batch (a resumed run sees only the batch's end): its wall
  // time, particle-steps and computed ones.
  struct BatchStart {
    double wall;
    std::uint64_t steps, computed;
  };
  auto mark = [&] { return BatchStart{progress.elapsed_s(), world.particle_steps(), world.computed_particle_steps()}; };
  BatchStart start = mark();
  auto computed_share = [&] {
    const std::uint64_t steps = world.particle_steps() - start.steps;
    return steps ? static_cast<double>(world.computed_particle_steps() - start.computed) / static_cast<double>(steps)
                 : -1.0;
  };
  auto eta_now = [&] {
    if (eta.empty()) return -1.0;
    const double in_batch = progress.elapsed_s() - start.wall;
    return eta.remaining(released_, batch, grains) + std::max(0.0, eta.cost(released_) - in_batch);
  };
  while (!done()) {
    if (!settling_) start = mark();
    const PourAdvance a = advance(world, stop);
    if (a.stopped) return false;
    progress.update(static_cast<double>(released_) / grains,
                    "grains " + std::to_string(released_) + "/" + std::to_string(s_.pour.grains) + "  batch " +
                        std::to_string(batch_) + "  t = " + std::to_string(static_cast<long>(world.time())),
                    eta_now());
    if (!a.batch) {
      // A stop lands here, where a resumed run picks up exactly: the next look at the pile.
      const bool stopping = stop.load(std::memory_order_relaxed);
      if (on_checkpoint) on_checkpoint(world, *this, false, stopping);
      if (stopping) return false;
      continue;
    }
    const BatchRecord& rec = *a.batch;
    on_batch(rec, world);
    if (on_checkpoint) on_checkpoint(world, *this, true, false);
    if (!partial_batch) eta.add(static_cast<double>(released_), progress.elapsed_s() - start.wall);
    partial_batch = false;
    progress.milestone(static_cast<double>(released_) / grains, batch_line(rec, world, computed_share()), eta.remaining(released_, batch, grains));
  }
  return true;
}

}  // namespace hscell::dem
