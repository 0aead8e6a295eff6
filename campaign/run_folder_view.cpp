#include "campaign/run_folder_view.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "campaign/field_view.hpp"
#include "campaign/results.hpp"
#include "campaign/runner.hpp"
#include "common/atomic_file.hpp"

namespace hscell::campaign {

bool is_run_folder(const fs::path& dir) {
  return fs::is_regular_file(dir / "scene.toml") && fs::is_regular_file(dir / "batches.csv") &&
         !fs::exists(dir / "campaign.json");
}

fs::path run_folder_view(const fs::path& run, const fs::path& view) {
  std::ifstream in(run / "scene.toml", std::ios::binary);
  std::stringstream scene;
  scene << in.rdbuf();
  CampaignSpec spec;
  spec.name = "base";
  CaseJob job{CaseSpec{}, run, scene.str()};
  const Tables t = gather_tables(spec, {job});
  fs::create_directories(view);
  t.results.write_atomic(view / "results.csv");
  t.curves.write_atomic(view / "curves.csv");
  std::error_code ec;
  if (t.profiles.rows() > 0) t.profiles.write_atomic(view / "profiles.csv");
  else fs::remove(view / "profiles.csv", ec);
  write_field_view(run, view);
  write_file_atomic(view / "campaign.json", nlohmann::json{{"name", "base"}, {"run_folder", run.string()}}.dump(2) + "\n");
  return view;
}

}  // namespace hscell::campaign
