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
  // A grain wall: the fixed grains lying on the plane (centre within a diameter of it, and
  // nearer to it than to any other such wall) are part of it, and its load includes what they
  // carry, as a plane's does: the rough bottom and rough walls of a pour.
  bool carries_grains = false;

  // Distance of a point from the plane, positive on the grains' side.
  double gap(const Vec3& x) const { return dot(x - point, normal); }
  // Whether the plane acts on the centre x at all (its x range).
  bool covers(const Vec3& x, double margin = 0.0) const { return x.x <= x_max + margin; }
  // Whether a sphere of this radius at x overlaps the wall; with a margin, whether it comes
  // within `margin` of touching it (the candidate test with the neighbour skin).
  bool reaches(const Vec3& x, double radius, double margin = 0.0) const {
    return gap(x) < radius + margin && covers(x, margin);
  }
  // The foot of a centre at distance h (= gap(x)) on the plane: the contact point.
  Vec3 foot(const Vec3& x, double h) const { return x - normal * h; }
};

// Force the wall exerts on the grains over one step, split along its normal; a grain wall's
// includes the force its grains exert (and `contacts` counts those of them that touch a grain).
struct WallLoad {
  Vec3 normal;
  Vec3 tangential;
  std::size_t contacts = 0;

  Vec3 total() const { return normal + tangential; }
};

}  // namespace hscell::dem
