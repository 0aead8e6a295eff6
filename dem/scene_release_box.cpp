#include "dem/scene_release_box.hpp"

#include <algorithm>
#include <numbers>

namespace hscell::dem {

ReleaseBox release_box_footprint(const Scene& s) {
  const double r = 0.5;
  return {r, s.pour.box_length - r, r, s.cell.w - r, 0.0};
}

double fill_height(const ReleaseBox& box, int count, double diameter) {
  const double area = (box.x1 - box.x0 + diameter) * (box.y1 - box.y0 + diameter);
  const double grain_volume = std::numbers::pi / 6.0 * diameter * diameter * diameter;
  return std::max(diameter, count * grain_volume / (0.25 * area));
}

}  // namespace hscell::dem
