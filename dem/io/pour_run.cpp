#include "dem/io/pour_run.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "dem/io/batch_digest.hpp"
#include "dem/io/checkpoint.hpp"
#include "dem/io/contact_list.hpp"
#include "dem/io/field_output.hpp"
#include "dem/io/frame_series.hpp"
#include "dem/io/free_run.hpp"
#include "dem/io/pour_outputs.hpp"
#include "dem/io/profile_output.hpp"
#include "dem/io/provenance.hpp"
#include "dem/io/run_folder.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/io/snapshots.hpp"

namespace hscell::dem {
namespace {

namespace fs = std::filesystem;

// A pour resumed from its checkpoint (and, continuing, re-scened to more grains).
struct PourStart {
  std::optional<std::uint64_t> resumed_at;  // the checkpoint's step
  bool already_complete = false;
};

PourStart resume_pour(const fs::path& dir, const Scene& s, World& world, PourProtocol& pour, PourOutputs& outputs,
                      bool resuming, bool continuing) {
  PourStart start;
  const fs::path ck = dir / kCheckpointFile;
  if (continuing && !fs::exists(ck))
    throw_input_error(ck.string(), "is missing: a pour is continued from its last checkpoint");
  if (!resuming) return start;
  if (!fs::exists(ck)) {
    std::cerr << "hscell: no checkpoint in " << dir.string() << ": starting the run again\n";
    return start;
  }
  // A continuation's checkpoint is the folder's scene.toml's, which read_checkpoint accepts.
  CheckpointProgress cp = read_checkpoint(ck, s, world, pour);
  start.resumed_at = world.steps();
  outputs.resume(cp.batch_rows, cp.last);
  if (cp.rows_digest && *cp.rows_digest != batch_rows_digest(outputs.table(), cp.batch_rows))
    throw_input_error((dir / "batches.csv").string(), "its first " + std::to_string(cp.batch_rows) +
                                                          " rows are not those the checkpoint was written after (edited?)");
  if (continuing) {
    // The checkpoint first, for the scene with M grains, then the scene: a kill in between
    // leaves a folder that the same command continues.
    write_checkpoint(ck, s, world, pour, cp);
    write_file_atomic(dir / "scene.toml", scene_to_toml(s));
    std::cerr << "hscell: continuing the pour in " << dir.string() << " to pour.grains = " << s.pour.grains << "\n";
  }
  // A finished pour resumed once rewrote its summary.json (with "walls": null): leave it be.
  if (run_is_complete(dir) && pour.done()) {
    std::cerr << "hscell: " << dir.string() << " holds a complete pour: nothing to resume, nothing changed\n";
    start.already_complete = true;
    return start;
  }
  std::cerr << "hscell: resuming " << dir.string() << " at t = " << world.time() << " after " << cp.batch_rows << " batches\n";
  return start;
}

// What a pour writes at the rest of a batch besides its row: profile, fields, snapshots.
void write_batch_files(const fs::path& dir, const Scene& s, const BatchRecord& r, const World& w) {
  if (s.output.profile) write_depth_profile(dir / kProfileFile, depth_profile(w, profile_spec(s)));
  if (writes_fields(s, r.batch)) write_batch_fields(dir, r.batch, w, s);
  if (s.output.snapshot_every > 0 && r.batch % s.output.snapshot_every == 0) {
    fs::create_directories(dir / "snapshots");
    char name[64];
    std::snprintf(name, sizeof name, "batch_%05d", r.batch);
    write_dump_snapshot(dir / "snapshots" / (std::string(name) + ".dump"), w);
    write_vtk_snapshot(dir / "snapshots" / (std::string(name) + ".vtk"), w);
    // The contact network at the same rest: force chains and each grain's pressure (plot side).
    const std::vector<ContactRow> rows = contact_list(w);
    const Box box = particle_box(w);
    write_file_atomic(dir / "snapshots" / (std::string(name) + "_contacts.dump"), contacts_dump_frame(w, rows, box));
    write_file_atomic(dir / "snapshots" / (std::string(name) + "_wall_contacts.dump"), wall_contacts_dump_frame(w, rows, box));
  }
}

}  // namespace

PourRunResult run_pour_in_folder(World& world, const Scene& s, const fs::path& dir, const std::atomic<bool>& stop,
                                 Progress& progress, const PourRunOptions& options) {
  const bool resuming = options.resume, continuing = options.continuing;
  PourRunResult result;
  PourOutputs outputs(dir);
  PourProtocol pour(s);
  const PourStart start = resume_pour(dir, s, world, pour, outputs, resuming, continuing);
  if (start.already_complete) {
    result.already_complete = true;
    return result;
  }
  std::optional<FrameSeries> frames;
  if (writes_frames(s)) {
    frames.emplace(dir, s, world, start.resumed_at);
    pour.set_step_callback([&](const World& w) { frames->after_step(w); });
  }
  if (writes_frames(s) || s.output.snapshot_every > 0) write_walls_file(dir, s, world);
  // The fields and the snapshots' contact dumps need each grain's wall forces, which the wall kernel keeps only when asked
  // (after FrameSeries, which sets the record for its own contact frames).
  if (s.output.field_every > 0 || s.output.snapshot_every > 0) world.record_wall_contacts(true);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  double last_checkpoint = 0.0;
  auto on_checkpoint = [&](const World& w, const PourProtocol& pp, bool batch_end, bool stopping) {
    if (!batch_end && !stopping && elapsed() - last_checkpoint < options.checkpoint_seconds) return;
    // The frames up to this step on disk before the checkpoint that counts them.
    if (frames) frames->sync();
    write_checkpoint(dir / kCheckpointFile, s, w, pp,
                     {outputs.rows(), outputs.last_record(), batch_rows_digest(outputs.table(), outputs.rows())});
    last_checkpoint = elapsed();
  };
  auto on_batch = [&](const BatchRecord& r, const World& w) {
    outputs.add(r);
    nlohmann::json engine = engine_summary(w, elapsed());
    engine.update(provenance_fields(s));
    outputs.write_summary(engine, false);
    write_batch_files(dir, s, r, w);
  };
  const bool complete = pour.run(world, stop, on_batch, progress, on_checkpoint);
  progress.finish();
  if (frames) frames->finish();
  nlohmann::json engine = engine_summary(world, elapsed());
  engine.update(provenance_fields(s));
  outputs.write_summary(engine, complete);
  // The final pile, for a later scene to start from (particles.from) or for LAMMPS.
  write_data_snapshot(dir / "final.data", world);
  result.complete = complete;
  if (!outputs.empty()) result.last = outputs.last();
  result.engine = std::move(engine);
  return result;
}

}  // namespace hscell::dem
