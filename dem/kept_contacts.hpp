#pragma once
// One thread's touching pairs, kept from step to step in structure of arrays: each contact's
// two grains, the constants of its law (r_i, r_j, m_eff) and its history, by contact. The law's
// lanes then read and write them where they lie, instead of staging 15 values per contact from
// the pair arrays and writing the history back (bench/README.md, "The contact list kept between
// steps"). The outputs (force and n x F_t) are still written by pair, where the gather reads
// them: kept by contact too, the gather over contacts only was faster on a settled pile but
// slower in a pour, where contacts begin and end all the time (measured there).
//
// Contacts begin and end at most steps (76% of the plain pile's, 2.9 pairs a step), so the
// list is edited in place: its slots lie in blocks of kBlock, each laid out with kFill
// contacts and room for more, and a change rewrites only the block whose pairs it falls in.
// Contacts stay in pair order, so each grain's forces are summed as the pair arrays sum them:
// the results are the same bits.
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace hscell::dem {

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

// The pair arrays of the outputs, which a contact that ends clears.
struct PairOutputs {
  Vec3* force;
  Vec3* torque;
  void clear(std::uint32_t k) const { force[k] = torque[k] = {}; }
};

struct KeptContacts {
  static constexpr std::uint32_t kBlock = 128;  // slots per block: one block of the law's lanes
  static constexpr std::uint32_t kFill = 112;   // contacts per block as laid out
  // By slot: block b's contacts are in slots [b kBlock, b kBlock + used[b]), in pair order.
  std::vector<std::uint32_t> pair, owner, partner;
  std::vector<double> ri, rj, meff, ux, uy, uz;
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
  // the neighbour list.
  void lay_out(const std::vector<KeptContact>& contacts, std::uint32_t k_begin, std::uint32_t k_end);
  // Makes the list hold the pairs `now` (in pair order): those it holds keep their state, those
  // that begin take theirs from `src` with zero history, those that end are dropped and their
  // outputs cleared. Rewrites the blocks that changed, or lays the list out anew when a block
  // has no room.
  void edit(const std::uint32_t* now, std::size_t count, const ContactSource& src, const PairOutputs& outputs);
  // Each contact's history and touch flag into the pair arrays (history width 1).
  void scatter(Vec3* history, std::uint8_t* touch) const;
};

}  // namespace hscell::dem
