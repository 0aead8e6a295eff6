#pragma once
// The vertical stress sigma_zz against depth below the free surface, coarse-grained from the
// contact forces as MercuryCG does (Goldhirsch, Granular Matter 12, 2010): each contact adds
// f_ij,z (z_i - z_j) spread along its branch vector with a Gaussian kernel in z, each grain its
// m v_z^2 with the kernel at its centre, over a slab: x in [x0, x1], all y (the cell's thickness
// w), so that
//   sigma_zz(h) = 1/((x1 - x0) w) [ sum_contacts f_z dz int_0^1 G(h - z_j - s dz) ds
//                                  + sum_grains m v_z^2 G(h - z_i) ].
// A contact belongs to the slab when the midpoint of its branch does. Compression is positive.
// Walls: the front, rear and spacer walls push along y and x, so their contacts carry no
// sigma_zz; a flat bottom's contacts would, within one radius of it, and are left out (with a
// rough bottom its fixed grains are grains, and their contacts count).
// Depth is measured down from the free surface over the slab: the mean of the column heights
// h(x) (pile_geometry.hpp) of the columns whose centres lie in [x0, x1].
#include <vector>

#include "dem/world.hpp"

namespace hscell::dem {

struct DepthProfileSpec {
  double x0 = 0.0, x1 = 10.0;  // the slab along x
  double thickness = 6.0;      // the cell's w
  double width = 1.0;          // the Gaussian kernel's standard deviation
  double spacing = 0.25;       // between output heights
  double floor = 0.0;          // height of the plate (1 with a rough bottom: heights above the layer)
};

struct DepthProfile {
  double surface = 0.0;  // height of the free surface over the slab, above `floor`
  std::vector<double> height, depth, sigma_zz, sigma_zz_kinetic;
};

DepthProfile depth_profile(const World& w, const DepthProfileSpec& spec);

// int_0^1 G(h - (a + s (b - a))) ds for the normalised Gaussian G of standard deviation `width`:
// the kernel integrated along a branch from height a to height b.
double gaussian_along_segment(double h, double a, double b, double width);

}  // namespace hscell::dem
