#pragma once
// From a validated Scene to the engine's World: parameters, walls, explicit particles.
#include <vector>

#include "dem/scene.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

ContactParams contact_params(const ContactSpec& c);
WorldConfig world_config(const Scene& s);

// The Hele-Shaw cell: bottom plate z = 0 (ending at cell.length), front wall y = 0, rear wall
// y = w, spacer x = 0; open at +x and at the top.
std::vector<Wall> cell_walls(const Scene& s);
// A [[plane]]'s grain-wall law: [wall]'s with the keys the plane sets; a plane that sets kn
// and not kt has kt = 2/7 of its own kn, as [wall] has of its.
ContactSpec plane_contact(const Scene& s, const PlaneSpec& pl);
// Every grain-wall law a run of the scene has: [wall]'s first, then each plane's own.
std::vector<ContactSpec> wall_contacts(const Scene& s);
// The scene's [[plane]] walls, normals made unit, each with its own law.
std::vector<Wall> plane_walls(const Scene& s);

// Whether the scene has the cell's walls: a pour always, a free run when it names a [cell] key.
bool has_cell_walls(const Scene& s);
// The walls a run of the scene has: the cell's (first, in cell_walls() order) and the planes.
std::vector<Wall> scene_walls(const Scene& s);

// A World with the walls of the protocol, the rough walls' fixed grains of a pour that starts
// from nothing (scene_rough_walls.hpp), and the given particles (scene_particles()).
World make_world(const Scene& s, const std::vector<ParticleSpec>& particles);
inline World make_world(const Scene& s) { return make_world(s, s.particles); }

// Indices of the cell walls in cell_walls() order.
enum CellWall { kBottom = 0, kFront = 1, kRear = 2, kSpacer = 3 };

}  // namespace hscell::dem
