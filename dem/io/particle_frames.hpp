#pragma once
// One frame of the particles, as text for a LAMMPS dump (OVITO's column names) and as VTK XML
// PolyData: the rest snapshots (snapshots.hpp) and the time series (frame_series.hpp) write
// the same columns. Ids are 1-based, as LAMMPS numbers atoms: id = the engine's id + 1.
#include <string>
#include <vector>

#include "common/vtk_polydata.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

// Particle indices in id order: every file lists grains the same way, whatever the arrays' order.
std::vector<std::size_t> id_order(const Particles& p);

// Contacts per particle (grain-grain and grain-wall) in the current state.
std::vector<int> contact_counts(const World& w);

struct Box {
  Vec3 lo, hi;
};
// The particles' extent, one diameter wider each way, and at least [0, 1]^3.
Box particle_box(const World& w);

// The dump columns, in order.
inline constexpr const char* kDumpColumns =
    "id type radius x y z vx vy vz omegax omegay omegaz fx fy fz contacts fixed";

// One "ITEM: TIMESTEP ... ITEM: ATOMS" block of a LAMMPS text dump.
std::string dump_frame(const World& w, const Box& box);

// Points at the centres with a vertex each; point arrays id, type, radius, fixed, contacts,
// velocity, omega, force; the frame's time as TimeValue.
VtkPolyData particles_polydata(const World& w);

}  // namespace hscell::dem
