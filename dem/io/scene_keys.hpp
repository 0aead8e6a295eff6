#pragma once
// The one list of scene keys: the TOML loader, `--set`, the scene writer and "did you mean"
// all read it, so a key exists everywhere or nowhere.
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "dem/scene.hpp"

namespace hscell::dem {

using RealRef = double& (*)(Scene&);
using IntRef = std::int64_t& (*)(Scene&);
using TextRef = std::string& (*)(Scene&);
using BoolRef = bool& (*)(Scene&);
using Vec3Ref = Vec3& (*)(Scene&);
using IntListRef = std::vector<std::int64_t>& (*)(Scene&);
// A choice held by the scene as an enum: its index in the key's choices.
struct ChoiceRef {
  int (*get)(const Scene&);
  void (*set)(Scene&, int);
};

struct SceneKey {
  std::string_view name;  // dotted path, e.g. "cell.w"
  std::variant<RealRef, IntRef, TextRef, BoolRef, Vec3Ref, IntListRef, ChoiceRef> ref;
  std::string_view choices;  // "a|b": the values of a choice (in its enum's order) or of a text key
  std::string_view unit;     // in the units of docs/physics.md (d, m, g, t0 = sqrt(d/g)); "-": none
  std::string_view help;
};

// The index of `value` among "a|b|c" choices, or -1; the name at an index.
int choice_index(std::string_view choices, std::string_view value);
std::string_view choice_name(std::string_view choices, int index);

const std::vector<SceneKey>& scene_keys();
const SceneKey* find_scene_key(std::string_view name);
std::vector<std::string> scene_key_names();
// The value a key takes, as a user writes it: "number", "integer", "[x, y, z]", ...
std::string_view scene_key_type(const SceneKey& key);
// Names of the explicit-object arrays and their fields, for messages.
inline constexpr std::string_view kParticleFields[] = {"x", "v", "omega", "diameter", "mass", "fixed"};
inline constexpr std::string_view kPlaneFields[] = {"name", "point", "normal", "kn", "kt", "gamma_n", "gamma_t",
                                                     "mu", "mu_roll", "k_roll", "eta_roll"};

}  // namespace hscell::dem
