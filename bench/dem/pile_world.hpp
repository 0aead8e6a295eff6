#pragma once
// A settled pile from bench/piles/pile_N.data (bench/dem/make_pile.sh) in the study's cell:
// four planar walls (bottom, front, rear, spacer), as LAMMPS runs it with four wall/gran fixes.
#include <filesystem>
#include <optional>

#include "dem/io/scene_particles.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"

namespace hscell::bench {

inline std::filesystem::path pile_path(int n) {
  return std::filesystem::path(HSCELL_SOURCE_DIR) / "bench" / "piles" / ("pile_" + std::to_string(n) + ".data");
}

inline dem::Scene pile_scene(int n, double skin = 0.3) {
  dem::Scene s;
  s.protocol = "free";
  s.run.skin = skin;
  s.particles_from = pile_path(n).string();
  s.planes = {{"bottom", {0, 0, 0}, {0, 0, 1}}, {"front", {0, 0, 0}, {0, 1, 0}},
              {"rear", {0, s.cell.w, 0}, {0, -1, 0}}, {"spacer", {0, 0, 0}, {1, 0, 0}}};
  dem::resolve_defaults(s);
  return s;
}

inline std::optional<dem::World> load_pile(int n, double skin = 0.3) {
  if (!std::filesystem::exists(pile_path(n))) return std::nullopt;
  dem::Scene s = pile_scene(n, skin);
  dem::World w = dem::make_world(s, dem::scene_particles(s));
  w.setup();
  return w;
}

}  // namespace hscell::bench
