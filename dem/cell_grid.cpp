#include "dem/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hscell::dem {

void CellGrid::fill(const std::vector<Vec3>& x, double cell_size) {
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const Vec3& p : x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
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
  start_.assign(ncell + 1, 0);
  std::vector<std::uint32_t> cell(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    cell[i] = static_cast<std::uint32_t>(cell_of(x[i]));
    ++start_[cell[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  members_.resize(x.size());
  std::vector<std::uint32_t> fill = start_;
  for (std::size_t i = 0; i < x.size(); ++i) members_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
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
