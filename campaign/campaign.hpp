#pragma once
// A campaign: a base scene, sweep axes over scene keys (zipped within a [[sweep]] group,
// product across groups), seeds per point, scales (quick | medium | full) that adjust all of
// these, and what to compute after the runs (fits, continuum models, figures).
//
// File format (campaigns/README.md has the whole story):
//   name = "mu_w"                      # folder and figure-group name
//   base = "../scenes/study_w6.toml"   # relative to this file; none: the built-in default
//   seeds = 3                          # run.seed = 1..3, or a list: seeds = [11, 12]
//   figures = ["fig07", "fig08"]       # drawn after the runs ("all": every figure)
//   [set]                              # fixed overrides of the base scene
//   "pour.batch" = 500
//   [[sweep]]                          # one group: its keys are zipped (equal lengths)
//   "wall.mu" = [0.1, 0.3, 0.5]        # a list, or {from, to, step} / {from, to, count}
//   [[sweep]]                          # a second group: product with the first
//   "contact.mu" = {from = 0.1, to = 0.9, step = 0.4}
//   [scale.quick]                      # seeds, set (merged over [set]) and sweep (replaces)
//   seeds = 1
//   set = {"pour.grains" = 600}
//   [[fit]]   name, model, table (results | curves), x, y, yerr (optional)
//   [[model]] name, model (heap, slab, hydrostatic: hscell model M --from-run CASE), case (index, default 0), args (extra flags)
//   include = ["a.toml", "b.toml"]     # a campaign of campaigns, each in its own sub-folder
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hscell::campaign {

namespace fs = std::filesystem;

// One scene key and the value it takes, as TOML text ("0.3", "\"hertz\"", "[0, 0, -1]").
struct Assignment {
  std::string key;
  std::string value;
  std::string assignment() const { return key + "=" + value; }
};

// Axes that vary together: every key has the same number of values.
struct SweepGroup {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> values;  // values[key][i]
  std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
};

struct FitSpec {
  std::string name, model, table = "results", x, y, yerr;
};

struct ModelSpec {
  std::string name, model = "heap";
  std::size_t case_index = 0;
  std::vector<std::string> args;
};

struct CampaignSpec {
  std::string name;
  fs::path file;            // where it was read from
  fs::path base;            // base scene; empty: the built-in default
  std::string scale;        // the scale it was resolved for ("" when the file has none)
  std::vector<std::string> scales;  // scales the file defines
  std::vector<Assignment> set;
  std::vector<SweepGroup> sweep;
  std::vector<std::int64_t> seeds{1};
  std::vector<FitSpec> fits;
  std::vector<ModelSpec> models;
  std::vector<std::string> figures;  // may hold "all"
  std::vector<CampaignSpec> parts;   // include = [...]: each part runs in out/<part.name>/
};

// Reads a campaign file for one scale ("" or a name the file defines; a file without
// [scale.*] tables accepts any). Every problem is an InputError naming file, line and key.
// A campaign larger than max_cases is refused before its cases are built (a typo in a range's
// step would otherwise ask for millions); the loader's time grows linearly with the cases.
inline constexpr std::size_t kMaxCampaignCases = 100000;
CampaignSpec load_campaign(const fs::path& file, const std::string& scale, std::size_t max_cases = kMaxCampaignCases);
CampaignSpec parse_campaign(const std::string& text, const fs::path& file, const std::string& scale,
                            std::size_t max_cases = kMaxCampaignCases);

// One point of the sweep with one seed: what runs in one folder.
struct CaseSpec {
  std::size_t index = 0;        // position in the expansion
  std::size_t point = 0;        // sweep point (cases that differ only by seed share it)
  std::vector<Assignment> params;  // the swept keys at this point, in sweep order
  std::int64_t seed = 1;
  std::string folder;           // named from params and seed
};

// Every case: groups in order (the first group outermost), seeds innermost.
std::vector<CaseSpec> expand(const CampaignSpec& spec);

// "wall.mu-0.3_cell.w-6_seed-1": keys and values, characters outside [A-Za-z0-9.+-] as '_'.
std::string folder_name(const std::vector<Assignment>& params, std::int64_t seed);

// The resolved scene text the case runs (what its scene.toml must equal to count as done).
std::string case_scene_text(const CampaignSpec& spec, const CaseSpec& c);

}  // namespace hscell::campaign
