#pragma once
// What a run's outputs are traced by: the hscell version and git commit that made them and the
// hash of the scene they were made from (the same hash the checkpoint carries), so a figure can
// be followed back to the code and the input. Kept apart from the summary's measurements.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "dem/scene.hpp"

namespace hscell::dem {

// {"hscell_version", "git_commit", "scene_hash"}: summary.json carries these fields.
nlohmann::json provenance_fields(const Scene& s);
// One comment line for a CSV table ("# hscell 0.1.0, commit ..., scene fnv1a64:..."), which
// hscell's own reader, gnuplot and pandas (comment="#") skip.
std::string provenance_comment(const Scene& s);
// The scene's hash as text: FNV-1a 64 of its resolved TOML (scene_to_toml), in hex.
std::string scene_hash_text(const Scene& s);

}  // namespace hscell::dem
