// What sleeping grains leave in a pile: a pour's run folder (scene.toml, checkpoint.bin) is
// continued with no new grains, either still sleeping or with every grain stepped and every
// contact computed again (World::stop_sleeping), and the wall loads are printed as means over
// every `every` tau: whether F_b and F_v move once the frozen contacts are released says whether
// the sleeping pile's kappa is held in its frozen forces (and relaxes) or in its structure.
//   build/bench/dem/bench_dem_sleep_relax RUN_DIR [mode=exact|sleep] [time=20] [every=1]
#include <atomic>
#include <cstdio>
#include <string>

#include "dem/io/checkpoint.hpp"
#include "dem/io/scene_particles.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"

using namespace hscell::dem;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s RUN_DIR [mode=exact|sleep] [time=20] [every=1]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  std::string mode = "exact";
  double time = 20.0, every = 1.0;
  for (int a = 2; a < argc; ++a) {
    const std::string kv = argv[a];
    if (kv.rfind("mode=", 0) == 0) mode = kv.substr(5);
    else if (kv.rfind("time=", 0) == 0) time = std::stod(kv.substr(5));
    else if (kv.rfind("every=", 0) == 0) every = std::stod(kv.substr(6));
    else {
      std::fprintf(stderr, "unknown argument %s\n", kv.c_str());
      return 2;
    }
  }
  if (mode != "exact" && mode != "sleep") {
    std::fprintf(stderr, "mode must be exact or sleep, is %s\n", mode.c_str());
    return 2;
  }
  Scene s = load_scene_file(dir + "/scene.toml");
  resolve_defaults(s);
  validate_scene(s);
  World w = make_world(s, scene_particles(s));
  PourProtocol pour(s);
  const CheckpointProgress cp = read_checkpoint(dir + "/checkpoint.bin", s, w, pour);
  if (!cp.last) {
    std::fprintf(stderr, "%s: the checkpoint holds no measured batch\n", dir.c_str());
    return 2;
  }
  const BatchRecord& last = *cp.last;
  if (mode == "exact") w.stop_sleeping();
  // kappa = 2 w F_v / (H F_b) with the last batch's H (the pile does not change shape here).
  std::printf("# %s: batch %d, N = %zu, kappa at its measurement %.4f (H = %.2f)\n", dir.c_str(), last.batch, last.N,
              last.stresses.kappa, last.shape.H);
  std::printf("t,F_b,F_v,wall_friction_z,kappa,asleep,ke_per_grain\n");
  const auto steps = static_cast<long>(every / s.run.dt + 0.5);
  const double t_end = w.time() + time;
  while (w.time() < t_end - 0.5 * s.run.dt) {
    double fb = 0, fv = 0, fz = 0;
    for (long k = 0; k < steps; ++k) {
      w.step();
      const WallForces now = cell_wall_forces(w);
      fb += now.F_b, fv += now.F_v(), fz += now.wall_friction_z;
    }
    fb /= steps, fv /= steps, fz /= steps;
    std::printf("%.2f,%.3f,%.3f,%.3f,%.4f,%zu,%.3e\n", w.time(), fb, fv, fz, 2.0 * s.cell.w * fv / (last.shape.H * fb),
                w.sleep().sleeping(), w.kinetic_energy() / static_cast<double>(last.N));
    std::fflush(stdout);
  }
  return 0;
}
