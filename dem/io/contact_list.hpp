#pragma once
// The contact network of the current state, for force-chain pictures: every touching grain pair
// with the force the engine applied (the pair force buffer), and every grain-wall contact with
// the wall force of the last evaluation (World::record_wall_contacts must be on). Read only:
// nothing is recomputed, so the numbers are the ones the step used.
#include <string>
#include <vector>

#include "common/vtk_polydata.hpp"
#include "dem/io/particle_frames.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

struct ContactRow {
  std::uint64_t id1 = 0, id2 = 0;  // 1-based ids, id1 < id2; id2 = 0 at a wall
  int wall = 0;                    // 1-based index in World::walls() (walls.vtp's order); 0 between grains
  Vec3 point;                      // the middle of the overlap (on the plane at a wall)
  Vec3 fn, ft;                     // normal and tangential force on grain id1
  double fn_signed = 0;            // fn along the normal from id2 (or the wall) to id1: > 0 pushes apart
  double overlap = 0;
  bool sliding = false;  // |ft| at the Coulomb limit mu |fn| (to 1e-9 relative)
  Vec3 x1, x2;           // the centres (x2: the contact point at a wall), the ends of the .vtp line
};

// Grain pairs sorted by (id1, id2), then wall contacts by (id1, wall).
std::vector<ContactRow> contact_list(const World& w);

inline constexpr const char* kContactColumns = "id1 id2 x y z fn ft fnx fny fnz ftx fty ftz overlap sliding";
inline constexpr const char* kWallContactColumns = "id wall x y z fn ft fnx fny fnz ftx fty ftz overlap sliding";

// LAMMPS "dump local" frames (ITEM: NUMBER OF ENTRIES ... ITEM: ENTRIES): the grain pairs, which
// OVITO reads as bonds, and the grain-wall contacts, whose second end is no particle.
std::string contacts_dump_frame(const World& w, const std::vector<ContactRow>& rows, const Box& box);
std::string wall_contacts_dump_frame(const World& w, const std::vector<ContactRow>& rows, const Box& box);

// A line per contact (centre to centre; centre to contact point at a wall) with cell arrays
// id1, id2, wall, fn, ft, force_n, force_t, overlap, sliding, point.
VtkPolyData contacts_polydata(const World& w, const std::vector<ContactRow>& rows);

}  // namespace hscell::dem
