#pragma once
// A run folder as one run's: started fresh, it may hold only this run's files (the same scene
// run again) unless --overwrite; what an earlier run left there is cleared first, so a free
// run's trajectory.csv never stays beside a later pour's batches.csv.
#include <filesystem>
#include <string>
#include <vector>

namespace hscell::dem {

// Every file and folder `hscell run` writes in its run folder.
const std::vector<std::string>& run_output_names();

// Before a fresh run writes `scene_text` as DIR/scene.toml: throws InputError when DIR holds
// the outputs of a run of another scene and `overwrite` is false; then removes those outputs.
void prepare_fresh_run_folder(const std::filesystem::path& dir, const std::string& scene_text, bool overwrite);

// Removes "NAME.tmp.PID" files a killed process left behind (atomic writes that never got
// renamed). Call with the folder's lock held: no live writer can own them then.
void remove_orphan_temporaries(const std::filesystem::path& dir);

// Whether DIR/summary.json says the run there is complete.
bool run_is_complete(const std::filesystem::path& dir);

}  // namespace hscell::dem
