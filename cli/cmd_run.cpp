// hscell run: one scene, from a file or the built-in default, with overrides; writes the run
// folder of the contract (docs/outputs.md) and prints a short table of results.
#include <omp.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "cli/pour_continuation.hpp"
#include "common/atomic_file.hpp"
#include "common/folder_lock.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/parent_watch.hpp"
#include "common/progress.hpp"
#include "dem/io/checkpoint.hpp"
#include "dem/io/frame_series.hpp"
#include "dem/io/free_run.hpp"
#include "dem/io/pour_run.hpp"
#include "dem/io/provenance.hpp"
#include "dem/io/run_folder.hpp"
#include "dem/io/scene_particles.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/io/snapshots.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/run_cost.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"

namespace hscell::cli {
namespace {

namespace fs = std::filesystem;
using namespace hscell::dem;

// Set by SIGINT, SIGTERM and SIGHUP (a closed terminal or ssh session); the run stops after the
// current step and writes what it has. A signal handler can only reach a static object.
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

struct RunOptions {
  std::string resume_dir;
  bool or_restart = false;
  double checkpoint_seconds = 120.0;
  std::string scene_file;
  std::string out;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false;
  bool force = false;
  bool overwrite = false;
};

// Whether a scene text sets no key at all (empty, blank or comments only).
bool sets_no_key(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') return false;
  }
  return true;
}

Scene resolve_scene(const RunOptions& o) {
  Scene s = o.scene_file.empty() ? Scene{} : load_scene_file(o.scene_file);
  // An empty file is a legal scene, but more often a mistake than a wish for the default pour.
  if (!o.scene_file.empty() && sets_no_key(read_input_file(o.scene_file, "scene file")))
    std::cerr << "hscell: note: " << o.scene_file << " sets no key: running the built-in default scene (a pour of "
              << s.pour.grains << " grains)\n";
  resolve_defaults(s);
  for (const auto& a : o.sets) apply_override(s, a);
  for (const auto& w : validate_scene(s)) std::cerr << "hscell: warning: " << w << "\n";
  return s;
}

void print_pour_table(const BatchRecord& r, const nlohmann::json& engine) {
  std::printf("\n%-22s %12s\n", "quantity", "value");
  auto row = [](const char* name, double v) { std::printf("%-22s %12.5g\n", name, v); };
  row("N", static_cast<double>(r.N));
  row("L", r.shape.L);
  row("H", r.shape.H);
  std::printf("%-22s %12.5g +- %.2g\n", "theta_deg", r.shape.theta_deg, r.shape.theta_err_deg);
  row("F_b", r.forces.F_b);
  row("F_v", r.forces.F_v());
  row("F_s", r.forces.F_s);
  row("wall_friction_z", r.forces.wall_friction_z);
  row("weight", r.weight);
  std::printf("%-22s %12.3e\n", "balance_residual", r.balance_residual);
  row("sigma_b", r.stresses.sigma_b);
  row("sigma_v", r.stresses.sigma_v);
  row("sigma_s", r.stresses.sigma_s);
  row("kappa", r.stresses.kappa);
  row("H_fit", r.line.H_fit);
  row("L_fit", r.line.L_fit);
  row("kappa_fit", r.stresses_fit.kappa);
  row("packing_fraction", r.packing_fraction);
  row("grains_lost", static_cast<double>(r.grains_lost()));
  if (r.asleep > 0) row("asleep", static_cast<double>(r.asleep));
  row("wall_time_s", engine.value("wall_time_s", 0.0));
  row("ns_per_particle_step", engine.value("ns_per_particle_step", 0.0));
}

// A pour whose grains went off the plate's end or were removed as rollers beyond
// pour.max_lost_share is not the pile asked for: exit 1 with the numbers and the likely cause.
// The outputs stay, for a look at what happened.
bool lost_too_many(const BatchRecord& r, const Scene& s, const fs::path& dir) {
  const std::size_t lost = r.grains_lost();
  const double poured = static_cast<double>(r.N) + static_cast<double>(lost);
  if (poured <= 0 || static_cast<double>(lost) <= s.pour.max_lost_share * poured) return false;
  std::fprintf(stderr,
               "hscell: error: the pour lost %zu of its %.0f grains (%.0f%%, more than pour.max_lost_share = %g): %zu left "
               "the end of the plate (cell.length = %g), %zu lone rollers were removed beyond the foot; %s. "
               "The outputs in %s are kept.\n",
               lost, poured, 100.0 * static_cast<double>(lost) / poured, s.pour.max_lost_share, r.grains_off_plate,
               s.cell.length, r.rollers_removed,
               r.grains_off_plate >= r.rollers_removed ? "make the cell longer or pour fewer grains"
                                                       : "a flat plate lets rolling grains escape: use pour.rough_bottom = true",
               dir.c_str());
  return true;
}

// Whether the folder's checkpoint is one this run can continue from: loaded into a scratch world,
// and for a free run its streamed outputs as long as it says. `why` says what is wrong if not.
bool usable_checkpoint(const fs::path& dir, const Scene& s, const std::vector<ParticleSpec>& particles,
                       std::string& why) {
  const fs::path ck = dir / kCheckpointFile;
  try {
    World scratch = make_world(s, particles);
    if (s.protocol == Protocol::free) {
      FreeProtocol free(s);
      check_free_run_outputs(s, dir, read_checkpoint(ck, s, scratch, free));
    } else {
      PourProtocol pour(s);
      read_checkpoint(ck, s, scratch, pour);
    }
    return true;
  } catch (const InputError& e) {
    why = e.what();
    return false;
  }
}

// What --resume, --or-restart, --overwrite and --set pour.grains allow together.
void check_resume_options(const RunOptions& o, bool resuming, bool continuing) {
  if (o.or_restart && !resuming) throw_input_error("--or-restart", "goes with --resume DIR");
  if (resuming && o.overwrite) throw_input_error("--overwrite", "starts a run afresh: it does not go with --resume");
  if (resuming && (!o.scene_file.empty() || !o.out.empty()))
    throw_input_error("--resume", "continues a run folder as it is: give no scene or --out with it (--set only pour.grains)");
  if (continuing && o.or_restart) throw_input_error("--or-restart", "does not go with --set pour.grains (a continuation)");
  if (resuming && !fs::exists(fs::path(o.resume_dir) / "scene.toml"))
    throw_input_error("--resume " + o.resume_dir, "not a run folder (no scene.toml)");
}

// The scene of the run: the scene file, or the run folder's own scene.toml when resuming, with --set.
Scene scene_of_run(const RunOptions& o, bool resuming, bool continuing) {
  RunOptions so = o;
  if (resuming) so.scene_file = (fs::path(o.resume_dir) / "scene.toml").string();
  Scene s = resolve_scene(so);
  if (continuing) {
    Scene was = load_scene_file(so.scene_file);  // validated when it ran: its warnings are said
    resolve_defaults(was);
    check_continuation(was, s);
  }
  if (!s.particles_from.empty()) s.particles_from = fs::absolute(s.particles_from).string();
  return s;
}

fs::path run_folder_of(const RunOptions& o, bool resuming) {
  fs::path dir = resuming      ? fs::path(o.resume_dir)
                 : o.out.empty() ? fs::path("runs") / (o.scene_file.empty() ? "default" : fs::path(o.scene_file).stem())
                                 : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw_input_error("--out " + dir.string(), "cannot create the folder: " + ec.message());
  return dir;
}

// --or-restart: a checkpoint this run cannot continue from is set aside, and the run starts again.
void set_aside_unusable_checkpoint(const fs::path& dir, const Scene& s, const std::vector<ParticleSpec>& particles) {
  if (!fs::exists(dir / kCheckpointFile)) return;
  std::string why;
  if (usable_checkpoint(dir, s, particles, why)) return;
  const fs::path aside = dir / (std::string(kCheckpointFile) + ".refused");
  fs::rename(dir / kCheckpointFile, aside);
  std::cerr << "hscell: warning: " << why << "; set aside as " << aside.string() << ", starting the run again\n";
}

int run_free_scene(World& world, const Scene& s, const fs::path& dir, const RunOptions& o, bool resuming, Progress& progress) {
  const bool from_checkpoint = resuming && fs::exists(dir / kCheckpointFile);
  if (resuming && !from_checkpoint) std::cerr << "hscell: no checkpoint in " << dir.string() << ": starting the run again\n";
  if (writes_frames(s)) write_walls_file(dir, s, world);
  nlohmann::json j = run_free(world, s, dir, g_stop, progress, {o.checkpoint_seconds, from_checkpoint});
  // The state it ended in, as a pour leaves its pile: for a next scene (particles.from) or LAMMPS.
  write_data_snapshot(dir / "final.data", world);
  if (from_checkpoint) std::cerr << "hscell: resumed " << dir.string() << "\n";
  std::printf("free run: %zu particles, %llu steps, t = %g, %.1f ns per particle-step -> %s\n", world.particles().size(),
              static_cast<unsigned long long>(world.steps()), world.time(), j.value("ns_per_particle_step", 0.0),
              dir.c_str());
  return g_stop ? 130 : 0;
}

int run_pour_scene(World& world, const Scene& s, const fs::path& dir, const RunOptions& o, bool resuming, bool continuing,
                   Progress& progress) {
  const PourRunResult r = run_pour_in_folder(world, s, dir, g_stop, progress, {o.checkpoint_seconds, resuming, continuing});
  if (r.already_complete) return 0;
  if (!r.complete) std::cerr << "hscell: interrupted; " << dir.string() << " holds the batches measured so far\n";
  if (r.last) {
    print_pour_table(*r.last, r.engine);
    std::printf("\noutputs in %s\n", dir.c_str());
    if (r.complete && lost_too_many(*r.last, s, dir)) return 1;
  }
  return r.complete ? 0 : 130;
}

int run_scene(const RunOptions& o) {
  if (!end_with_parent_if_asked()) {
    std::cerr << "hscell: the campaign that started this run has ended; not starting\n";
    return 1;
  }
  const bool resuming = !o.resume_dir.empty();
  // --resume DIR --set pour.grains=M: the pour in DIR continued to M grains (pour_continuation.hpp).
  const bool continuing = resuming && asks_to_continue(o.sets);
  check_resume_options(o, resuming, continuing);
  const Scene s = scene_of_run(o, resuming, continuing);
  const std::vector<ParticleSpec> particles = scene_particles(s);
  check_run_cost(s, particles.size() - s.particles.size(), o.force);
  const fs::path dir = run_folder_of(o, resuming);
  // Before the lock is taken: whoever sees it held may stop this run, and the stop must find
  // the handler (a campaign stopped at once by SIGHUP left a case without its checkpoint).
  g_stop = false;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);
  // Held until the process ends: no second run writes into this folder meanwhile.
  const FolderLock lock(dir, resuming ? "--resume" : "--out");
  remove_orphan_temporaries(dir);
  if (!resuming) {
    const std::string scene_text = scene_to_toml(s);
    prepare_fresh_run_folder(dir, scene_text, o.overwrite);
    write_file_atomic(dir / "scene.toml", scene_text);
  }
  if (o.threads > 0) omp_set_num_threads(o.threads);
  if (resuming && o.or_restart) set_aside_unusable_checkpoint(dir, s, particles);
  Progress progress(Progress::detect(o.quiet));
  World world = make_world(s, particles);
  if (s.protocol == Protocol::free) return run_free_scene(world, s, dir, o, resuming, progress);
  return run_pour_scene(world, s, dir, o, resuming, continuing, progress);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand("run", "Run a scene (default: the built-in pour) and write its outputs");
  sub->add_option("scene", opts->scene_file, "scene file (TOML); none: the built-in default pour");
  sub->add_option("--resume", opts->resume_dir, "continue the interrupted run in this folder from its checkpoint; with --set pour.grains=M, "
                  "continue its pour to M grains");
  sub->add_flag("--or-restart", opts->or_restart,
                "with --resume: a checkpoint that cannot be used (another version or scene, damaged) is set aside "
                "and the run starts again, instead of exit 2");
  sub->add_option("--checkpoint-every", opts->checkpoint_seconds,
                  "seconds of wall time between checkpoints (a pour writes one after every batch too, a free run at every tenth of its duration)")
      ->check(above_zero("a number of seconds"));
  sub->add_option("--out", opts->out, "output folder (default runs/<scene name>)");
  sub->add_option("--set", opts->sets, "override a scene key: --set key=value (repeatable)");
  sub->add_option("--threads", opts->threads, "OpenMP threads (default: all cores)")->check(at_least_one("threads"));
  sub->add_flag("--force", opts->force,
                "run a scene past the soft cost limits (particles, batch size, time steps); never past the machine's memory");
  sub->add_flag("--overwrite", opts->overwrite,
                "start afresh in an --out folder that holds another run's files (they are removed first)");
  sub->add_flag("--quiet", opts->quiet, "no progress display (the result table is still printed)");
  sub->callback([opts, &exit_code] { exit_code = run_scene(*opts); });
}

}  // namespace hscell::cli
