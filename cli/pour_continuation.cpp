#include "cli/pour_continuation.hpp"

#include "common/input_error.hpp"

namespace hscell::cli {

bool asks_to_continue(const std::vector<std::string>& sets) {
  for (const std::string& a : sets) {
    const std::string key = a.substr(0, a.find('='));
    if (key != "pour.grains")
      throw_input_error("--set " + a, "with --resume only pour.grains may be set (to continue a pour to more grains); "
                                      "every other key is the run folder's scene.toml");
  }
  return !sets.empty();
}

void check_continuation(const dem::Scene& was, const dem::Scene& to) {
  const auto N = was.pour.grains, M = to.pour.grains, batch = was.pour.batch;
  if (was.protocol != dem::Protocol::pour) throw_input_error("pour.grains", "continues a pour; this folder holds a free run");
  if (M <= N)
    throw_input_error("pour.grains", "= " + std::to_string(M) + " would not continue the pour of " + std::to_string(N) +
                                         " grains in this folder: give more grains than it has");
  if (N % batch != 0)
    throw_input_error("pour.grains", "the pour in this folder (" + std::to_string(N) + " grains in batches of " +
                                         std::to_string(batch) + ") ended with a batch of " + std::to_string(N % batch) +
                                         " grains, where a pour of " + std::to_string(M) + " pours " +
                                         std::to_string(batch) + ": continued, it would not be that pour");
  if (was.pour.interval > 0)
    throw_input_error("pour.grains", "a continuous pour (pour.interval > 0) lets its last batch settle longer than the "
                                     "others: continued, it would not be a pour of " + std::to_string(M));
}

}  // namespace hscell::cli
