#pragma once
// Cross-sections of a vertical granular column, reduced to what Janssen's balance needs: the
// length of wall that carries friction per unit cross-section area, U / A.
#include <string>

namespace hscell::continuum {

struct ColumnGeometry {
  double perimeter_over_area = 0.0;  // U / A, 1/d
  std::string description;
};

// Rectangular silo a x b, friction on all four walls: U / A = 2 (a + b) / (a b).
ColumnGeometry rectangular_column(double a, double b);

// Hele-Shaw slab of thickness w, friction on the front and rear walls only: U / A = 2 / w,
// so the Janssen length is l = w / (2 kappa mu_w).
ColumnGeometry hele_shaw_slab(double w);

// The same slab closed along x over `length` by `spacers` (1: the study's single spacer, the
// other side open; 2: a closed box) that also carry friction: U / A = (2 L + n w) / (w L).
ColumnGeometry hele_shaw_slab_with_spacers(double w, double length, int spacers);

}  // namespace hscell::continuum
