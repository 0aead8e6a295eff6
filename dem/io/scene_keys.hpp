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

struct SceneKey {
  std::string_view name;  // dotted path, e.g. "cell.w"
  std::variant<RealRef, IntRef, TextRef, BoolRef, Vec3Ref, IntListRef> ref;
  std::string_view choices;  // "a|b" for text keys with a fixed set of values, else empty
  std::string_view unit;     // in the units of docs/physics.md (d, m, g, t0 = sqrt(d/g)); "-": none
  std::string_view help;
};

const std::vector<SceneKey>& scene_keys();
const SceneKey* find_scene_key(std::string_view name);
std::vector<std::string> scene_key_names();
// The value a key takes, as a user writes it: "number", "integer", "[x, y, z]", ...
std::string_view scene_key_type(const SceneKey& key);
// Names of the explicit-object arrays and their fields, for messages.
inline constexpr std::string_view kParticleFields[] = {"x", "v", "omega", "diameter", "mass", "fixed"};
inline constexpr std::string_view kPlaneFields[] = {"name", "point", "normal"};

}  // namespace hscell::dem
