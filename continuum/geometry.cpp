#include "continuum/geometry.hpp"

#include "common/csv_table.hpp"
#include "common/input_error.hpp"
#include "continuum/parameters.hpp"

namespace hscell::continuum {

ColumnGeometry rectangular_column(double a, double b) {
  require_positive("a", a);
  require_positive("b", b);
  return {2.0 * (a + b) / (a * b), "rectangular column " + format_double(a) + " x " + format_double(b)};
}

ColumnGeometry hele_shaw_slab(double w) {
  require_positive("w", w);
  return {2.0 / w, "Hele-Shaw slab w = " + format_double(w)};
}

ColumnGeometry hele_shaw_slab_with_spacers(double w, double length, int spacers) {
  require_positive("w", w);
  require_positive("length", length);
  if (spacers < 0 || spacers > 2)
    throw_input_error("spacers", "must be 0, 1 or 2, got " + std::to_string(spacers));
  return {(2.0 * length + spacers * w) / (w * length),
          "Hele-Shaw slab w = " + format_double(w) + ", length " + format_double(length) + ", " +
              std::to_string(spacers) + " spacer wall(s)"};
}

}  // namespace hscell::continuum
