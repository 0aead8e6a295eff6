#include "dem/scene_rough_walls.hpp"

namespace hscell::dem {

bool lays_rough_walls(const Scene& s) {
  return s.protocol == Protocol::pour && s.particles.empty() && s.particles_from.empty();
}

std::vector<Vec3> rough_wall_grains(const Scene& s, RandomStream& rng) {
  std::vector<Vec3> out;
  if (s.pour.rough_bottom)
    for (double x = 0.5; x <= s.cell.length - 0.5; x += 1.0)
      for (double y = 0.5; y <= s.cell.w - 0.5 + 1e-9; y += 1.0) out.push_back({x, y, 0.5 - 0.1 * rng.uniform()});
  const double z0 = floor_height(s) + 0.5;  // the side layers stand on the bottom one
  for (double x = 0.5; x <= s.cell.length - 0.5; x += 1.0)
    for (double z = z0; z <= s.cell.height - 0.5; z += 1.0) {
      if (s.pour.rough_front) out.push_back({x, 0.5 - 0.1 * rng.uniform(), z});
      if (s.pour.rough_rear) out.push_back({x, s.cell.w - 0.5 + 0.1 * rng.uniform(), z});
    }
  if (s.pour.rough_spacer)
    for (double y = s.pour.rough_front ? 1.5 : 0.5; y <= s.cell.w - (s.pour.rough_rear ? 1.5 : 0.5) + 1e-9; y += 1.0)
      for (double z = z0; z <= s.cell.height - 0.5; z += 1.0) out.push_back({0.5 - 0.1 * rng.uniform(), y, z});
  return out;
}

RandomStream random_stream_after_rough_walls(const Scene& s) {
  RandomStream rng(static_cast<std::uint64_t>(s.run.seed));
  if (lays_rough_walls(s)) rough_wall_grains(s, rng);
  return rng;
}

}  // namespace hscell::dem
