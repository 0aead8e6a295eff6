#include "dem/run_cost.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/input_error.hpp"

namespace hscell::dem {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

[[noreturn]] void too_costly(const std::string& key, const std::string& what, bool soft) {
  throw_input_error(key, what + (soft ? " (--force runs it anyway)" : ""));
}

}  // namespace

double machine_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

RunCost estimate_run_cost(const Scene& s, std::size_t particles_from_file) {
  RunCost c;
  if (s.protocol == Protocol::pour) {
    // One fixed grain per unit of rough wall area (dem/protocol/pour_protocol.cpp, lay_rough_walls).
    const double length = std::floor(s.cell.length), w = std::floor(s.cell.w), height = std::floor(s.cell.height);
    const double layers = (s.pour.rough_bottom ? length * w : 0.0) + (s.pour.rough_front + s.pour.rough_rear) * length * height +
                          (s.pour.rough_spacer ? w * height : 0.0);
    c.particles = static_cast<double>(s.pour.grains) + layers;
    // Each batch settles at most pour.max_batch_time (or pours every pour.interval).
    const double batches = std::ceil(static_cast<double>(s.pour.grains) / static_cast<double>(s.pour.batch));
    const double batch_time = s.pour.interval > 0 ? std::min(s.pour.interval, s.pour.max_batch_time) : s.pour.max_batch_time;
    c.steps = batches * std::max(batch_time, s.pour.min_settle_time) / s.run.dt;
  } else {
    c.particles = static_cast<double>(s.particles.size() + particles_from_file);
    c.steps = s.run.duration / s.run.dt;
  }
  c.bytes = c.particles * kBytesPerParticle;
  return c;
}

void check_run_cost(const Scene& s, std::size_t particles_from_file, bool force, RunCostLimits limits) {
  const RunCost c = estimate_run_cost(s, particles_from_file);
  const bool pour = s.protocol == Protocol::pour;
  const double bottom = pour ? c.particles - static_cast<double>(s.pour.grains) : 0.0;
  const bool only_bottom = !(s.pour.rough_front || s.pour.rough_rear || s.pour.rough_spacer);
  const std::string counted = bottom > 0 ? " (pour.grains " + num(static_cast<double>(s.pour.grains)) + (only_bottom ? " and a rough bottom of " : " and rough walls of ") +
                                               num(bottom) + (only_bottom ? " grains, cell.length x cell.w)" : " grains, one per unit of their area)")
                                         : "";
  // The key to blame is the one that brings most of the particles.
  std::string particles_key = particles_from_file > 0 ? "particles.from" : "particle";
  if (pour)
    particles_key = bottom > static_cast<double>(s.pour.grains) ? (only_bottom ? "cell.length, cell.w" : "cell.length, cell.w, cell.height")
                                                                : "pour.grains";
  const std::string steps_key = pour ? "run.dt" : "run.duration, run.dt";
  const std::string steps_what = pour ? " (pour.grains / pour.batch batches of up to pour.max_batch_time / run.dt steps)"
                                      : " (run.duration / run.dt)";
  const double memory = limits.memory_bytes > 0 ? limits.memory_bytes : machine_memory_bytes();

  // Hard limits first: --force cannot make them run.
  if (!(c.particles <= limits.max_hard_particles))
    too_costly(particles_key, num(c.particles) + " particles" + counted + ", more than the " + num(limits.max_hard_particles) +
                                     " hscell can index", false);
  if (memory > 0 && !(c.bytes <= memory))
    too_costly(particles_key, num(c.particles) + " particles" + counted + " need about " + num(c.bytes / 1e9) +
                                     " GB, more than this machine's " + num(memory / 1e9) + " GB",
               false);
  if (!(c.steps <= limits.max_hard_steps))
    too_costly(steps_key, num(c.steps) + " steps" + steps_what + ", more than the " + num(limits.max_hard_steps) +
                              " a run can count",
               false);
  if (pour && !(static_cast<double>(s.pour.batch) <= limits.max_hard_particles))
    too_costly("pour.batch", num(static_cast<double>(s.pour.batch)) + " grains in one batch, more than the " +
                                 num(limits.max_hard_particles) + " hscell can index",
               false);
  if (force) return;
  if (!(c.particles <= limits.max_particles))
    too_costly(particles_key, num(c.particles) + " particles" + counted + ", more than the " + num(limits.max_particles) +
                                     " a run may have (the study's largest pour, 40 000 grains, took 6.3 hours)",
               true);
  if (pour && !(static_cast<double>(s.pour.batch) <= limits.max_batch))
    too_costly("pour.batch", num(static_cast<double>(s.pour.batch)) + " grains in one batch, more than the " +
                                 num(limits.max_batch) + " a batch may have (placing a batch costs batch^2 overlap tests)",
               true);
  if (!(c.steps <= limits.max_steps))
    too_costly(steps_key, num(c.steps) + " steps" + steps_what + ", more than the " + num(limits.max_steps) +
                              " a run may take (the study's 40 000-grain pour took 4e6)",
               true);
}

}  // namespace hscell::dem
