#pragma once
// The walls as surfaces for ParaView (walls.vtp): each plane clipped to a box (and to its own
// x <= x_max, where the bottom plate ends), one polygon per wall. The rough bottom's fixed
// grains are grains and come with the particle files.
#include <vector>

#include "common/vtk_polydata.hpp"
#include "dem/io/particle_frames.hpp"
#include "dem/wall.hpp"

namespace hscell::dem {

// The corners of plane ∩ box, in order around the polygon; empty if the plane misses the box.
std::vector<Vec3> clip_plane_to_box(Vec3 point, Vec3 normal, const Box& box);

// One polygon per wall that meets the box; cell arrays "wall" (1-based index, as the contact
// files number walls) and "normal".
VtkPolyData walls_polydata(const std::vector<Wall>& walls, const Box& box);

}  // namespace hscell::dem
