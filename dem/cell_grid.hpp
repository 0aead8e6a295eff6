#pragma once
// A uniform grid of cubic cells over the particles' bounding box, filled by counting sort.
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace hscell::dem {

class CellGrid {
 public:
  // Cells at least `cell_size` wide; the grid is coarsened when it would have far more cells
  // than particles (a stray grain far away must not cost memory).
  void fill(const std::vector<Vec3>& x, double cell_size);

  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  std::size_t cell_of(Vec3 p) const;
  void coords(Vec3 p, int c[3]) const;
  std::size_t index(int cx, int cy, int cz) const {
    return (static_cast<std::size_t>(cz) * n_[1] + cy) * n_[0] + cx;
  }
  // Particles of cell c are members()[start(c) .. start(c+1)), in increasing index order.
  std::uint32_t start(std::size_t c) const { return start_[c]; }
  const std::vector<std::uint32_t>& members() const { return members_; }

 private:
  Vec3 lo_;
  double inv_size_ = 1.0;
  int n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_, members_;
  std::vector<std::uint32_t> cell_;  // scratch of fill: each particle's cell
};

}  // namespace hscell::dem
