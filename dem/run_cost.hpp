#pragma once
// What a run will cost, checked before it starts: a run that cannot finish (10^12 grains, a dt
// of 1e-300, a cell 1e308 wide) is refused with the key and the limit instead of hanging or
// exhausting memory after minutes. Soft limits are far beyond any run of the study (its largest,
// 40 000 grains, took 6.3 hours) and yield to --force; hard limits (more memory than the machine
// has, counts that overflow) never do.
#include <cstddef>
#include <cstdint>

#include "dem/scene.hpp"

namespace hscell::dem {

struct RunCostLimits {
  double max_particles = 2e6;        // soft: grains poured plus the rough bottom, or a free run's
  double max_batch = 2e4;            // soft: a batch is placed in O(batch^2) overlap tests
  double max_steps = 2e9;            // soft: time steps of the whole run (an upper bound for a pour)
  double max_hard_particles = 2e9;   // hard: particle indices are 32-bit
  double max_hard_steps = 1e15;      // hard: step counts stay exact and a look at the pile is > 0 steps
  double memory_bytes = 0;           // hard: the machine's memory; 0: read from the system
};

// Bytes one particle costs with its neighbour list and contact history, rounded up: the maximum
// resident size of a pour grew by 1.7 kB per grain from 200 to 1600 grains.
inline constexpr double kBytesPerParticle = 2048;

struct RunCost {
  double particles = 0;  // at the end of the run
  double steps = 0;      // upper bound
  double bytes = 0;
};

// `particles_from_file`: how many particles.from holds (0 without one).
RunCost estimate_run_cost(const Scene& s, std::size_t particles_from_file);

// Throws InputError naming the key, the cost and the limit when a limit is passed; `force`
// lifts the soft ones.
void check_run_cost(const Scene& s, std::size_t particles_from_file, bool force, RunCostLimits limits = {});

// The machine's physical memory in bytes (0 when unknown).
double machine_memory_bytes();

}  // namespace hscell::dem
