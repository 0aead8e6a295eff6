#include "common/did_you_mean.hpp"
#include "common/input_error.hpp"
#include "fitting/models.hpp"

namespace hscell::fitting {

std::vector<std::string> model_names() { return {"janssen", "janssen-sqrt", "hydrostatic", "exponential", "courrech"}; }

Model model_by_name(const std::string& name) {
  if (name == "janssen") return janssen();
  if (name == "janssen-sqrt") return janssen_sqrt();
  if (name == "hydrostatic") return hydrostatic();
  if (name == "exponential") return exponential();
  if (name == "courrech") return courrech();
  std::string list;
  for (const auto& n : model_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown model '" + name + "'" + did_you_mean(name, model_names()) + "; models are: " + list);
}

}  // namespace hscell::fitting
