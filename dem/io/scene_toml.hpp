#pragma once
// Scenes as TOML: load (with every unknown key, wrong type and bad value named by file and
// line), `--set key=value` overrides, and the resolved scene written back.
#include <cstdint>
#include <filesystem>
#include <string>

#include "dem/io/scene_keys.hpp"
#include "dem/scene.hpp"

namespace hscell::dem {

Scene load_scene_file(const std::filesystem::path& path);
Scene load_scene_text(const std::string& text, const std::string& source);
// "key=value", value in TOML syntax (bare words are taken as strings for text keys).
void apply_override(Scene& scene, const std::string& assignment);
// Every key, resolved, in a form load_scene_text reads back to the same scene.
std::string scene_to_toml(const Scene& scene);
// FNV-1a 64 of scene_to_toml: what checkpoints and summaries name the scene by.
std::uint64_t scene_hash(const Scene& s);
// One key's value in the scene as TOML writes it ("0.5", "[0.0, 0.0, -1.0]", "\"pour\"").
std::string scene_key_value_text(const SceneKey& key, const Scene& scene);

}  // namespace hscell::dem
