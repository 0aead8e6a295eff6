#include "dem/pour/contact_clusters.hpp"

#include <numeric>

namespace hscell::dem {
namespace {

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

std::vector<std::uint8_t> largest_contact_cluster(const Particles& p, const NeighborList& nl) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed[i]) continue;
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      std::uint32_t j = nl.partner()[k];
      if (!nl.touching()[k] || p.fixed[j]) continue;
      std::uint32_t a = find(parent, static_cast<std::uint32_t>(i)), b = find(parent, j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::uint32_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (!p.fixed[i]) ++size[find(parent, static_cast<std::uint32_t>(i))];
  std::uint32_t best = 0, best_size = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (size[i] > best_size) best_size = size[i], best = static_cast<std::uint32_t>(i);
  std::vector<std::uint8_t> in(n, 0);
  if (best_size < 2) return in;
  for (std::size_t i = 0; i < n; ++i)
    if (!p.fixed[i] && find(parent, static_cast<std::uint32_t>(i)) == best) in[i] = 1;
  return in;
}

std::vector<std::uint32_t> grain_contacts(const Particles& p, const NeighborList& nl) {
  std::vector<std::uint32_t> count(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k)
      if (nl.touching()[k]) ++count[i], ++count[nl.partner()[k]];
  return count;
}

}  // namespace hscell::dem
