#pragma once
// One thread's touching pairs, kept from step to step in structure of arrays: each contact's
// two grains, the constants of its law (r_i, r_j, m_eff), its history and its outputs, by
// contact. The law's lanes then read and write them where they lie, and the partner's side is
// gathered from them, instead of staging 17 values per contact from the pair arrays and
// writing them back (bench/README.md, "A persistent contact list, measured as a prototype":
// 1.27 over the pair arrays on the pair forces and their gather).
//
// Contacts begin and end at most steps (76% of the plain pile's, 2.9 pairs a step), so the
// list is edited in place: its slots lie in blocks of kBlock, each laid out with kFill
// contacts and room for more, and a change rewrites only the block whose pairs it falls in.
// Contacts stay in pair order, so each grain's forces are summed as the pair arrays sum them:
// the results are the same bits.
#include <atomic>
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace hscell::dem {

// A contact's force on its owner and n x F_t (as PairForceBuffer's force and torque).
struct PairOutput {
  Vec3 force, torque;
};

// Everything a contact keeps, one contact at a time (for rewriting a block).
struct KeptContact {
  std::uint32_t pair, owner, partner;
  double ri, rj, meff;
  Vec3 u;  // the tangential displacement (history slot 0)
};

// What a contact that begins takes from the grains and the neighbour list.
struct ContactSource {
  const std::uint32_t* owner;
  const std::uint32_t* partner;
  const double* rad;
  const double* mass;
  const std::uint8_t* fixed;
  KeptContact contact(std::uint32_t k, Vec3 u) const {
    const std::uint32_t i = owner[k], j = partner[k];
    const double mi = mass[i], mj = mass[j];
    return {k, i, j, rad[i], rad[j], fixed[i] ? mj : fixed[j] ? mi : mi * mj / (mi + mj), u};
  }
};

// Where the gather finds a pair's outputs: output_code(thread, slot), or 0 (no contact: the zero
// output that each list's out[0] holds). The thread is the code's top 8 bits. The codes are kept
// in the order of the neighbour list's reverse index (NeighborList::rpair), the order in which
// the gather reads them: at codes[reverse[k]] for pair k.
constexpr unsigned kSlotBits = 24;
constexpr std::uint32_t kSlotMask = (1u << kSlotBits) - 1;
inline std::uint32_t output_code(std::size_t thread, std::size_t slot) {
  return static_cast<std::uint32_t>(thread << kSlotBits | (slot + 1));
}

// The codes, where each pair's is among them, and the partners whose codes changed since the
// gather last looked: written by the thread that owns the pair (no two threads write one code;
// two may mark one partner, hence the atomic store).
struct CodeIndex {
  const std::uint32_t* reverse;
  std::uint32_t* codes;
  std::uint8_t* stale;
  void set(std::uint32_t pair, std::uint32_t partner, std::uint32_t code) const {
    std::uint32_t& at = codes[reverse[pair]];
    if (at == code) return;  // a contact that kept its slot in a rewritten block
    at = code;
    std::atomic_ref<std::uint8_t>(stale[partner]).store(1, std::memory_order_relaxed);
  }
};

struct KeptContacts {
  static constexpr std::uint32_t kBlock = 128;  // slots per block: one block of the law's lanes
  static constexpr std::uint32_t kFill = 112;   // contacts per block as laid out
  // By slot: block b's contacts are in slots [b kBlock, b kBlock + used[b]), in pair order.
  std::vector<std::uint32_t> pair, owner, partner;
  std::vector<double> ri, rj, meff, ux, uy, uz;
  std::vector<PairOutput> out;  // slot s's at out[s + 1]; out[0] is zero
  std::vector<std::uint32_t> used;
  // Block b takes the pairs [first_pair[b], first_pair[b + 1]) of the thread's own.
  std::vector<std::uint32_t> first_pair;
  // What the list was made for: the neighbour list's generation, the thread's owners [lo, hi),
  // and the pair evaluation (PairForceBuffer::evaluations) that last stepped it.
  std::uint64_t generation = ~std::uint64_t{0}, evaluation = 0;
  std::size_t lo = 0, hi = 0;
  std::vector<KeptContact> merged;  // scratch of the edits

  std::size_t blocks() const { return used.size(); }
  KeptContact at(std::size_t s) const { return {pair[s], owner[s], partner[s], ri[s], rj[s], meff[s], {ux[s], uy[s], uz[s]}}; }
  void put(std::size_t s, const KeptContact& c);

  // Lays out `contacts` (in pair order) in blocks, the thread's pairs being [k_begin, k_end) of
  // the neighbour list, and points each one's output code at its slot (the codes of the pairs
  // not among them must be 0 already).
  // Each partner whose code changes is marked in `stale` (PartnerRows).
  void lay_out(const std::vector<KeptContact>& contacts, std::uint32_t k_begin, std::uint32_t k_end, std::size_t thread,
               const CodeIndex& index);
  // Makes the list hold the pairs `now` (in pair order): those it holds keep their state, those
  // that begin take theirs from `src` with zero history, those that end are dropped. Rewrites
  // the blocks that changed, or lays the list out anew when a block has no room.
  void edit(const std::uint32_t* now, std::size_t count, const ContactSource& src, std::size_t thread,
            const CodeIndex& index);
  // Each contact's history, outputs and touch flag into the pair arrays (history width 1).
  void scatter(Vec3* history, std::uint8_t* touch, Vec3* force, Vec3* torque) const;
};

}  // namespace hscell::dem
