// hscell export-lammps: the scene as a LAMMPS data file and input script, for cross-checks and
// for running the same pile in both codes.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.hpp"
#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "dem/io/lammps_files.hpp"
#include "dem/io/scene_particles.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/scene_check.hpp"

namespace hscell::cli {
namespace {

namespace fs = std::filesystem;
using namespace hscell::dem;

struct ExportOptions {
  std::string scene_file;
  std::vector<std::string> sets;
  std::string out = "lammps";
  std::int64_t steps = 0;
  std::int64_t dump_every = 0;
};

int export_scene(const ExportOptions& o) {
  Scene s = load_scene_file(o.scene_file);
  for (const auto& a : o.sets) apply_override(s, a);
  for (const auto& w : validate_scene(s)) std::cerr << "hscell: warning: " << w << "\n";
  std::vector<ParticleSpec> particles = scene_particles(s);
  if (particles.empty())
    throw_input_error(o.scene_file, "no particles to export: give [[particle]] entries or particles.from (a pour's final.data)");
  LammpsRunSpec spec;
  spec.steps = o.steps;
  spec.dump_every = o.dump_every;
  LammpsExport ex = export_lammps(s, particles, spec);
  fs::create_directories(o.out);
  write_file_atomic(fs::path(o.out) / spec.data_file, ex.data);
  write_file_atomic(fs::path(o.out) / "in.lmp", ex.input);
  std::cout << "wrote " << (fs::path(o.out) / spec.data_file).string() << " and " << (fs::path(o.out) / "in.lmp").string()
            << " (" << particles.size() << " particles); run: cd " << o.out << " && lmp -in in.lmp\n";
  return 0;
}

}  // namespace

void add_export_lammps_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ExportOptions>();
  auto* sub = app.add_subcommand("export-lammps", "Write an equivalent LAMMPS data file and input script");
  sub->add_option("scene", opts->scene_file, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--set", opts->sets, "override a scene key: --set key=value (repeatable)");
  sub->add_option("--out", opts->out, "output folder (default: lammps)");
  sub->add_option("--steps", opts->steps, "steps to run (default: run.duration / run.dt)");
  sub->add_option("--dump-every", opts->dump_every, "steps between dumps (default: the last step only)");
  sub->callback([opts, &exit_code] { exit_code = export_scene(*opts); });
}

}  // namespace hscell::cli
