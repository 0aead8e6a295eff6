// hscell keys: every scene key with its type, default, unit and meaning, printed from the one
// key table (dem/io/scene_keys.cpp), so the list a user reads cannot drift from what is read.
#include <algorithm>
#include <cstdio>
#include <string>

#include "cli/commands.hpp"
#include "dem/io/scene_keys.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/scene_check.hpp"

namespace hscell::cli {
namespace {

using namespace hscell::dem;

std::string type_of(const SceneKey& k) {
  return k.choices.empty() ? std::string(scene_key_type(k)) : std::string(k.choices);
}

int print_keys() {
  Scene defaults;
  resolve_defaults(defaults);
  std::size_t wk = 3, wt = 4, wd = 7, wu = 4;
  for (const SceneKey& k : scene_keys()) {
    wk = std::max(wk, k.name.size());
    wt = std::max(wt, type_of(k).size());
    wd = std::max(wd, scene_key_value_text(k, defaults).size());
    wu = std::max(wu, k.unit.size());
  }
  auto line = [&](const std::string& a, const std::string& b, const std::string& c, const std::string& d,
                  const std::string& e) {
    std::printf("%-*s  %-*s  %-*s  %-*s  %s\n", static_cast<int>(wk), a.c_str(), static_cast<int>(wt), b.c_str(),
                static_cast<int>(wd), c.c_str(), static_cast<int>(wu), d.c_str(), e.c_str());
  };
  line("key", "type", "default", "unit", "meaning");
  for (const SceneKey& k : scene_keys())
    line(std::string(k.name), type_of(k), scene_key_value_text(k, defaults), std::string(k.unit), std::string(k.help));
  std::printf(
      "\nUnits: d grain diameter, m grain mass, g gravity, t0 = sqrt(d/g) (docs/physics.md). contact.kt and wall.kt "
      "default to 2/7 of their kn.\n"
      "[[particle]] tables (free runs) take x, v, omega ([x, y, z]), diameter, mass (numbers) and fixed (true|false);\n"
      "[[plane]] tables take name, point and normal (a wall through point, normal pointing into the grains).\n");
  return 0;
}

}  // namespace

void add_keys_command(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("keys", "List every scene key with its type, default, unit and meaning");
  sub->callback([&exit_code] { exit_code = print_keys(); });
}

}  // namespace hscell::cli
