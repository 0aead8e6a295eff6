#include "dem/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dem/parallel.hpp"

namespace hscell::dem {

void CellGrid::fill(const std::vector<Vec3>& x, double cell_size) {
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  // The box and each particle's cell on a team (a neighbour build makes a grid each time);
  // minima and maxima are the same in any order.
  const std::size_t teams = static_cast<std::size_t>(std::max(omp_get_max_threads(), 1));
  std::vector<Vec3> part_lo(teams, lo), part_hi(teams, hi);
  parallel_team(x.size(), [&](std::size_t me, std::size_t team) {
    Vec3 l = lo, h = hi;
    for (std::size_t i = x.size() * me / team, e = x.size() * (me + 1) / team; i < e; ++i) {
      const Vec3& p = x[i];
      l = {std::min(l.x, p.x), std::min(l.y, p.y), std::min(l.z, p.z)};
      h = {std::max(h.x, p.x), std::max(h.y, p.y), std::max(h.z, p.z)};
    }
    part_lo[me] = l, part_hi[me] = h;
  });
  for (std::size_t t = 0; t < teams; ++t) {
    lo = {std::min(lo.x, part_lo[t].x), std::min(lo.y, part_lo[t].y), std::min(lo.z, part_lo[t].z)};
    hi = {std::max(hi.x, part_hi[t].x), std::max(hi.y, part_hi[t].y), std::max(hi.z, part_hi[t].z)};
  }
  if (x.empty()) lo = hi = {};
  lo_ = lo;
  double size = cell_size;
  const double max_cells = 4.0 * static_cast<double>(x.size()) + 64.0;
  for (;;) {
    for (int d = 0; d < 3; ++d) {
      double ext = (d == 0 ? hi.x - lo.x : d == 1 ? hi.y - lo.y : hi.z - lo.z);
      // Capped before the cast: a huge or non-finite extent must not overflow an int; the loop
      // then coarsens the cells.
      const double cells = std::isfinite(ext) ? std::floor(ext / size) + 1.0 : 1.0;
      n_[d] = std::max(1, static_cast<int>(std::min(cells, max_cells + 1.0)));
    }
    if (static_cast<double>(n_[0]) * n_[1] * n_[2] <= max_cells) break;
    size *= 1.5;
  }
  inv_size_ = 1.0 / size;

  const std::size_t ncell = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  cell_.resize(x.size());
  parallel_for(x.size(), [&](std::size_t i) { cell_[i] = static_cast<std::uint32_t>(cell_of(x[i])); });
  // Counted into [c + 2] and summed, [c + 1] is where cell c's members begin; placing each at
  // [c + 1]++ leaves [c] where they begin, for every c.
  start_.assign(ncell + 2, 0);
  for (std::size_t i = 0; i < x.size(); ++i) ++start_[cell_[i] + 2];
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 2] += start_[c + 1];
  members_.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) members_[start_[cell_[i] + 1]++] = static_cast<std::uint32_t>(i);
  start_.pop_back();
}

void CellGrid::coords(Vec3 p, int c[3]) const {
  c[0] = std::clamp(static_cast<int>((p.x - lo_.x) * inv_size_), 0, n_[0] - 1);
  c[1] = std::clamp(static_cast<int>((p.y - lo_.y) * inv_size_), 0, n_[1] - 1);
  c[2] = std::clamp(static_cast<int>((p.z - lo_.z) * inv_size_), 0, n_[2] - 1);
}

std::size_t CellGrid::cell_of(Vec3 p) const {
  int c[3];
  coords(p, c);
  return index(c[0], c[1], c[2]);
}

}  // namespace hscell::dem
