#pragma once
// A settled pile in the study's cell: four planar walls (bottom, front, rear, spacer), as LAMMPS
// runs it with four wall/gran fixes. Two kinds: our pour on the rough bottom,
// bench/piles/pile_N.data (bench/dem/make_pile.sh, with its fixed layer), and the plain pile
// LAMMPS settles on a flat plate, bench/piles/plain_N.data (bench/dem/make_plain_pile.sh).
#include <filesystem>
#include <optional>

#include "dem/io/scene_particles.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"

namespace hscell::bench {

enum class PileKind { rough, plain };

inline const char* pile_maker(PileKind kind) {
  return kind == PileKind::plain ? "bench/dem/make_plain_pile.sh" : "bench/dem/make_pile.sh";
}

inline std::filesystem::path pile_path(int n, PileKind kind = PileKind::rough) {
  const char* stem = kind == PileKind::plain ? "plain_" : "pile_";
  return std::filesystem::path(HSCELL_SOURCE_DIR) / "bench" / "piles" / (stem + std::to_string(n) + ".data");
}

inline dem::Scene pile_scene(int n, double skin = 0.3, PileKind kind = PileKind::rough) {
  dem::Scene s;
  s.protocol = dem::Protocol::free;
  s.run.skin = skin;
  s.particles_from = pile_path(n, kind).string();
  s.planes = {{"bottom", {0, 0, 0}, {0, 0, 1}}, {"front", {0, 0, 0}, {0, 1, 0}},
              {"rear", {0, s.cell.w, 0}, {0, -1, 0}}, {"spacer", {0, 0, 0}, {1, 0, 0}}};
  dem::resolve_defaults(s);
  return s;
}

inline std::optional<dem::World> load_pile(int n, double skin = 0.3, PileKind kind = PileKind::rough) {
  if (!std::filesystem::exists(pile_path(n, kind))) return std::nullopt;
  dem::Scene s = pile_scene(n, skin, kind);
  dem::World w = dem::make_world(s, dem::scene_particles(s));
  w.setup();
  return w;
}

}  // namespace hscell::bench
