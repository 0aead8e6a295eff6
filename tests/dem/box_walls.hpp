#pragma once
// An open-topped box for small test worlds: floor z = 0, front y = 0, rear y = Ly, left x = 0,
// right x = Lx, all with the wall parameters `wp`.
#include <cmath>
#include <vector>

#include "dem/wall.hpp"

namespace hscell::dem::testing {

inline std::vector<Wall> open_box(double Lx, double Ly, const ContactParams& wp = {}) {
  return {{"bottom", {0, 0, 0}, {0, 0, 1}, INFINITY, wp},
          {"front", {0, 0, 0}, {0, 1, 0}, INFINITY, wp},
          {"rear", {0, Ly, 0}, {0, -1, 0}, INFINITY, wp},
          {"left", {0, 0, 0}, {1, 0, 0}, INFINITY, wp},
          {"right", {Lx, 0, 0}, {-1, 0, 0}, INFINITY, wp}};
}

}  // namespace hscell::dem::testing
