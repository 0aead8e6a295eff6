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
  double height = 0;  // > 0: the centres' range in z from z0 (grown only if the batch does not fit)
};

// The height of centres a batch of `count` grains of this diameter takes in a box of this
// horizontal size (x1 - x0 by y1 - y0 between centres) at the placement's loose packing (a
// quarter of the volume filled), at least one diameter.
double fill_height(const ReleaseBox& box, int count, double diameter);

// `occupied`: grains already there that the batch must not overlap (only those near the box
// matter). Loose random packing, about a quarter of the box filled.
std::vector<Vec3> place_batch(const ReleaseBox& box, int count, double diameter, RandomStream& rng,
                              const std::vector<Vec3>& occupied);

}  // namespace hscell::dem
