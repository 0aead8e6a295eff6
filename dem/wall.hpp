#pragma once
// Planar walls (LAMMPS fix wall/gran): each keeps its grains' contact histories and sums the
// force it exerts on the grains during a step, so wall measurements cost nothing extra.
#include <limits>
#include <string>
#include <vector>

#include "dem/contact/params.hpp"
#include "dem/vec3.hpp"

namespace hscell::dem {

struct Wall {
  std::string name;
  Vec3 point;
  Vec3 normal;  // unit, pointing into the grains
  // The plane acts only on grains whose centre has x <= x_max: the bottom plate of a cell
  // that is open at +x ends there.
  double x_max = std::numeric_limits<double>::infinity();
  ContactParams params;
};

// Force the wall exerts on the grains over one step, split along its normal.
struct WallLoad {
  Vec3 normal;
  Vec3 tangential;
  std::size_t contacts = 0;

  Vec3 total() const { return normal + tangential; }
};

}  // namespace hscell::dem
