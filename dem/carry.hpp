#pragma once
// Per-pair arrays carried from one neighbour list to the next by each new pair's index in the
// old list. Most pairs of a partial rebuild keep their neighbours in both lists (the rows of
// unmoved grains, end to end), so the copy goes by runs of consecutive old indices, each a
// memcpy, instead of one gather per pair.
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "dem/parallel.hpp"

namespace hscell::dem {

// dst[w k + c] = src[w from[k] + c] for k < n, c < w, where from[k] < src_pairs; zero elsewhere
// (a pair that is new, or kept from nothing: from[k] beyond the old list).
template <class T>
void copy_carried(const std::uint32_t* from, std::size_t n, const T* src, std::size_t src_pairs, T* dst, std::size_t w) {
  static_assert(std::is_trivially_copyable_v<T>);
  parallel_team(n, [&](std::size_t me, std::size_t team) {
    const std::size_t lo = n * me / team, hi = n * (me + 1) / team;
    for (std::size_t k = lo; k < hi;) {
      const std::uint32_t o = from[k];
      if (o >= src_pairs) {
        for (std::size_t c = 0; c < w; ++c) dst[w * k + c] = T{};
        ++k;
        continue;
      }
      std::size_t run = 1;
      while (k + run < hi && from[k + run] == o + run && o + run < src_pairs) ++run;
      std::memcpy(dst + w * k, src + w * static_cast<std::size_t>(o), run * w * sizeof(T));
      k += run;
    }
  });
}

}  // namespace hscell::dem
