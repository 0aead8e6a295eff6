#pragma once
// The release box a pour's scene keys describe (pour.box_length, cell.w, pour.box_height): its
// geometry, which the scene check needs to see that the box fits the cell and the pour needs to
// place its batches (dem/pour/release_box.hpp).
#include "dem/scene.hpp"

namespace hscell::dem {

struct ReleaseBox {
  double x0, x1;  // centres between these (grain radius already taken off)
  double y0, y1;
  double z0;      // lowest centre; the box grows upward as far as the batch needs
  double height = 0;  // > 0: the centres' range in z from z0 (grown only if the batch does not fit)
};

// The box's horizontal extent for grains of diameter 1, beside the spacer and across the whole
// thickness; z0 and height are the release mode's (dem/protocol/pour_protocol.cpp).
ReleaseBox release_box_footprint(const Scene& s);

// The height of centres a batch of `count` grains of this diameter takes in a box of this
// horizontal size (x1 - x0 by y1 - y0 between centres) at the placement's loose packing (a
// quarter of the volume filled), at least one diameter.
double fill_height(const ReleaseBox& box, int count, double diameter);

}  // namespace hscell::dem
