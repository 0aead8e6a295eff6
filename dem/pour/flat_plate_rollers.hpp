#pragma once
// The flat plate's rule of the LAMMPS pour for grains that roll away: with no rolling resistance
// a grain rolling without slipping on a flat frictional plate loses no energy and rolls on for
// ever, so it is deleted once it is clearly gone: it touches no other grain, lies on the plate
// (its centre less than kOnThePlate above it: not one bouncing over it) and is more than a
// distance beyond the foot of the pile. The pour applies it once per time unit.
#include <cstdint>
#include <vector>

#include "dem/particles.hpp"

namespace hscell::dem {

constexpr double kOnThePlate = 0.75;  // diameters

// rolled_away[i] = 1 for the moving grains the rule deletes; `contacts[i]`: how many grains
// grain i touches; `floor`: the plate's height; `foot`: the pile's L.
std::vector<std::uint8_t> rolled_away(const Particles& p, const std::vector<std::uint32_t>& contacts, double floor,
                                      double foot, double distance);

}  // namespace hscell::dem
