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

  // Where a grid's cells lie: the lower corner of cell (0, 0, 0) and 1 / the cells' width.
  // Two grids of the same lattice give every point inside both the same cell coordinates (the
  // counts only clamp, and a grid holds every point it was filled with: a pour's grid grows and
  // shrinks in height with the batch in the air, over the same cells).
  struct Lattice {
    Vec3 origin;
    double inverse_size = 0.0;
    bool operator==(const Lattice& o) const {
      return origin.x == o.origin.x && origin.y == o.origin.y && origin.z == o.origin.z && inverse_size == o.inverse_size;
    }
  };
  Lattice lattice() const { return {lo_, inv_size_}; }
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
