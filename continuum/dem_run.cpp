#include "continuum/dem_run.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <toml++/toml.h>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/toml_limits.hpp"

namespace hscell::continuum {
namespace {

std::optional<double> toml_number(const toml::table& t, std::string_view dotted) {
  return t.at_path(dotted).value<double>();
}

std::optional<double> json_number(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

double require_json(const nlohmann::json& j, const char* key, const std::filesystem::path& file) {
  auto v = json_number(j, key);
  if (!v) throw_input_error(file.string(), std::string("no number '") + key + "'");
  return *v;
}

}  // namespace

DemRun read_dem_run(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw_input_error(dir.string(), "no such run folder");
  DemRun run;
  run.dir = dir;

  const fs::path summary_path = dir / "summary.json";
  std::ifstream in(summary_path);
  if (!in) throw_input_error(summary_path.string(), "cannot read (is this an hscell run folder?)");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw_input_error(summary_path.string(), std::string("not valid JSON: ") + e.what());
  }

  // The cell is the scene's as run: hscell writes every key of it into the folder's scene.toml
  // (summary.json does not repeat it).
  std::optional<double> w, mu_w;
  const fs::path scene_path = dir / "scene.toml";
  if (!fs::exists(scene_path)) throw_input_error(scene_path.string(), "missing (is this an hscell run folder?)");
  try {
    const std::string text = read_input_file(scene_path, "scene file");
    check_toml_limits(text, scene_path.string());
    toml::table scene = toml::parse(text, scene_path.string());
    w = toml_number(scene, "cell.w");
    mu_w = toml_number(scene, "wall.mu");
  } catch (const toml::parse_error& e) {
    throw_input_error(scene_path.string(), std::string("not valid TOML: ") + std::string(e.description()));
  }
  if (!w) throw_input_error(scene_path.string(), "no number cell.w (the cell's thickness)");
  if (!mu_w) throw_input_error(scene_path.string(), "no number wall.mu (the wall friction)");
  run.w_source = "scene.toml cell.w";
  run.mu_w_source = "scene.toml wall.mu";
  run.w = *w;
  run.mu_w = *mu_w;
  run.theta_deg = require_json(summary, "theta_deg", summary_path);
  run.packing_fraction = require_json(summary, "packing_fraction", summary_path);
  run.kappa = require_json(summary, "kappa", summary_path);
  run.N = require_json(summary, "N", summary_path);

  const fs::path batches_path = dir / "batches.csv";
  if (!fs::exists(batches_path)) throw_input_error(batches_path.string(), "missing");
  run.batches = CsvTable::read(batches_path);
  run.batches.column_index("N");  // InputError naming the column if absent
  return run;
}

}  // namespace hscell::continuum
