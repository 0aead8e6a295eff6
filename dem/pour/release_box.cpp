#include "dem/pour/release_box.hpp"

#include <cmath>
#include <numbers>

namespace hscell::dem {

std::vector<Vec3> place_batch(const ReleaseBox& box, int count, double diameter, RandomStream& rng,
                              const std::vector<Vec3>& occupied) {
  std::vector<Vec3> placed;
  placed.reserve(count);
  double height = box.height > 0 ? box.height : fill_height(box, count, diameter);
  const double d2 = diameter * diameter * 1.0001;
  auto free_at = [&](Vec3 c) {
    for (const Vec3& q : placed)
      if (norm2(c - q) < d2) return false;
    for (const Vec3& q : occupied)
      if (norm2(c - q) < d2) return false;
    return true;
  };
  while (static_cast<int>(placed.size()) < count) {
    bool ok = false;
    for (int attempt = 0; attempt < 400 && !ok; ++attempt) {
      Vec3 c{rng.uniform(box.x0, box.x1), rng.uniform(box.y0, box.y1), rng.uniform(box.z0, box.z0 + height)};
      if (free_at(c)) {
        placed.push_back(c);
        ok = true;
      }
    }
    if (!ok) height += diameter;  // crowded: give the box another layer
  }
  return placed;
}

}  // namespace hscell::dem
