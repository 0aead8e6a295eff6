#pragma once
// Verlet list with a skin over a cell grid: a half list (each pair once, under the lower index)
// in CSR form, with each pair's contact history beside it: history_width() Vec3s per pair, as
// many as the contact evaluator's kHistoryWidth. The history survives rebuilds (found in the
// owner's old row), sorting and removal of particles (through the indices they had, permute()).
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "dem/cell_grid.hpp"
#include "dem/particles.hpp"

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
  void build(const Particles& p, bool partial = false);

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
  std::uint32_t end(std::size_t i) const { return start_[i + 1]; }
  const std::vector<std::uint32_t>& offsets() const { return start_; }  // begin(i) for i = 0..n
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
  // For each pair of the last build, the index it had in the list before, or kNotCarried; empty
  // when the last build followed a permutation (histories were then carried through it).
  static constexpr std::uint32_t kNotCarried = 0xffffffffu;
  const std::vector<std::uint32_t>& carried_from() const { return carried_from_; }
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

  // The order of particles along a Morton (Z-order) curve through the cells of the list's grid,
  // ties in index order: for sorting the arrays for locality.
  std::vector<std::uint32_t> cell_order(const Particles& p) const;

 private:
  struct SavedContact {
    std::uint64_t lo, hi;  // ids
    std::size_t at;        // its history in saved_hist_, oriented from hi to lo (del = x_lo - x_hi)
  };
  void save_history_from(const Particles& p);
  // The stages of build().
  struct OldLists {
    std::vector<std::uint32_t> start, j;
    std::vector<Vec3> hist;
    std::vector<std::uint8_t> touch;
    // Where pair (i, j) was in these lists, or kNotCarried (i may be new since).
    std::uint32_t index_of(std::size_t i, std::uint32_t j) const {
      if (i + 1 < start.size())
        for (std::uint32_t o = start[i]; o < start[i + 1]; ++o)
          if (this->j[o] == j) return o;
      return kNotCarried;
    }
  };
  // A pair of a row in find_pairs_of_moved, ordered as find_pairs' walk lists them.
  struct RankedPair {
    int rank;                 // where the partner's cell comes in the walk
    std::uint32_t j, from;    // partner, index in the old list
    bool operator<(const RankedPair& o) const { return rank != o.rank ? rank < o.rank : j < o.j; }
  };
  // Per thread of a build: the rows it made, and its scratch.
  struct RowPart {
    std::vector<std::uint32_t> j;                   // its rows' partners, end to end
    std::vector<std::uint32_t> from;                // find_pairs_of_moved: their indices in the old list
    std::vector<std::uint32_t> run;                 // the searches: a run's partners
    std::vector<RankedPair> row;                    // find_pairs_of_moved: a row
    std::vector<std::uint32_t> slot;                // build_reverse_index: its pairs per partner
    std::vector<std::pair<std::uint32_t, std::uint32_t>> found;  // find_pairs_of_moved: its pairs
  };
  template <class Row>
  void fill_rows(std::size_t n, bool with_from, Row&& row);
  void lay_out_in_cell_order(const Particles& p, const CellGrid& grid);
  void find_pairs(const Particles& p, const CellGrid& grid);
  void find_pairs_with_a_moved(const Particles& p, const CellGrid& grid);
  bool find_pairs_of_moved(const Particles& p, const CellGrid& grid, const OldLists& old);
  void carry_by_index(const OldLists& old, bool origins_known);
  void carry_by_id(const Particles& p);
  void carry_through_permutation(const OldLists& old);
  void build_reverse_index(std::size_t n);

  double skin_;
  std::size_t width_;
  std::vector<std::uint32_t> start_, i_, j_, rstart_, rpair_;
  std::vector<Vec3> hist_;
  std::vector<std::uint8_t> touch_;
  std::vector<std::uint32_t> carried_from_;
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
  std::vector<std::uint32_t> run_part_, run_at_, run_base_;
  std::vector<std::uint8_t> moved_;                            // scratch of a partial build
  std::vector<std::uint32_t> moved_list_;                      // scratch: the moved, in index order
  std::vector<std::uint32_t> found_partner_;                   // scratch: the pairs with a moved member,
  std::vector<std::uint32_t> found_start_;                     // by owner (owner i's at found_start_[i])
  // The lattice of the last build's grid (none after a load): a partial build on the same
  // lattice (CellGrid::Lattice) keeps the order of a row it only removes pairs from.
  std::optional<CellGrid::Lattice> last_grid_;
  CellGrid grid_;                                    // the last build's (scratch)
  std::vector<Vec3> cell_x_;                         // scratch of find_pairs: the grid's members'
  std::vector<double> cell_r_;                       // positions and radii in cell order
  std::vector<std::uint32_t> moving_before_;         // scratch of find_pairs: moving members before m
                                                     // (member m is fixed when it adds none)
  std::vector<std::uint8_t> cell_moved_;             // scratch of a partial build: moved_ in cell order
};

}  // namespace hscell::dem
