#include "dem/pour/flat_plate_rollers.hpp"

namespace hscell::dem {

std::vector<std::uint8_t> rolled_away(const Particles& p, const std::vector<std::uint32_t>& contacts, double floor,
                                      double foot, double distance) {
  std::vector<std::uint8_t> out(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    out[i] = !p.fixed[i] && contacts[i] == 0 && p.x[i].z - floor < kOnThePlate && p.x[i].x > foot + distance;
  return out;
}

}  // namespace hscell::dem
