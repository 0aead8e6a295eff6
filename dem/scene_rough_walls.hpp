#pragma once
// The rough walls of a pour (pour.rough_bottom, rough_front, rough_rear, rough_spacer): each a
// square lattice of touching fixed grains resting on its wall, jittered away from it by up to a
// tenth of a diameter so that the surface is rough at the grain scale. They are the scene's, laid
// when its world is made (scene_world.hpp); every fixed grain belongs to the wall it lies on, whose
// load then includes what its layer carries (dem/wall.hpp, grain walls).
#include <vector>

#include "dem/random_stream.hpp"
#include "dem/scene.hpp"
#include "dem/vec3.hpp"

namespace hscell::dem {

// The height a pour's grains rest on and its heights are measured from: the plate (0), or the
// top of the rough bottom's layer (1 d: grains of diameter 1 centred at most 0.5 above the plate).
inline double floor_height(const Scene& s) { return s.pour.rough_bottom ? 1.0 : 0.0; }

// Whether a world made from the scene starts with its rough walls: a pour that starts from no
// given particles (a pour from particles.from or [[particle]] entries has its own bottom).
bool lays_rough_walls(const Scene& s);

// The centres of the rough walls' grains (diameter 1), drawn from `rng`, one number per grain:
// the bottom first (so that the numbers of a pour with only a rough bottom are as they always
// were), then the front and rear layers standing on it, then the spacer's between them.
std::vector<Vec3> rough_wall_grains(const Scene& s, RandomStream& rng);

// The scene's random stream (run.seed) after the rough walls took their numbers: where the
// pour's releases continue it, so that one seed fixes the whole pour.
RandomStream random_stream_after_rough_walls(const Scene& s);

}  // namespace hscell::dem
