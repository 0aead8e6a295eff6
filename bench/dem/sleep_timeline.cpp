// Where a sleeping pour spends its time: pours a scene (file and key=value overrides, as
// `hscell run`) and prints, every `every` tau of simulated time, how many grains sleep and are
// frozen, the neighbour builds and the wall time per stage so far, and why the awake grains are
// awake: moving (faster than sleep.speed, or spinning), slow but pushed (net force or torque
// above sleep.force), or slow and balanced (waiting out sleep.time); with until=T it stops at
// simulated time T (for A/B rounds of the same stretch, bench/dem/timeline_ab.sh). Usage:
//   build/bench/dem/bench_dem_sleep_timeline SCENE.toml [key=value ...] [every=2] [until=T]
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "common/progress.hpp"
#include "dem/io/scene_particles.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"
#include "dem/sleep.hpp"

using namespace hscell::dem;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE.toml [key=value ...] [every=2] [until=T]\n", argv[0]);
    return 2;
  }
  Scene s = load_scene_file(argv[1]);
  double every = 2.0, until = std::numeric_limits<double>::infinity();
  for (int a = 2; a < argc; ++a) {
    const std::string kv = argv[a];
    if (kv.rfind("every=", 0) == 0) every = std::stod(kv.substr(6));
    else if (kv.rfind("until=", 0) == 0) until = std::stod(kv.substr(6));
    else apply_override(s, kv);
  }
  resolve_defaults(s);
  validate_scene(s);
  World w = make_world(s, scene_particles(s));
  PourProtocol pour(s);
  std::atomic<bool> stop{false};
  hscell::Progress quiet(hscell::Progress::Mode::quiet);
  double next = 0;
  std::printf("t,grains,asleep,frozen,awake_moving,awake_pushed,awake_balanced,builds,partial_builds,integrate,neighbors,"
              "pair_forces,gather,walls\n");
  const double g = std::sqrt(norm2(s.gravity));
  auto line = [&](const World& x) {
    const StageTimers& t = x.timers();
    const Particles& p = x.particles();
    const std::uint8_t* asleep = x.sleep().asleep();
    std::size_t moving = 0, pushed = 0, balanced = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.fixed[i] || (asleep && asleep[i])) continue;
      switch (stillness(p, i, s.sleep, g)) {
        case Stillness::moving: ++moving; break;
        case Stillness::pushed: ++pushed; break;
        case Stillness::still: ++balanced; break;
      }
    }
    std::printf("%.1f,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%.2f,%.2f,%.2f,%.2f,%.2f\n", x.time(), p.size(), x.sleep().sleeping(),
                x.sleep().frozen_count(), moving, pushed, balanced, x.neighbors().builds(), x.neighbors().partial_builds(),
                t.seconds(Stage::integrate), t.seconds(Stage::neighbors), t.seconds(Stage::pair_forces),
                t.seconds(Stage::gather), t.seconds(Stage::walls));
    std::fflush(stdout);
  };
  pour.run(
      w, stop, [&](const BatchRecord& r, const World& x) {
        std::printf("# batch %d: N = %zu, kappa = %.4f, theta = %.2f, residual = %.2e\n", r.batch, r.N, r.stresses.kappa,
                    r.shape.theta_deg, r.balance_residual);
        line(x);
      },
      quiet, [&](const World& x, const PourProtocol&, bool, bool) {
        if (x.time() >= next) next = x.time() + every, line(x);
        if (x.time() >= until) stop = true;
      });
  return 0;
}
