#include "fitting/model.hpp"

#include <stdexcept>

namespace hscell::fitting {

bool Bound::contains(double p) const {
  bool above = closed_lower ? p >= lower : p > lower;
  return above && p < upper;
}

std::size_t Model::index_of(const std::string& parameter) const {
  for (std::size_t j = 0; j < parameters.size(); ++j)
    if (parameters[j] == parameter) return j;
  throw std::out_of_range("model " + name + " has no parameter '" + parameter + "'");
}

}  // namespace hscell::fitting
