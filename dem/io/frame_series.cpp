#include "dem/io/frame_series.hpp"

#include <cstdio>
#include <fstream>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "dem/io/contact_list.hpp"
#include "dem/io/run_folder.hpp"
#include "dem/io/wall_geometry.hpp"
#include "dem/scene_world.hpp"
#include "dem/watchdog.hpp"

namespace hscell::dem {
namespace fs = std::filesystem;

Box scene_box(const Scene& s, const World& w) {
  Box b = particle_box(w);
  if (!has_cell_walls(s)) return b;
  b.lo = {std::min(b.lo.x, 0.0), std::min(b.lo.y, 0.0), std::min(b.lo.z, 0.0)};
  b.hi = {std::max(b.hi.x, s.cell.length), std::max(b.hi.y, s.cell.w), std::max(b.hi.z, s.cell.height)};
  return b;
}

void write_walls_file(const fs::path& dir, const Scene& s, const World& w) {
  // The cell alone where there is one: the same file whether the run starts or resumes.
  const Box box = has_cell_walls(s) ? Box{{0, 0, 0}, {s.cell.length, s.cell.w, s.cell.height}} : particle_box(w);
  write_file_atomic(dir / "walls.vtp", walls_polydata(w.walls(), box).xml());
}

namespace {

std::string frame_name(const char* what, std::uint64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%010llu.vtp", what, static_cast<unsigned long long>(step));
  return name;
}

// The step a frame file of frame_name's is of; false for another name.
bool step_of_frame(const std::string& file, const char* what, std::uint64_t& step) {
  const std::string head = std::string(what) + "_";
  if (file.rfind(head, 0) != 0 || file.size() != head.size() + 14 || file.compare(head.size() + 10, 4, ".vtp") != 0)
    return false;
  step = std::stoull(file.substr(head.size(), 10));
  return true;
}

// In a dump that the frame writers wrote (each frame: ITEM: TIMESTEP, the step, ITEM: NUMBER OF
// ATOMS or ENTRIES, the count, ITEM: BOX BOUNDS and three lines, the column line, the rows): the
// length of its whole frames up to step `last`, and their number. What follows (frames after
// `last`, a frame cut short by a kill) is for the caller to drop.
std::uint64_t dump_length_through(const fs::path& file, std::uint64_t last, std::uint64_t& frames) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t at = 0;
  frames = 0;
  // One line with its end of line, or false (end of file, or a last line cut short).
  auto next = [&](std::string& line, std::uint64_t& used) {
    if (!std::getline(in, line) || in.eof()) return false;
    used += line.size() + 1;
    return true;
  };
  for (;;) {
    std::uint64_t used = 0;
    std::string line, step, count;
    if (!next(line, used)) return at;
    if (line != "ITEM: TIMESTEP") throw_input_error(file.string(), "a frame that does not start with ITEM: TIMESTEP: not a dump hscell wrote");
    if (!next(step, used) || !next(line, used) || !next(count, used)) return at;
    std::uint64_t s = 0, n = 0;
    try {
      s = std::stoull(step), n = std::stoull(count);
    } catch (const std::exception&) {
      throw_input_error(file.string(), "a frame with the step '" + step + "' and count '" + count + "': not a dump hscell wrote");
    }
    if (s > last) return at;
    for (std::uint64_t k = 0; k < 5 + n; ++k)
      if (!next(line, used)) return at;
    at += used;
    ++frames;
  }
}

}  // namespace

FrameSeries::FrameSeries(const fs::path& dir, const Scene& s, World& world, std::optional<std::uint64_t> resume_step)
    : dir_(dir / kFramesDir),
      scene_(s),
      dump_every_(static_cast<std::uint64_t>(s.output.dump_every)),
      contacts_every_(static_cast<std::uint64_t>(s.output.contacts_every)) {
  particles_.path = dir_ / "particles.dump";
  contacts_.path = dir_ / "contacts.dump";
  wall_contacts_.path = dir_ / "wall_contacts.dump";
  world.record_wall_contacts(contacts_every_ > 0);
  if (!resume_step) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    fs::create_directories(dir_);
    if (dump_every_) particles_.file.emplace(particles_.path);
    if (contacts_every_) contacts_.file.emplace(contacts_.path), wall_contacts_.file.emplace(wall_contacts_.path);
    return;
  }
  // A kill between a frame's write and its rename left NAME.tmp.PID (the caller holds the lock).
  remove_orphan_temporaries(dir_);
  // Everything checked first, then changed.
  const std::uint64_t c = *resume_step;
  struct Plan {
    Stream* stream;
    std::uint64_t length;
  };
  std::vector<Plan> plans;
  auto check_dump = [&](Stream& st, std::uint64_t every) {
    const fs::path file = ResumableOfstream::file_to_continue(st.path);
    std::error_code ec;
    if (!fs::exists(file, ec))
      throw_input_error(file.string(), "is missing, and the checkpoint continues it: the run folder was changed");
    std::uint64_t frames = 0;
    const std::uint64_t length = dump_length_through(file, c, frames);
    if (frames != c / every)
      throw_input_error(file.string(), "holds " + std::to_string(frames) + " frames up to step " + std::to_string(c) +
                                           ", the checkpoint needs " + std::to_string(c / every) +
                                           ": the run folder was changed after it");
    plans.push_back({&st, length});
  };
  auto check_collection = [&](const char* name, const char* what, std::uint64_t every, std::vector<PvdEntry>& keep) {
    const fs::path pvd = dir_ / (std::string(name) + ".pvd");
    std::vector<PvdEntry> all;
    std::error_code ec;
    if (fs::exists(pvd, ec)) {
      try {
        all = parse_pvd_collection(read_input_file(pvd, "frame collection"));
      } catch (const std::runtime_error& e) {
        throw_input_error(pvd.string(), std::string("not a collection hscell wrote: ") + e.what());
      }
    }
    for (const PvdEntry& e : all) {
      std::uint64_t step = 0;
      if (!step_of_frame(e.file, what, step)) throw_input_error(pvd.string(), "lists " + e.file + ", a file hscell does not write");
      if (step <= c) keep.push_back(e);
    }
    if (keep.size() != c / every)
      throw_input_error(pvd.string(), "lists " + std::to_string(keep.size()) + " frames up to step " + std::to_string(c) +
                                          ", the checkpoint needs " + std::to_string(c / every) +
                                          ": the run folder was changed after it");
  };
  if (dump_every_) check_dump(particles_, dump_every_), check_collection("particles", "particles", dump_every_, particle_frames_);
  if (contacts_every_) {
    check_dump(contacts_, contacts_every_);
    check_dump(wall_contacts_, contacts_every_);
    check_collection("contacts", "contacts", contacts_every_, contact_frames_);
  }
  for (const Plan& p : plans) p.stream->file.emplace(p.stream->path, p.length);
}

void FrameSeries::write(const World& w) {
  // Nothing is written from a state the watchdog would stop (README "Watchdog"): a pour looks at
  // its pile every 0.1 t0, a free run every 100 steps, and a frame can fall between two looks.
  // NaNs and deep overlaps are checked here; the energy ceiling, stale until the first look
  // after a batch is released, is left to the protocols' looks.
  check_world(w, WatchdogLimits{});
  const std::uint64_t step = w.steps();
  const Box box = scene_box(scene_, w);
  if (dump_every_ && step % dump_every_ == 0) {
    particles_.file->stream() << dump_frame(w, box);
    const std::string name = frame_name("particles", step);
    write_file_atomic(dir_ / name, particles_polydata(w).xml());
    particle_frames_.push_back({w.time(), name});
  }
  if (contacts_every_ && step % contacts_every_ == 0) {
    const std::vector<ContactRow> rows = contact_list(w);
    contacts_.file->stream() << contacts_dump_frame(w, rows, box);
    wall_contacts_.file->stream() << wall_contacts_dump_frame(w, rows, box);
    const std::string name = frame_name("contacts", step);
    write_file_atomic(dir_ / name, contacts_polydata(w, rows).xml());
    contact_frames_.push_back({w.time(), name});
  }
}

void FrameSeries::write_collection(const char* name, const std::vector<PvdEntry>& entries) const {
  write_file_atomic(dir_ / (std::string(name) + ".pvd"), pvd_collection(entries));
}

void FrameSeries::sync() {
  for (Stream* st : {&particles_, &contacts_, &wall_contacts_})
    if (st->file) st->file->sync();
  if (dump_every_) write_collection("particles", particle_frames_);
  if (contacts_every_) write_collection("contacts", contact_frames_);
}

void FrameSeries::finish() {
  sync();
  for (Stream* st : {&particles_, &contacts_, &wall_contacts_})
    if (st->file) st->file->commit(), st->file.reset();
}

}  // namespace hscell::dem
