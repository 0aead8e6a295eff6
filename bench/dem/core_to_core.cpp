// What it costs to hand a cache line from one core to the other: two threads take turns
// writing one atomic counter, each waiting for the other's write, and the time per round trip
// is printed (each thread pinned to one core when there are two). On this machine ~380 ns:
// a line of particle data that one stage writes on one core and the next reads on the other
// costs ~190 ns, which is why every stage of a step splits the particles alike
// (dem/parallel.hpp, particle_range). Then what OpenMP's synchronisation costs on two threads:
// an empty parallel region (a fork and a join), and a barrier inside one; what a stage's own
// region costs, against merging it into another's with a barrier between (~3.0 and ~1.35 us
// here). Usage: build/bench/dem/bench_dem_core_to_core [ROUNDS]
#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

void pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);  // best effort: unpinned if refused
}

// Free to run anywhere again (OpenMP's threads inherit the main thread's affinity).
void unpin() {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (unsigned c = 0; c < std::thread::hardware_concurrency() && c < CPU_SETSIZE; ++c) CPU_SET(c, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

}  // namespace

int main(int argc, char** argv) {
  const long rounds = argc > 1 ? std::atol(argv[1]) : 1000000;
  if (rounds <= 0) {
    std::fprintf(stderr, "usage: %s [ROUNDS > 0]\n", argv[0]);
    return 2;
  }
  alignas(64) std::atomic<long> turn{0};
  const bool two_cores = std::thread::hardware_concurrency() >= 2;
  std::thread other([&] {
    if (two_cores) pin(1);
    for (long r = 0; r < rounds; ++r) {
      while (turn.load(std::memory_order_acquire) != 2 * r + 1) {
      }
      turn.store(2 * r + 2, std::memory_order_release);
    }
  });
  if (two_cores) pin(0);
  const auto t0 = std::chrono::steady_clock::now();
  for (long r = 0; r < rounds; ++r) {
    turn.store(2 * r + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * r + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  std::printf("round trip between cores %s: %.0f ns (%ld rounds)\n", two_cores ? "0 and 1" : "(one core)",
              1e9 * s / static_cast<double>(rounds), rounds);

  if (two_cores) unpin();
  const long regions = std::max(1L, rounds / 5);
  omp_set_num_threads(2);
  double t1 = omp_get_wtime();
  for (long r = 0; r < regions; ++r) {
#pragma omp parallel
    { std::atomic_signal_fence(std::memory_order_seq_cst); }
  }
  double t2 = omp_get_wtime();
#pragma omp parallel
  for (long r = 0; r < regions; ++r) {
#pragma omp barrier
  }
  const double t3 = omp_get_wtime();
  std::printf("two OpenMP threads: an empty parallel region %.2f us, a barrier %.2f us (%ld of each)\n",
              1e6 * (t2 - t1) / static_cast<double>(regions), 1e6 * (t3 - t2) / static_cast<double>(regions), regions);
  return 0;
}
