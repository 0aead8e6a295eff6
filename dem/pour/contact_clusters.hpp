#pragma once
// Which grains form the pile: the largest cluster of grains linked by grain-grain contacts.
// Lone rollers, grains in flight and pairs bouncing away are not part of it.
#include <vector>

#include "dem/neighbor_list.hpp"

namespace hscell::dem {

// in_pile[i] = 1 for the grains of the largest contact cluster (fixed grains excluded).
std::vector<std::uint8_t> largest_contact_cluster(const Particles& p, const NeighborList& nl);

// How many grains (fixed ones included) each grain touches.
std::vector<std::uint32_t> grain_contacts(const Particles& p, const NeighborList& nl);

}  // namespace hscell::dem
