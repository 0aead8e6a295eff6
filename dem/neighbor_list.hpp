#pragma once
// Verlet list with a skin over a cell grid: a half list (each pair once, under the lower index)
// in CSR form, with each pair's contact history beside it: history_width() Vec3s per pair, as
// many as the contact evaluator's kHistoryWidth. The history survives rebuilds (found in the
// owner's old row), sorting and removal of particles (through the indices they had, permute()).
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dem/carry.hpp"
#include "dem/cell_grid.hpp"
#include "dem/particles.hpp"
#include "dem/sort_order.hpp"

namespace hscell::dem {

// LAMMPS's rebuild test for one particle, for a stage that has its data at hand (the drift):
// whether it moved more than half the skin since the list was built; those flagged in `exempt`
// are not looked at.
struct RebuildWatch {
  const Vec3* x_built;
  double limit2;
  const std::uint8_t* exempt;
  bool far(const Particles& p, std::size_t i) const {
    return !(exempt && exempt[i]) && norm2(p.x[i] - x_built[i]) > limit2;
  }
};

class NeighborList {
 public:
  explicit NeighborList(double skin = 0.3, std::size_t history_width = 1) : skin_(skin), width_(history_width) {}

  double skin() const { return skin_; }
  std::size_t history_width() const { return width_; }

  // LAMMPS's rebuild test, in two parts: the list does not match the particles (added since), or
  // some particle has moved more than half the skin since the last build (each particle's own
  // test, valid only when not stale; the integrator's drift runs it, Integrator::before_forces;
  // a flight group tests its members itself, dem/flight_group.hpp).
  bool stale(const Particles& p) const { return x_at_build_.size() != p.size() || start_.size() != p.size() + 1; }
  RebuildWatch rebuild_watch(const std::uint8_t* exempt = nullptr) const {
    return {x_at_build_.data(), 0.25 * skin_ * skin_, exempt};
  }

  // Rebuilds the list for the current positions. Histories of pairs that were touching are
  // carried over. With `partial`, when few particles have moved since the last build
  // (sleeping grains) and the indices are the same, only the moved ones are searched for
  // partners: the pairs of two unmoved particles are those they had. The list is the one a full
  // build makes, pair for pair and in the same order (so the forces are summed alike). Above
  // kParallelMin particles the searches run on the threads OpenMP has, each over a run of rows
  // laid end to end after: the list is the same on any number of threads.
  //
  // The rows lie in index order, in blocks of kBlockRows particles. With `partial` each block
  // ends in free slots, room for its rows to grow: a partial build then rewrites in place only
  // the blocks whose rows changed, and every other pair keeps its slot and its data (a buried
  // pile's pairs are not copied at each build). A free slot has owner and partner kFree, no
  // touch, zero history; it lies in no row.
  void build(const Particles& p, bool partial = false);

  static constexpr std::size_t kBlockRows = 64;
  static constexpr std::uint32_t kFree = 0xffffffffu;
  // Slots, free ones included: the size of every per-pair array.
  std::size_t pairs() const { return j_.size(); }
  // The positions the list was built with (rebuild tests measure displacements from them).
  const std::vector<Vec3>& positions_at_build() const { return x_at_build_; }
  std::size_t builds() const { return builds_; }
  std::size_t partial_builds() const { return partial_builds_; }
  // When the last build was a partial one: the particles it searched, those that had moved since
  // the build before (or were added), in index order. Every pair it gained has one of them.
  bool last_build_partial() const { return last_partial_; }
  const std::vector<std::uint32_t>& moved() const { return moved_list_; }
  // Changes whenever the pairs are laid out anew (each build and load; not saved), so that
  // arrays kept per pair elsewhere know when they no longer match.
  static constexpr std::uint64_t kNoGeneration = ~std::uint64_t{0};
  std::uint64_t generation() const { return generation_; }

  // Pairs of particle i are k in [begin(i), end(i)), partner j_[k].
  std::uint32_t begin(std::size_t i) const { return start_[i]; }
  std::uint32_t end(std::size_t i) const { return end_[i]; }
  // begin(i) for i = 0..n, increasing (begin(n) = pairs()): where each row's share of the slots
  // begins, for splitting rows by their cost.
  const std::vector<std::uint32_t>& offsets() const { return start_; }
  const std::vector<std::uint32_t>& partner() const { return j_; }
  // The particle whose list holds pair k (the inverse of begin/end).
  const std::vector<std::uint32_t>& owner() const { return i_; }
  // Pairs in which particle i is the partner, for the gather of pair forces in a fixed order.
  std::uint32_t rbegin(std::size_t i) const { return rstart_[i]; }
  std::uint32_t rend(std::size_t i) const { return rstart_[i + 1]; }
  const std::vector<std::uint32_t>& roffsets() const { return rstart_; }
  const std::vector<std::uint32_t>& rpair() const { return rpair_; }
  // visit(j) for each neighbour j of i, its own pairs' partners and then the owners of the pairs
  // in which it is the partner, while visit returns true; false if a visit stopped it.
  template <class Visit>
  bool for_each_neighbor(std::size_t i, Visit&& visit) const {
    for (std::uint32_t k = begin(i); k < end(i); ++k)
      if (!visit(j_[k])) return false;
    for (std::uint32_t m = rbegin(i); m < rend(i); ++m)
      if (!visit(i_[rpair_[m]])) return false;
    return true;
  }

  // History of pair k: history()[history_width() k + c], c < history_width(), each oriented
  // from j to i (as del = x_i - x_j, changing sign with it); zero when not touching. Slot 0 is
  // the tangential displacement u.
  std::vector<Vec3>& history() { return hist_; }
  const std::vector<Vec3>& history() const { return hist_; }
  // Whether the last build had the indices of the one before, so that other per-pair arrays can
  // follow it with carry() (not after a permutation: histories were then carried through it).
  static constexpr std::uint32_t kNotCarried = 0xffffffffu;
  bool carried() const { return carried_; }
  // Makes a per-pair array of the list before the last build (w values per pair) follow it as the
  // list's own histories did, zero for new pairs and free slots: when the list was laid out anew,
  // into `spare`, then swapped in; when it was edited in place, only the blocks it rewrote.
  template <class T>
  void carry(std::vector<T>& a, std::size_t w, std::vector<T>& spare) const;
  // Whether the last build edited the list in place (only some blocks rewritten).
  bool edited_in_place() const { return carried_ && !whole_; }
  std::vector<std::uint8_t>& touching() { return touch_; }
  const std::vector<std::uint8_t>& touching() const { return touch_; }

  // Called as the particles are permuted (sorted, or lost grains removed; order[k] is the index
  // particle k had, a subset drops the others): the list is stale until the next build, which
  // finds each pair's history in its old owner's row through the indices the particles had.
  // Several permutations may follow one another before the build.
  void permute(const std::vector<std::uint32_t>& order);
  // The same carried by ids instead (called before the particles are permuted): saves every
  // touching pair's history by its two ids, sorted, for the build to look up. Slower (a sort and
  // a search per pair), the reference the tests hold permute() to.
  void save_history(const Particles& p);

  // Exact binary image (the list itself, not what rebuilds it: a rebuild could list the pairs in
  // another order and sum forces in another order).
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

  // The order of particles through the cells of the list's grid, ties in index order: for sorting
  // the arrays for locality (SortOrder).
  std::vector<std::uint32_t> cell_order(const Particles& p, SortOrder order = SortOrder::morton) const;

 private:
  struct SavedContact {
    std::uint64_t lo, hi;  // ids
    std::size_t at;        // its history in saved_hist_, oriented from hi to lo (del = x_lo - x_hi)
  };
  void save_history_from(const Particles& p);
  // The stages of build().
  // The rows of a list, to build the next one from.
  struct RowsView {
    const std::uint32_t *start, *end, *j;
    std::size_t n;
    // Where pair (i, q) is in these rows, or kNotCarried (i may be new since).
    std::uint32_t index_of(std::size_t i, std::uint32_t q) const {
      if (i < n)
        for (std::uint32_t o = start[i]; o < end[i]; ++o)
          if (j[o] == q) return o;
      return kNotCarried;
    }
  };
  struct OldLists {
    std::vector<std::uint32_t> start, end, j;
    std::vector<Vec3> hist;
    std::vector<std::uint8_t> touch;
    RowsView view() const { return {start.data(), end.data(), j.data(), end.size()}; }
    std::uint32_t index_of(std::size_t i, std::uint32_t q) const { return view().index_of(i, q); }
  };
  // A pair of a row in moved_row, ordered as find_pairs' walk lists them.
  struct RankedPair {
    int rank;                 // where the partner's cell comes in the walk
    std::uint32_t j, from;    // partner, index in the old list
    bool operator<(const RankedPair& o) const { return rank != o.rank ? rank < o.rank : j < o.j; }
  };
  // Per thread of a build: the rows it made, and its scratch.
  struct RowPart {
    std::vector<std::uint32_t> j;                   // its rows' partners, end to end
    std::vector<std::uint32_t> from;                // moved_row: their slots in the old list
    std::vector<std::uint32_t> run;                 // the searches: a run's partners
    std::vector<RankedPair> row;                    // moved_row: a row
    std::vector<std::uint32_t> slot;                // build_reverse_index: its pairs per partner
    std::vector<std::pair<std::uint32_t, std::uint32_t>> found;  // find_pairs_with_a_moved: its pairs
  };
  template <class Unit>
  void for_each_unit(std::size_t units, std::size_t work, Unit&& unit);
  template <class Row>
  void fill_rows(std::size_t n, bool with_from, Row&& row);
  void lay_out_rows(std::size_t n, bool with_from, std::size_t run_rows);
  void write_block(std::size_t b0, std::size_t b1, const RowPart& part, std::uint32_t at, const std::uint32_t* rel_end,
                   std::uint32_t first, std::uint32_t last, bool with_from);
  void lay_out_in_cell_order(const Particles& p, const CellGrid& grid);
  void find_pairs(const Particles& p, const CellGrid& grid);
  void find_pairs_with_a_moved(const Particles& p, const CellGrid& grid);
  bool search_moved(const Particles& p, const CellGrid& grid);
  void moved_row(const Particles& p, const CellGrid& grid, const RowsView& old, std::size_t i, RowPart& part) const;
  void rows_of_moved(const Particles& p, const CellGrid& grid, const RowsView& old);
  bool edit_in_place(const Particles& p, const CellGrid& grid);
  void find_carried_from(const OldLists& old);
  void carry_by_id(const Particles& p);
  void carry_through_permutation(const OldLists& old);
  void build_reverse_index(std::size_t n);

  double skin_;
  std::size_t width_;
  std::vector<std::uint32_t> start_, end_, i_, j_, rstart_, rpair_;
  std::vector<Vec3> hist_;
  std::vector<std::uint8_t> touch_;
  // For each slot the last build wrote, the slot its pair had before, or kNotCarried; whole_:
  // every slot was written, else only those in the blocks rewritten_ (slot ranges).
  std::vector<std::uint32_t> carried_from_;
  bool carried_ = false, whole_ = true;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> rewritten_;
  bool room_ = false;  // the last build left room in each block (built with `partial`)
  std::vector<Vec3> x_at_build_;
  std::vector<SavedContact> saved_;
  std::vector<Vec3> saved_hist_;
  bool saved_valid_ = false;
  // Since permute(): each particle's index in the lists, kNotCarried for one they do not know.
  std::vector<std::uint32_t> index_before_;
  bool permuted_ = false;
  std::size_t builds_ = 0;
  std::size_t partial_builds_ = 0;
  bool last_partial_ = false;
  std::uint64_t generation_ = 0;
  std::vector<RowPart> parts_;                                 // scratch of a build, one per thread
  // fill_rows on a team: rows in runs of kRowRun, each made by some thread (run_part_), at
  // run_at_ in its part, to go at run_base_ in the list.
  static constexpr std::size_t kRowRun = 1024;
  static_assert(kRowRun % kBlockRows == 0, "a run of rows is whole blocks");
  std::vector<std::uint32_t> run_part_, run_at_;
  // lay_out_rows: where each block's rows begin in their part, and in the list.
  std::vector<std::uint32_t> block_at_, block_base_;
  // edit_in_place: rows that change, the blocks that hold them, where each such block's new rows
  // are (part, place in it), its slots [first, end), and each row's end in its part.
  std::vector<std::uint8_t> dirty_;
  std::vector<std::uint32_t> dirty_blocks_, dirty_part_, dirty_at_, dirty_first_, dirty_end_, row_end_;
  std::vector<Vec3> spare_hist_;
  std::vector<std::uint8_t> spare_touch_;
  std::vector<std::uint8_t> moved_;                            // scratch of a partial build
  std::vector<std::uint32_t> moved_list_;                      // scratch: the moved, in index order
  std::vector<std::uint32_t> found_partner_;                   // scratch: the pairs with a moved member,
  std::vector<std::uint32_t> found_start_;                     // by owner (owner i's at found_start_[i])
  // Each particle's cell at the last build (built with `partial`; none after a load or a
  // permutation) and at this one, packed: a partial build keeps the order of a row it only
  // removes pairs from unless the row's owner or a partner is in another cell now (the grid's
  // corner moved with the particles' box), recelled_.
  std::vector<std::uint64_t> cell_key_, cell_now_;
  std::vector<std::uint8_t> recelled_;
  CellGrid grid_;                                    // the last build's (scratch)
  std::vector<Vec3> cell_x_;                         // scratch of find_pairs: the grid's members'
  std::vector<double> cell_r_;                       // positions and radii in cell order
  std::vector<std::uint32_t> moving_before_;         // scratch of find_pairs: moving members before m
                                                     // (member m is fixed when it adds none)
  std::vector<std::uint8_t> cell_moved_;             // scratch of a partial build: moved_ in cell order
};

template <class T>
void NeighborList::carry(std::vector<T>& a, std::size_t w, std::vector<T>& spare) const {
  const std::size_t slots = j_.size();
  if (whole_) {
    spare.resize(slots * w);
    copy_carried(carried_from_.data(), slots, a.data(), w ? a.size() / w : 0, spare.data(), w);
    a.swap(spare);
    return;
  }
  if (a.size() != slots * w) throw std::logic_error("NeighborList::carry: an array not of the list before");
  // Each rewritten block from a copy of itself: its pairs were in it before.
  const std::size_t m = rewritten_.size();
  parallel_team(m * kBlockRows, [&](std::size_t me, std::size_t team) {
    std::vector<T> before;
    for (std::size_t r = m * me / team, e = m * (me + 1) / team; r < e; ++r) {
      const std::uint32_t s = rewritten_[r].first, t = rewritten_[r].second;
      before.assign(a.begin() + static_cast<std::ptrdiff_t>(w * s), a.begin() + static_cast<std::ptrdiff_t>(w * t));
      for (std::uint32_t k = s; k < t; ++k) {
        const std::uint32_t o = carried_from_[k];
        for (std::size_t c = 0; c < w; ++c) a[w * k + c] = o == kNotCarried ? T{} : before[w * (o - s) + c];
      }
    }
  });
}

}  // namespace hscell::dem
