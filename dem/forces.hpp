#pragma once
// The force stages of a step. Pair forces are computed per pair first and then gathered onto
// particles in a fixed order, so no two threads write the same particle and the result is the
// same for any number of threads. There is one pair kernel and one wall kernel, each a template
// on the contact evaluator (dem/contact/) and on friction, chosen once per run: no run-time
// feature test per contact.
#include <memory>
#include <vector>

#include "dem/contact/models.hpp"
#include "dem/kept_contacts.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/wall.hpp"

namespace hscell::dem {

// A block of contacts as structure of arrays, the input and output of the vectorised law.
struct ContactBlock {
  static constexpr std::size_t kSize = 128;
  alignas(64) double dx[kSize], dy[kSize], dz[kSize], ri[kSize], rj[kSize];
  alignas(64) double vx[kSize], vy[kSize], vz[kSize], wx[kSize], wy[kSize], wz[kSize], meff[kSize];
  alignas(64) double ux[kSize], uy[kSize], uz[kSize];
  alignas(64) double fx[kSize], fy[kSize], fz[kSize], tx[kSize], ty[kSize], tz[kSize];
  // Lane m's kinematics: the grains' relative position and velocity, and their spins times their
  // radii summed.
  void stage_kinematics(std::size_t m, Vec3 xi, Vec3 xj, Vec3 vi, Vec3 vj, Vec3 wi, Vec3 wj, double ri, double rj) {
    dx[m] = xi.x - xj.x;
    dy[m] = xi.y - xj.y;
    dz[m] = xi.z - xj.z;
    vx[m] = vi.x - vj.x;
    vy[m] = vi.y - vj.y;
    vz[m] = vi.z - vj.z;
    wx[m] = wi.x * ri + wj.x * rj;
    wy[m] = wi.y * ri + wj.y * rj;
    wz[m] = wi.z * ri + wj.z * rj;
  }
};

struct PairForceBuffer {
  std::vector<Vec3> force;   // on the pair's first particle
  std::vector<Vec3> torque;  // n x F_t (see dem/contact/contact.hpp)
  std::vector<Vec3> roll;    // rolling torque on the first particle (empty without rolling)
  // Per-thread lists of the pairs in contact and staging blocks, kept between steps to avoid
  // allocation; reserve_threads(t) makes sure there are t of each (a block is made by its thread
  // on first use), before a team starts.
  std::vector<std::vector<std::uint32_t>> contacts;
  std::vector<std::unique_ptr<ContactBlock>> blocks;
  // The neighbour list (its generation()) on which the frictional step has cleared every pair
  // that does not touch: from then on such a pair's history and forces are zero, and the step
  // writes only where touching begins or ends.
  std::uint64_t cleared_list = NeighborList::kNoGeneration;
  // Without sleeping grains, the frictional step keeps each thread's contacts between steps
  // (dem/kept_contacts.hpp) and steps them there. While `held` threads' lists hold the
  // contacts' histories, the list's own (and its touch flags) are stale: settle() writes them
  // back, and whatever reads them calls it first (World does for everything outside the step).
  // Forces and torques are kept by pair all along.
  std::vector<KeptContacts> kept;
  std::size_t held = 0;
  std::uint64_t evaluations = 0;    // pair kernel calls on this buffer
  void reserve_threads(std::size_t threads);
  void settle(NeighborList& nl);
  // Another buffer's everything but the staging blocks (scratch, made by each thread on use).
  PairForceBuffer() = default;
  PairForceBuffer(const PairForceBuffer& o) { *this = o; }
  PairForceBuffer& operator=(const PairForceBuffer& o);
};

// Per wall, per particle contact history, `width` Vec3s each (the wall evaluator's
// kHistoryWidth; zero where the grain does not touch the wall).
struct WallHistory {
  std::size_t width = 1;
  std::vector<std::vector<Vec3>> shear;
  void resize(std::size_t walls, std::size_t particles);
  void permute(const std::vector<std::uint32_t>& order);
};

// For each wall, the grains that can touch it before the next neighbour rebuild: those within
// the skin of it at the rebuild (no grain moves more than half the skin between rebuilds).
struct WallCandidates {
  std::vector<std::vector<std::uint32_t>> of_wall;
  // Each candidate's last wall force (zero where it does not touch), from which the wall's load
  // is summed; a frozen grain keeps its own.
  struct Kept {
    Vec3 normal, tangential;
    std::uint64_t touching = 0;  // 0 or 1 (no padding: checkpoints store it as bytes)
  };
  std::vector<std::vector<Kept>> kept;
  // Output only (contact files, dem/io/contact_list.hpp): with `recording` set, each step's wall
  // kernel copies `kept` here. Off, it writes nothing; never saved in checkpoints (each step
  // makes it anew).
  bool recording = false;
  std::vector<std::vector<Kept>> record;
  // Scratch of the wall kernel, kept to avoid allocation: the per-chunk sums, and where each
  // wall's chunks begin among them.
  std::vector<WallLoad> partial;
  std::vector<std::size_t> first_chunk;
  // The fixed grains of each grain wall (Wall::carries_grains), in index order; empty for others.
  std::vector<std::vector<std::uint32_t>> grains_of;
  // `carry_kept`: particles have kept their indices since the last build, so each candidate's
  // kept force follows it into the new list. `moved`: so have they, and only these (in index
  // order) have moved since, so only they are looked at. Assigns the grain walls' grains too.
  void build(const Particles& p, const std::vector<Wall>& walls, double skin, bool carry_kept = false,
             const std::vector<std::uint32_t>* moved = nullptr);
  // Scratch of build: the new lists and kept forces, swapped in.
  std::vector<std::vector<std::uint32_t>> next_list;
  std::vector<std::vector<Kept>> next_kept;
  // Only the grain walls' grains (they never move: the same as at the last build).
  void assign_grains(const Particles& p, const std::vector<Wall>& walls);
};

struct StepContext {
  double dt;
  bool update_history;
  // The split of the particles over a team that every stage uses (a neighbour list's offsets,
  // dem/parallel.hpp's particle_range); null or stale (another size): equal counts.
  const std::vector<std::uint32_t>* split = nullptr;
  // Particles whose forces and pairs are kept as they are (dem/sleep.hpp), and the others in
  // index order, which the stages loop over; null: none frozen, every particle computed.
  const std::uint8_t* frozen = nullptr;
  const std::vector<std::uint32_t>* active = nullptr;
};

// A pair kernel fills the per-pair buffer and sets f and torque of each particle to the sums over
// its own pairs (torque as the sum of n x F_t); gather_pair_forces adds the pairs in which the
// particle is the partner and turns the torque sum into the torque.
using PairKernel = void (*)(Particles&, NeighborList&, const ContactParams&, const StepContext&,
                            PairForceBuffer&);
using WallKernel = void (*)(Particles&, const std::vector<Wall>&, WallCandidates&, WallHistory&,
                            const StepContext&, std::vector<WallLoad>&);

// The kernels of the evaluator with_evaluator(model, params' rolling) (any wall's, for walls).
PairKernel select_pair_kernel(ContactModel model, const ContactParams& pair);
WallKernel select_wall_kernel(ContactModel model, const std::vector<Wall>& walls);
bool any_wall_friction(const std::vector<Wall>& walls);
bool any_wall_rolling(const std::vector<Wall>& walls);

// Completes f and torque of every particle (of `active` ones, if given) with the pairs in which
// it is the partner, and adds gravity g m to each moving one.
void gather_pair_forces(Particles& p, const NeighborList& nl, const PairForceBuffer& buf, Vec3 g,
                        const std::vector<std::uint32_t>* active = nullptr);

}  // namespace hscell::dem
