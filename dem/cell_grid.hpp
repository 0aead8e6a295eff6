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

  // What a particle's cell depends on: the lower corner of cell (0, 0, 0), 1 / the cells' width
  // and their counts (coords clamps to them). Two grids of the same shape put a point in the
  // same cell.
  struct Shape {
    Vec3 origin;
    double inverse_size = 0.0;
    int cells[3] = {0, 0, 0};
    // The same cell coordinates for every point inside both grids: the counts only clamp, and
    // a grid holds every point it was filled with (a pour's grid grows and shrinks in height
    // with the batch in the air, over the same cells).
    bool places_alike(const Shape& o) const {
      return origin.x == o.origin.x && origin.y == o.origin.y && origin.z == o.origin.z && inverse_size == o.inverse_size;
    }
  };
  Shape shape() const { return {lo_, inv_size_, {n_[0], n_[1], n_[2]}}; }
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
};

}  // namespace hscell::dem
