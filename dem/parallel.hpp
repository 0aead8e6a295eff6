#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hscell::dem {

// Below this many particles a loop runs on one thread: waking a team costs more than it saves.
constexpr std::size_t kParallelMin = 2048;

// Where part `part` of `parts` begins when items 0..n-1 are cut into runs of equal cost, item i
// costing 1 + offsets[i+1] - offsets[i] (offsets: n + 1 prefix sums of, e.g., its pairs). A
// static split by count is unbalanced in a pour: the deep, old grains have many contacts, a
// falling batch none.
inline std::size_t balanced_split(const std::vector<std::uint32_t>& offsets, std::size_t part, std::size_t parts) {
  if (offsets.size() < 2) return 0;
  const std::size_t n = offsets.size() - 1;
  if (part >= parts) return n;
  const std::uint64_t total = static_cast<std::uint64_t>(offsets[n]) + n;
  const std::uint64_t target = total * part / parts;
  // The first i whose cost before it, offsets[i] + i (strictly increasing), reaches the target.
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (static_cast<std::uint64_t>(offsets[mid]) + mid < target) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

}  // namespace hscell::dem
