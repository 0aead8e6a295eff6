#pragma once
// The contact models a scene can choose, and the one place that turns the choice into an
// evaluator type: a new model is its header and a line here (and in kContactModelNames).
#include <string_view>

#include "dem/contact/hertz.hpp"
#include "dem/contact/hooke.hpp"
#include "dem/contact/rolling_epsd.hpp"

namespace hscell::dem {

enum class ContactModel { hooke, hertz };
// The scene key's choices, in the enum's order.
inline constexpr std::string_view kContactModelNames = "hooke|hertz";

// Calls f.template operator()<E>() with E the evaluator of `model`, with rolling resistance on
// top when `rolling`. Everything that depends on the law (kernels, energies, time-step bounds,
// LAMMPS style lines) is reached through here, chosen once per run.
template <class F>
decltype(auto) with_evaluator(ContactModel model, bool rolling, F&& f) {
  if (model == ContactModel::hertz)
    return rolling ? f.template operator()<EpsdRolling<Hertz>>() : f.template operator()<Hertz>();
  return rolling ? f.template operator()<EpsdRolling<Hooke>>() : f.template operator()<Hooke>();
}

}  // namespace hscell::dem
