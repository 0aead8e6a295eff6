#pragma once
// The time series of a run (output.dump_every, output.contacts_every; docs/outputs.md), in
// DIR/frames/: every n-th step (n, 2n, ...), whatever the protocol, pours while each batch
// settles too.
//   particles.dump             LAMMPS text dump, one frame after the other (OVITO, read_dump)
//   particles_SSSSSSSSSS.vtp   the same frame as VTK XML PolyData, one file each (ParaView)
//   particles.pvd              the collection of those, with each frame's simulated time
//   contacts.dump, wall_contacts.dump, contacts_SSSSSSSSSS.vtp, contacts.pvd: the same for
//   the contact network (contact_list.hpp).
// The dumps grow under NAME.partial and get their own name when the run ends or is stopped
// (as trajectory.csv does); each .vtp is written whole under a temporary name and renamed; the
// .pvd files are rewritten (atomically) at every sync() and at finish(), so they list what is
// on disk and synced. A run resumed from a checkpoint at step c cuts the dumps back to their
// frames up to c and keeps the .pvd entries up to c: the frames after c are written again, the
// same bytes, since the run repeats bit for bit.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "common/resumable_file.hpp"
#include "common/vtk_polydata.hpp"
#include "dem/io/particle_frames.hpp"
#include "dem/scene.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

inline constexpr const char* kFramesDir = "frames";

// The box the frames' dumps declare: the cell (x 0 to cell.length, y 0 to cell.w, z 0 to
// cell.height) when the scene has its walls, and the particles' extent (particle_box).
Box scene_box(const Scene& s, const World& w);

// Writes DIR/walls.vtp (wall_geometry.hpp): the scene's walls clipped to the cell, or without a
// cell to the extent of the particles `w` starts with.
void write_walls_file(const std::filesystem::path& dir, const Scene& s, const World& w);

// Whether the scene writes any frames.
inline bool writes_frames(const Scene& s) { return s.output.dump_every > 0 || s.output.contacts_every > 0; }

class FrameSeries {
 public:
  // A fresh series (an earlier frames/ folder is removed), or, with `resume_step`, the series of
  // a run resumed from a checkpoint at that step: throws InputError, before changing anything,
  // when the folder does not hold every frame up to it. Turns on the world's wall-contact
  // recording when contacts are written.
  FrameSeries(const std::filesystem::path& dir, const Scene& s, World& world,
              std::optional<std::uint64_t> resume_step = std::nullopt);
  // After every step: writes the frames due at world.steps().
  void after_step(const World& w) {
    if ((dump_every_ && w.steps() % dump_every_ == 0) || (contacts_every_ && w.steps() % contacts_every_ == 0)) write(w);
  }
  // Before a checkpoint: the dumps on disk, the collections rewritten.
  void sync();
  // At the end of the run (or its stop): as sync, and the dumps get their own names.
  void finish();

 private:
  struct Stream {
    std::filesystem::path path;
    std::optional<ResumableOfstream> file;
  };
  void write(const World& w);
  void write_collection(const char* name, const std::vector<PvdEntry>& entries) const;

  std::filesystem::path dir_;
  Scene scene_;
  std::uint64_t dump_every_, contacts_every_;
  Stream particles_, contacts_, wall_contacts_;
  std::vector<PvdEntry> particle_frames_, contact_frames_;
};

}  // namespace hscell::dem
