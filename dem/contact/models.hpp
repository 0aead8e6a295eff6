#pragma once
// The contact models a scene can choose, and the one place that turns the choice into an
// evaluator type: a new model is its header and a line here (and in kContactModelNames).
#include <stdexcept>
#include <string_view>

#include "dem/contact/hertz.hpp"
#include "dem/contact/hooke.hpp"

namespace hscell::dem {

enum class ContactModel { hooke, hertz };
// The scene key's choices, in the enum's order.
inline constexpr std::string_view kContactModelNames = "hooke|hertz";

// Calls f.template operator()<E>() with E the evaluator of `model` (rolling resistance is not
// there yet: `rolling` must be false). Everything that depends on the law (kernels, energies, time-step bounds,
// LAMMPS style lines) is reached through here, chosen once per run.
template <class F>
decltype(auto) with_evaluator(ContactModel model, bool rolling, F&& f) {
  if (rolling) throw std::invalid_argument("no contact model has rolling resistance yet");
  if (model == ContactModel::hertz) return f.template operator()<Hertz>();
  return f.template operator()<Hooke>();
}

}  // namespace hscell::dem
