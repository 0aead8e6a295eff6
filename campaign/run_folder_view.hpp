#pragma once
// One run's folder seen as a campaign group: `hscell plot FIG --data runs/x` draws every figure
// that one pour has the data for (the base group's), from tables in the campaign's format made
// from its batches.csv, summary.json and profile.csv (one point, one seed, errors zero), and
// its last fields/ CSV as fields.dat for the fields figure (field_view.hpp).
#include <filesystem>

namespace hscell::campaign {

namespace fs = std::filesystem;

// A run folder (scene.toml and batches.csv), not a campaign's (campaign.json).
bool is_run_folder(const fs::path& dir);
// Writes results.csv, curves.csv, profiles.csv (when the run has a profile) and a
// campaign.json naming the group "base" into `view`, and returns it. A run that is not complete
// gives header-only tables, which the figure driver treats as no data.
// The side views' files (side_view.hpp) are not made here: only the side and movie figures
// read them, and the figure driver makes them when those are asked for.
fs::path run_folder_view(const fs::path& run, const fs::path& view);

}  // namespace hscell::campaign
