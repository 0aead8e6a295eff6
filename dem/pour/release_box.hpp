#pragma once
// A batch of grains placed at random without overlap in the release box at the top left of the
// cell (beside the spacer, across the whole thickness).
#include <vector>

#include "dem/particles.hpp"
#include "dem/random_stream.hpp"
#include "dem/scene_release_box.hpp"

namespace hscell::dem {

// `occupied`: grains already there that the batch must not overlap (only those near the box
// matter). Loose random packing, about a quarter of the box filled.
std::vector<Vec3> place_batch(const ReleaseBox& box, int count, double diameter, RandomStream& rng,
                              const std::vector<Vec3>& occupied);

}  // namespace hscell::dem
