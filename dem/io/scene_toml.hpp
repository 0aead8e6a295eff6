#pragma once
// Scenes as TOML: load (with every unknown key, wrong type and bad value named by file and
// line), `--set key=value` overrides, and the resolved scene written back.
#include <filesystem>
#include <string>

#include "dem/scene.hpp"

namespace hscell::dem {

Scene load_scene_file(const std::filesystem::path& path);
Scene load_scene_text(const std::string& text, const std::string& source);
// "key=value", value in TOML syntax (bare words are taken as strings for text keys).
void apply_override(Scene& scene, const std::string& assignment);
// Every key, resolved, in a form load_scene_text reads back to the same scene.
std::string scene_to_toml(const Scene& scene);

}  // namespace hscell::dem
