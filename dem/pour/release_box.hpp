#pragma once
// A batch of grains placed at random without overlap in the release box at the top left of the
// cell (beside the spacer, across the whole thickness).
#include <vector>

#include "dem/particles.hpp"
#include "dem/pour/random_stream.hpp"

namespace hscell::dem {

struct ReleaseBox {
  double x0, x1;  // centres between these (grain radius already taken off)
  double y0, y1;
  double z0;      // lowest centre; the box grows upward as far as the batch needs
};

// `occupied`: grains already there that the batch must not overlap (only those near the box
// matter). Loose random packing, about a quarter of the box filled.
std::vector<Vec3> place_batch(const ReleaseBox& box, int count, double diameter, RandomStream& rng,
                              const std::vector<Vec3>& occupied);

}  // namespace hscell::dem
