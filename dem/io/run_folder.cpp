#include "dem/io/run_folder.hpp"

#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "dem/io/checkpoint.hpp"
#include "dem/io/profile_output.hpp"

namespace hscell::dem {
namespace fs = std::filesystem;

const std::vector<std::string>& run_output_names() {
  static const std::vector<std::string> names = {"scene.toml", "batches.csv", "summary.json", kProfileFile,
                                                 "final.data", kCheckpointFile, std::string(kCheckpointFile) + ".refused",
                                                 "trajectory.csv", "walls.csv", "snapshots", "frames", "walls.vtp"};
  return names;
}

void prepare_fresh_run_folder(const fs::path& dir, const std::string& scene_text, bool overwrite) {
  std::vector<std::string> present;
  std::error_code ec;
  for (const std::string& name : run_output_names())
    if (fs::exists(dir / name, ec)) present.push_back(name);
  if (present.empty()) return;
  const fs::path scene = dir / "scene.toml";
  bool same_scene = false;
  if (fs::is_regular_file(scene, ec)) {
    std::ifstream in(scene, std::ios::binary);
    const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    same_scene = old == scene_text;
  }
  if (!same_scene && !overwrite) {
    std::string list;
    for (std::size_t i = 0; i < present.size() && i < 4; ++i) list += (i ? ", " : "") + present[i];
    if (present.size() > 4) list += ", ...";
    throw_input_error("--out " + dir.string(), "holds the files of another run (" + list +
                                                   "); give --overwrite to replace them, or another --out");
  }
  for (const std::string& name : present) fs::remove_all(dir / name);
}

void remove_orphan_temporaries(const fs::path& dir) {
  std::error_code ec;
  const std::string own = ".tmp." + std::to_string(::getpid());
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.rfind(".tmp.");
    if (at == std::string::npos || at == 0 || name.size() == at + 5) continue;
    if (name.find_first_not_of("0123456789", at + 5) != std::string::npos) continue;
    if (name.compare(at, std::string::npos, own) == 0) continue;
    fs::remove(e.path(), ec);
  }
}

bool run_is_complete(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  const auto it = j.is_object() ? j.find("complete") : j.end();
  return it != j.end() && it->is_boolean() && it->get<bool>();
}

}  // namespace hscell::dem
