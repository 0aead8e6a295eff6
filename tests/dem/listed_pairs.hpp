#pragma once
// A neighbour list's pairs as its rows hold them, in row order: for comparing two lists whatever
// their layout (a list built with room has free slots at the end of each block of rows, and one
// edited in place keeps its slots where a list laid out anew has others).
#include <cstdint>
#include <vector>

#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"

namespace hscell::dem::testing {

// Whether the grains of pair k overlap, by the contact test's own arithmetic (the same bits).
inline bool overlaps(const Particles& p, const NeighborList& nl, std::uint32_t k) {
  const std::uint32_t i = nl.owner()[k], j = nl.partner()[k];
  const double dx = p.x[i].x - p.x[j].x, dy = p.x[i].y - p.x[j].y, dz = p.x[i].z - p.x[j].z;
  const double radsum = p.radius[i] + p.radius[j];
  return dx * dx + dy * dy + dz * dz < radsum * radsum;
}

struct ListedPair {
  std::uint32_t owner, partner;
  std::uint8_t touching;
  std::vector<double> history;  // every component, bit for bit
  bool operator==(const ListedPair&) const = default;
};

inline std::vector<ListedPair> listed_pairs(const NeighborList& nl, std::size_t n) {
  std::vector<ListedPair> out;
  const std::size_t w = nl.history_width();
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      ListedPair q{static_cast<std::uint32_t>(i), nl.partner()[k], nl.touching()[k], {}};
      for (std::size_t c = 0; c < w; ++c) {
        const Vec3 h = nl.history()[w * k + c];
        q.history.insert(q.history.end(), {h.x, h.y, h.z});
      }
      out.push_back(q);
    }
  return out;
}

}  // namespace hscell::dem::testing
