// hscell export-lammps: the scene as a LAMMPS data file and input script, for cross-checks and
// for running the same pile in both codes.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.hpp"
#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/csv_table.hpp"
#include "dem/io/lammps_files.hpp"
#include "dem/io/lammps_pour.hpp"
#include "dem/io/lammps_pour_measure.hpp"
#include "dem/io/pour_outputs.hpp"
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
  bool pour = false;
  std::string measure;  // a folder where lmp ran the --pour input
};

// The pour as LAMMPS runs it: in.lmp, bottom.data and one include file per batch.
int export_pour(const Scene& s, const ExportOptions& o) {
  const LammpsPourExport ex = export_lammps_pour(s);
  const fs::path out(o.out);
  fs::create_directories(out / "batches");
  write_file_atomic(out / "bottom.data", ex.bottom_data);
  for (std::size_t k = 0; k < ex.batches.size(); ++k)
    write_file_atomic(out / "batches" / ("batch_" + std::to_string(k + 1) + ".lmp"), ex.batches[k]);
  write_file_atomic(out / "in.lmp", ex.input);
  std::cout << "wrote " << (out / "in.lmp").string() << ", bottom.data and " << ex.batches.size()
            << " batches; run: cd " << o.out << " && lmp -in in.lmp; then: hscell export-lammps SCENE --measure " << o.out << "\n";
  return 0;
}

// hscell's batch table of a LAMMPS pour, from what its input wrote.
int measure_pour(const Scene& s, const ExportOptions& o) {
  const fs::path dir(o.measure);
  CsvTable table(batch_columns());
  const std::vector<BatchRecord> recs = measure_lammps_pour(dir, s);
  for (const BatchRecord& r : recs) table.add_row(batch_row(r));
  table.write_atomic(dir / "batches.csv");
  if (!recs.empty())
    std::printf("%zu batches measured -> %s: N = %zu, theta %.2f deg, kappa %.4f, kappa_fit %.4f, balance %.2e\n", recs.size(),
                (dir / "batches.csv").c_str(), recs.back().N, recs.back().shape.theta_deg, recs.back().stresses.kappa,
                recs.back().stresses_fit.kappa, recs.back().balance_residual);
  return 0;
}

int export_scene(const ExportOptions& o) {
  Scene s = load_scene_file(o.scene_file);
  for (const auto& a : o.sets) apply_override(s, a);
  for (const auto& w : validate_scene(s)) std::cerr << "hscell: warning: " << w << "\n";
  if (!o.measure.empty()) return measure_pour(s, o);
  if (o.pour) return export_pour(s, o);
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
  sub->add_flag("--pour", opts->pour, "the whole pour protocol (batches, settling, per-batch wall forces and dumps)");
  sub->add_option("--measure", opts->measure,
                  "a folder where lmp ran the --pour input: write its batches.csv as hscell measures a pour")
      ->check(CLI::ExistingDirectory);
  sub->callback([opts, &exit_code] { exit_code = export_scene(*opts); });
}

}  // namespace hscell::cli
