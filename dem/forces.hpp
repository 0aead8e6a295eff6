#pragma once
// The force stages of a step. Pair forces are computed per pair first and then gathered onto
// particles in a fixed order, so no two threads write the same particle and the result is the
// same for any number of threads. Each kernel is a template on what the scene uses (friction,
// Hertz), chosen once per run: no run-time feature test per contact.
#include <vector>

#include "dem/contact_params.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/wall.hpp"

namespace hscell::dem {

struct PairForceBuffer {
  std::vector<Vec3> force;   // on the pair's first particle
  std::vector<Vec3> torque;  // n x F_t (see contact_law.hpp)
};

// Per wall, per particle tangential history (zero where the grain does not touch the wall).
struct WallHistory {
  std::vector<std::vector<Vec3>> shear;
  void resize(std::size_t walls, std::size_t particles);
  void permute(const std::vector<std::uint32_t>& order);
};

struct StepContext {
  double dt;
  bool update_history;
};

using PairKernel = void (*)(const Particles&, NeighborList&, const ContactParams&, const StepContext&,
                            PairForceBuffer&);
using WallKernel = void (*)(Particles&, const std::vector<Wall>&, WallHistory&, const StepContext&,
                            std::vector<WallLoad>&);

PairKernel select_pair_kernel(ContactModel model, bool friction);
WallKernel select_wall_kernel(ContactModel model, bool friction);

// Sets f and torque of every particle to the sum of its pair forces (overwrites).
void gather_pair_forces(Particles& p, const NeighborList& nl, const PairForceBuffer& buf);

void add_gravity(Particles& p, Vec3 g);

}  // namespace hscell::dem
