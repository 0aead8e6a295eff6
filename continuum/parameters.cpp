#include "continuum/parameters.hpp"

#include <cmath>

#include "common/csv_table.hpp"
#include "common/input_error.hpp"

namespace hscell::continuum {
namespace {
[[noreturn]] void fail(const std::string& name, double value, const std::string& rule) {
  throw_input_error(name, "must be " + rule + ", got " + format_double(value));
}
}  // namespace

void require_positive(const std::string& name, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) fail(name, value, "> 0");
}

void require_non_negative(const std::string& name, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) fail(name, value, ">= 0");
}

void require_in_open_range(const std::string& name, double value, double lo, double hi) {
  if (!std::isfinite(value) || !(value > lo && value < hi))
    fail(name, value, "between " + format_double(lo) + " and " + format_double(hi) + " (exclusive)");
}

}  // namespace hscell::continuum
