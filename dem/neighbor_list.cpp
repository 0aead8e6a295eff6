#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "dem/carry.hpp"
#include "dem/cell_grid.hpp"
#include "dem/parallel.hpp"

namespace hscell::dem {

void NeighborList::permute(const std::vector<std::uint32_t>& order) {
  cell_key_.clear();  // by index
  if (saved_valid_) return;  // carried by ids: they travel with the particles
  const std::size_t listed = start_.empty() ? 0 : start_.size() - 1;
  std::vector<std::uint32_t> before(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t o = order[k];
    before[k] = permuted_ ? (o < index_before_.size() ? index_before_[o] : kNotCarried) : (o < listed ? o : kNotCarried);
  }
  index_before_.swap(before);
  permuted_ = true;
}

void NeighborList::save_history(const Particles& p) {
  // After a first permutation the list's indices are stale: what was saved (or the indices the
  // particles had) still holds.
  if (saved_valid_ || permuted_) return;
  save_history_from(p);
  saved_valid_ = true;
}

void NeighborList::save_history_from(const Particles& p) {
  saved_.clear();
  saved_hist_.clear();
  const std::size_t n = std::min(p.size(), start_.empty() ? 0 : start_.size() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = start_[i]; k < end_[i]; ++k) {
      if (!touch_[k]) continue;
      std::uint64_t a = p.id[i], b = p.id[j_[k]];
      saved_.push_back({std::min(a, b), std::max(a, b), saved_hist_.size()});
      for (std::size_t c = 0; c < width_; ++c) saved_hist_.push_back(a < b ? hist_[width_ * k + c] : -hist_[width_ * k + c]);
    }
  }
  std::sort(saved_.begin(), saved_.end(),
            [](const SavedContact& u, const SavedContact& v) { return u.lo != v.lo ? u.lo < v.lo : u.hi < v.hi; });
}

void NeighborList::build(const Particles& p, bool partial) {
  // With the same indices as at the last build (particles only appended since), a pair is under
  // the same owner before and after, so its history is found in the owner's old list; after a
  // permutation, by ids.
  const bool by_index = !saved_valid_ && !permuted_ && !start_.empty() && start_.size() <= p.size() + 1;
  const bool through_permutation = permuted_ && !saved_valid_;
  ++builds_;
  ++generation_;

  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  CellGrid& grid = grid_;  // kept: its arrays are not allocated anew each build
  grid.fill(p.x, 2.0 * rmax + skin_);
  if (partial) {
    cell_now_.resize(p.size());
    parallel_for(p.size(), [&](std::size_t i) {
      int c[3];
      grid.coords(p.x[i], c);
      cell_now_[i] = static_cast<std::uint64_t>(c[0]) | static_cast<std::uint64_t>(c[1]) << 21 | static_cast<std::uint64_t>(c[2]) << 42;
    });
  }
  const bool moved_only =
      partial && by_index && x_at_build_.size() + 1 == start_.size() && end_.size() == x_at_build_.size() && search_moved(p, grid);
  // In place when nobody was added and every block has room for its new rows.
  const bool in_place = moved_only && room_ && p.size() == x_at_build_.size() && edit_in_place(p, grid);
  last_partial_ = moved_only;
  if (moved_only) ++partial_builds_;
  room_ = partial;
  carried_ = by_index;
  whole_ = !in_place;

  OldLists old;
  if (!in_place) {
    if (by_index || through_permutation) {
      old.start.swap(start_);
      old.end.swap(end_);
      old.j.swap(j_);
    }
    if (through_permutation) {
      old.hist.swap(hist_);
      old.touch.swap(touch_);
    } else if (!by_index && !saved_valid_) {
      save_history_from(p);
    }
    if (moved_only) rows_of_moved(p, grid, old.view());
    else find_pairs(p, grid);
    if (by_index && !moved_only) find_carried_from(old);
  }
  if (by_index) {
    // The histories follow the list as any per-pair array does (carried_from_ is known).
    carry(hist_, width_, spare_hist_);
    carry(touch_, 1, spare_touch_);
  } else {
    carried_from_.clear();
    hist_.clear();  // free slots and pairs not found stay zero
    hist_.resize(j_.size() * width_);
    touch_.clear();
    touch_.resize(j_.size());
    if (through_permutation) carry_through_permutation(old);
    else carry_by_id(p);
  }
  if (partial) cell_key_.swap(cell_now_);
  else cell_key_.clear();
  saved_valid_ = false;
  permuted_ = false;
  index_before_.clear();
  saved_.clear();
  saved_hist_.clear();
  build_reverse_index(p.size());
  x_at_build_.resize(p.size());
  parallel_for(p.size(), [&](std::size_t i) { x_at_build_[i] = p.x[i]; });
}

namespace {

// Calls run(m0, m1) for each of the nine rows of three cells along x around x's cell (dz, then
// dy): the grid's members m0..m1 of a row are contiguous, so a search streams them.
template <class Run>
void for_each_row_run(const CellGrid& grid, Vec3 x, Run&& run) {
  int c[3];
  grid.coords(x, c);
  const int x0 = std::max(c[0] - 1, 0), x1 = std::min(c[0] + 1, grid.nx() - 1);
  for (int cz = c[2] - 1; cz <= c[2] + 1; ++cz) {
    if (cz < 0 || cz >= grid.nz()) continue;
    for (int cy = c[1] - 1; cy <= c[1] + 1; ++cy) {
      if (cy < 0 || cy >= grid.ny()) continue;
      run(grid.start(grid.index(x0, cy, cz)), grid.start(grid.index(x1, cy, cz) + 1));
    }
  }
}

// The members k in [m0, m1) (cell order) closer to x than r + cell_r[k] + skin for which
// keep(k, member) holds, written to run.data()[0, count): both searches' inner loop. Branch-free:
// whether a member is a partner follows no pattern a predictor learns.
template <class Keep>
std::size_t near_members(const std::vector<std::uint32_t>& members, const std::vector<Vec3>& cell_x,
                         const std::vector<double>& cell_r, std::uint32_t m0, std::uint32_t m1, Vec3 x, double r,
                         double skin, std::vector<std::uint32_t>& run, Keep&& keep) {
  if (run.size() < m1 - m0) run.resize(2 * (m1 - m0));
  std::uint32_t* out = run.data();
  std::size_t found = 0;
  for (std::uint32_t k = m0; k < m1; ++k) {
    const std::uint32_t q = members[k];
    const double cut = r + cell_r[k] + skin;
    const bool near = norm2(x - cell_x[k]) < cut * cut;
    out[found] = q;
    found += near & keep(k, q);
  }
  return found;
}

// A partial build pays when at most this share of the particles has moved.
constexpr double kPartialShare = 0.5;

}  // namespace

// unit(u, me) for each u in [0, units), each taken by whichever thread of a team is free (all
// on this thread when `work` is small), to make rows into parts_[me], cleared first.
template <class Unit>
void NeighborList::for_each_unit(std::size_t units, std::size_t work, Unit&& unit) {
  parts_.resize(static_cast<std::size_t>(std::max(omp_get_max_threads(), 1)));
  auto clear = [](RowPart& part) { part.j.clear(), part.from.clear(); };
  if (!worth_a_team(work)) {
    clear(parts_[0]);
    for (std::size_t u = 0; u < units; ++u) unit(u, std::size_t{0});
    return;
  }
  std::atomic<std::size_t> next{0};
  parallel_team(work, [&](std::size_t me, std::size_t) {
    clear(parts_[me]);
    for (std::size_t u; (u = next.fetch_add(1, std::memory_order_relaxed)) < units;) unit(u, me);
  });
}

// start_, end_, j_ and i_ (and carried_from_, with_from) from row(i, part), which appends
// particle i's partners to part.j (and the index each had in the old list to part.from). On a
// team the threads make runs of rows, each into its own part; the runs are then laid end to end
// in order of i, so that the list depends neither on the number of threads nor on who made which
// run; each pair's owner is written as its run is laid (one pass over the pairs, not two).
template <class Row>
void NeighborList::fill_rows(std::size_t n, bool with_from, Row&& row) {
  start_.assign(n + 1, 0);
  end_.resize(n);
  // Runs of rows taken in turn by whichever thread is free: in a pour the rows of the surface,
  // whose grains moved, cost several times those of the buried pile (split in halves, the thread
  // with the surface took twice as long on a 40 000-grain pile).
  const std::size_t run_rows = worth_a_team(n) ? kRowRun : std::max<std::size_t>(n, 1);
  const std::size_t runs = (n + run_rows - 1) / run_rows;
  run_part_.assign(runs, 0);
  run_at_.assign(runs, 0);
  // end_[i]: where row i ends in its part, for now.
  auto make_run = [&](std::size_t r, std::size_t me) {
    RowPart& part = parts_[me];
    run_part_[r] = static_cast<std::uint32_t>(me);
    run_at_[r] = static_cast<std::uint32_t>(part.j.size());
    for (std::size_t i = r * run_rows, e = std::min(n, (r + 1) * run_rows); i < e; ++i) {
      row(i, part);
      end_[i] = static_cast<std::uint32_t>(part.j.size());
    }
  };
  for_each_unit(runs, n, make_run);
  lay_out_rows(n, with_from, run_rows);
}

namespace {

// The slots a block of rows gets for `used` pairs when room is left: an eighth more, and a few.
std::uint32_t with_room(std::uint32_t used) { return used + used / 8 + 8; }

}  // namespace

// The rows made by fill_rows, block by block in order of i (each block's rows are one stretch of
// one part), with room at the end of each block when room_.
void NeighborList::lay_out_rows(std::size_t n, bool with_from, std::size_t run_rows) {
  const std::size_t blocks = (n + kBlockRows - 1) / kBlockRows;
  block_at_.resize(blocks);
  block_base_.resize(blocks + 1);
  std::uint32_t base = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t b0 = b * kBlockRows, b1 = std::min(n, b0 + kBlockRows);
    const std::uint32_t at = b0 % run_rows == 0 ? run_at_[b0 / run_rows] : end_[b0 - 1];
    const std::uint32_t used = end_[b1 - 1] - at;
    block_at_[b] = at;
    block_base_[b] = base;
    base += room_ ? with_room(used) : used;
  }
  block_base_[blocks] = base;
  j_.resize(base);
  i_.resize(base);
  if (with_from) carried_from_.resize(base);
  parallel_for(blocks, n, [&](std::size_t b) {
    const std::size_t b0 = b * kBlockRows, b1 = std::min(n, b0 + kBlockRows);
    write_block(b0, b1, parts_[run_part_[b0 / run_rows]], block_at_[b], end_.data(), block_base_[b], block_base_[b + 1],
                with_from);
  });
  start_[n] = base;
}

// The rows of particles [b0, b1), made into `part` from `at` on (row i ending at rel_end[i]
// there), written to the slots [first, last), the rest of which are left free. rel_end may be
// end_ itself: each row's is read before it is written.
void NeighborList::write_block(std::size_t b0, std::size_t b1, const RowPart& part, std::uint32_t at,
                               const std::uint32_t* rel_end, std::uint32_t first, std::uint32_t last, bool with_from) {
  const std::uint32_t used = rel_end[b1 - 1] - at;
  std::copy(part.j.begin() + at, part.j.begin() + at + used, j_.begin() + first);
  std::fill(j_.begin() + first + used, j_.begin() + last, kFree);
  if (with_from) {
    std::copy(part.from.begin() + at, part.from.begin() + at + used, carried_from_.begin() + first);
    std::fill(carried_from_.begin() + first + used, carried_from_.begin() + last, kNotCarried);
  }
  std::uint32_t row_begin = first;
  for (std::size_t i = b0; i < b1; ++i) {
    start_[i] = row_begin;
    const std::uint32_t row_end = rel_end[i] - at + first;
    std::fill(i_.begin() + row_begin, i_.begin() + row_end, static_cast<std::uint32_t>(i));
    end_[i] = row_end;
    row_begin = row_end;
  }
  std::fill(i_.begin() + row_begin, i_.begin() + last, kFree);
}

// The grid's members' positions and radii, and how many moving ones come before each, in cell
// order, so that a search streams them (the three cells of a row along x are one run of
// members: find_pairs' order is dz, then dy, then dx, members in index order).
void NeighborList::lay_out_in_cell_order(const Particles& p, const CellGrid& grid) {
  const std::size_t n = p.size();
  const std::vector<std::uint32_t>& members = grid.members();
  cell_x_.resize(n);
  cell_r_.resize(n);
  moving_before_.resize(n + 1);
  parallel_for(n, [&](std::size_t m) {
    cell_x_[m] = p.x[members[m]];
    cell_r_[m] = p.radius[members[m]];
  });
  moving_before_[0] = 0;
  for (std::size_t m = 0; m < n; ++m) moving_before_[m + 1] = moving_before_[m] + !p.fixed[members[m]];
}

// Every pair (i < j, not both fixed) closer than their radii and the skin, from a cell grid.
void NeighborList::find_pairs(const Particles& p, const CellGrid& grid) {
  const std::size_t n = p.size();
  const std::vector<std::uint32_t>& members = grid.members();
  lay_out_in_cell_order(p, grid);
  fill_rows(n, false, [&](std::size_t i, RowPart& part) {
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    const bool fixed_i = p.fixed[i];
    for_each_row_run(grid, xi, [&](std::uint32_t m0, std::uint32_t m1) {
      // A fixed grain pairs only with moving ones: most of a rough bottom has none near.
      if (fixed_i && moving_before_[m1] == moving_before_[m0]) return;
      const std::size_t found =
          near_members(members, cell_x_, cell_r_, m0, m1, xi, ri, skin_, part.run, [&](std::uint32_t m, std::uint32_t j) {
            const bool fixed_m = moving_before_[m + 1] == moving_before_[m];
            return (j > i) & !(fixed_i & fixed_m);
          });
      part.j.insert(part.j.end(), part.run.data(), part.run.data() + found);
    });
  });
}

// found_partner_: the partners of the pairs with a moved member, once each (a pair of two moved
// ones from the lower's search), by owner, found_start_ where each owner's begin. Each thread
// searches a run of the moved; the pairs are then put in place by owner (a counting sort: a full
// sort of them was a third of the search). Within an owner they come in no set order: a row that
// gained pairs is put in find_pairs' order after. A team whenever the pile is large: a search of
// even a thousand moved grains is a millisecond.
void NeighborList::find_pairs_with_a_moved(const Particles& p, const CellGrid& grid) {
  const std::size_t n = p.size();
  lay_out_in_cell_order(p, grid);
  const std::vector<std::uint32_t>& members = grid.members();
  cell_moved_.resize(n);
  parallel_for(n, [&](std::size_t k) { cell_moved_[k] = moved_[members[k]]; });
  parts_.resize(static_cast<std::size_t>(std::max(omp_get_max_threads(), 1)));
  std::size_t teams = 1;
  parallel_team(n, [&](std::size_t me, std::size_t team) {
    if (me == 0) teams = team;
    RowPart& part = parts_[me];
    part.found.clear();
    for (std::size_t a = moved_list_.size() * me / team, e = moved_list_.size() * (me + 1) / team; a < e; ++a) {
      const std::uint32_t m = moved_list_[a];
      const Vec3 xm = p.x[m];
      const double rm = p.radius[m];
      const bool fixed_m = p.fixed[m];
      for_each_row_run(grid, xm, [&](std::uint32_t m0, std::uint32_t m1) {
        const std::size_t found =
            near_members(members, cell_x_, cell_r_, m0, m1, xm, rm, skin_, part.run, [&](std::uint32_t k, std::uint32_t q) {
              const bool fixed_q = moving_before_[k + 1] == moving_before_[k];
              return (q != m) & !(cell_moved_[k] & (q < m)) & !(fixed_m & fixed_q);
            });
        const std::uint32_t* out = part.run.data();
        for (std::size_t f = 0; f < found; ++f) part.found.push_back(m < out[f] ? std::pair{m, out[f]} : std::pair{out[f], m});
      });
    }
  });
  // Counted by owner into [o + 2], summed so that [o + 1] is where owner o's begin; placing each
  // pair at [o + 1]++ leaves [o] where owner o's begin, for every o.
  found_start_.assign(n + 2, 0);
  for (std::size_t t = 0; t < teams; ++t)
    for (const auto& f : parts_[t].found) ++found_start_[f.first + 2];
  for (std::size_t i = 0; i < n; ++i) found_start_[i + 2] += found_start_[i + 1];
  found_partner_.resize(found_start_[n + 1]);
  for (std::size_t t = 0; t < teams; ++t)
    for (const auto& f : parts_[t].found) found_partner_[found_start_[f.first + 1]++] = f.second;
}

// Which particles have moved since the last build (bit for bit: asleep, or fixed, have not), and
// found_partner_: every pair with one of them. False, and nothing searched, when too many have
// moved for a partial build to pay.
bool NeighborList::search_moved(const Particles& p, const CellGrid& grid) {
  const std::size_t n = p.size(), n_old = x_at_build_.size();
  moved_.resize(n);
  parallel_for(n, [&](std::size_t i) {
    if (i >= n_old) return void(moved_[i] = 1);
    const Vec3 a = p.x[i], b = x_at_build_[i];
    moved_[i] = !(a.x == b.x && a.y == b.y && a.z == b.z);
  });
  recelled_.resize(n);
  parallel_for(n, [&](std::size_t i) { recelled_[i] = i >= cell_key_.size() || cell_key_[i] != cell_now_[i]; });
  parallel_select(n, moved_list_, [&](std::size_t m) { return moved_[m] != 0; });
  if (static_cast<double>(moved_list_.size()) > kPartialShare * static_cast<double>(n)) return false;
  find_pairs_with_a_moved(p, grid);
  return true;
}

// Row i of the list from `old` (the last build's) and what search_moved found: a pair of two
// particles that have not moved since is there as it was. The order within the row is then
// find_pairs' walk in this grid (by the cells of owner and partner, then the partner's index): a
// row that gained a pair is put in that order, and so is one whose owner or a partner is in
// another cell than at the last build (the grid's corner moves with the particles' box); a row
// that only kept pairs among grains in the same cells has the order it had. Each pair's slot in
// the old list goes to part.from.
void NeighborList::moved_row(const Particles& p, const CellGrid& grid, const RowsView& old, std::size_t i,
                             RowPart& part) const {
  std::vector<std::uint32_t>& out = part.j;
  std::vector<std::uint32_t>& from = part.from;
  const std::size_t row_begin = out.size();
  bool rerank = recelled_[i] != 0;
  if (!moved_[i])
    for (std::uint32_t o = old.start[i]; o < old.end[i]; ++o) {
      const std::uint32_t j = old.j[o];
      if (moved_[j]) continue;
      out.push_back(j), from.push_back(o);
      rerank = rerank || recelled_[j];
    }
  rerank = rerank || found_start_[i] < found_start_[i + 1];
  for (std::uint32_t f = found_start_[i]; f < found_start_[i + 1]; ++f) {
    out.push_back(found_partner_[f]);
    from.push_back(old.index_of(i, found_partner_[f]));
  }
  if (!rerank) return;
  // Where b's cell comes in find_pairs' walk over the 27 cells around a's (dz, then dy, then dx):
  // with the members of a cell in index order, (rank, j) is the order of a row's pairs.
  int ci[3];
  grid.coords(p.x[i], ci);
  auto walk_rank = [&](std::uint32_t j) {
    int b[3];
    grid.coords(p.x[j], b);
    return ((b[2] - ci[2] + 1) * 3 + (b[1] - ci[1] + 1)) * 3 + (b[0] - ci[0] + 1);
  };
  std::vector<RankedPair>& row = part.row;
  row.clear();
  bool in_order = true;
  for (std::size_t k = row_begin; k < out.size(); ++k) {
    row.push_back({walk_rank(out[k]), out[k], from[k]});
    in_order = in_order && (row.size() < 2 || row[row.size() - 2] < row.back());
  }
  if (!in_order) {
    std::sort(row.begin(), row.end());
    for (std::size_t k = 0; k < row.size(); ++k) out[row_begin + k] = row[k].j, from[row_begin + k] = row[k].from;
  }
}

// Every row anew from the old list (moved_row), laid out whole.
void NeighborList::rows_of_moved(const Particles& p, const CellGrid& grid, const RowsView& old) {
  fill_rows(p.size(), true, [&](std::size_t i, RowPart& part) { moved_row(p, grid, old, i, part); });
}

// Only the blocks whose rows change, rewritten where they are (with the same particles): the rows
// of the moved and of those in another cell now, those that gain a pair and those that held a
// moved partner or one in another cell (found through the reverse index, still the last build's). Each block's new rows are made by
// whichever thread is free; false, and nothing written, when a block has no room for them.
bool NeighborList::edit_in_place(const Particles& p, const CellGrid& grid) {
  const std::size_t n = p.size();
  const RowsView now{start_.data(), end_.data(), j_.data(), n};
  dirty_.assign(n, 0);
  auto mark = [&](std::uint32_t i) { std::atomic_ref<std::uint8_t>(dirty_[i]).store(1, std::memory_order_relaxed); };
  parallel_for(moved_list_.size(), [&](std::size_t a) {
    const std::uint32_t m = moved_list_[a];
    mark(m);
    for (std::uint32_t r = rstart_[m]; r < rstart_[m + 1]; ++r) mark(i_[rpair_[r]]);
  });
  parallel_for(n, [&](std::size_t i) {
    if (found_start_[i] < found_start_[i + 1]) mark(static_cast<std::uint32_t>(i));
    if (!recelled_[i]) return;
    mark(static_cast<std::uint32_t>(i));
    for (std::uint32_t r = rstart_[i]; r < rstart_[i + 1]; ++r) mark(i_[rpair_[r]]);
  });
  const std::size_t blocks = (n + kBlockRows - 1) / kBlockRows;
  parallel_select(blocks, dirty_blocks_, [&](std::size_t b) {
    for (std::size_t i = b * kBlockRows, e = std::min(n, i + kBlockRows); i < e; ++i)
      if (dirty_[i]) return true;
    return false;
  });
  const std::size_t m = dirty_blocks_.size();
  dirty_part_.resize(m);
  dirty_at_.resize(m);
  row_end_.resize(n);
  for_each_unit(m, m * kBlockRows, [&](std::size_t d, std::size_t me) {
    RowPart& part = parts_[me];
    dirty_part_[d] = static_cast<std::uint32_t>(me);
    dirty_at_[d] = static_cast<std::uint32_t>(part.j.size());
    for (std::size_t i = dirty_blocks_[d] * kBlockRows, e = std::min(n, i + kBlockRows); i < e; ++i) {
      moved_row(p, grid, now, i, part);
      row_end_[i] = static_cast<std::uint32_t>(part.j.size());
    }
  });
  dirty_first_.resize(m);
  dirty_end_.resize(m);
  for (std::size_t d = 0; d < m; ++d) {
    const std::size_t b0 = dirty_blocks_[d] * kBlockRows, b1 = std::min(n, b0 + kBlockRows);
    dirty_first_[d] = start_[b0];
    dirty_end_[d] = start_[b1];  // the next block's first slot (start_[n]: the end)
    if (row_end_[b1 - 1] - dirty_at_[d] > dirty_end_[d] - dirty_first_[d]) return false;
  }
  carried_from_.resize(j_.size());
  rewritten_.resize(m);
  parallel_for(m, m * kBlockRows, [&](std::size_t d) {
    const std::size_t b0 = dirty_blocks_[d] * kBlockRows, b1 = std::min(n, b0 + kBlockRows);
    write_block(b0, b1, parts_[dirty_part_[d]], dirty_at_[d], row_end_.data(), dirty_first_[d], dirty_end_[d], true);
    rewritten_[d] = {dirty_first_[d], dirty_end_[d]};
  });
  return true;
}

// Same indices as the last build, all searched anew: where each pair was in its owner's old row
// (a partial build knows it already). carry() then copies every pair's history whole, since a
// pair that does not touch has a zero history (each step clears it).
void NeighborList::find_carried_from(const OldLists& old) {
  carried_from_.assign(j_.size(), kNotCarried);  // free slots too
  parallel_for(start_.size() - 1, [&](std::size_t i) {
    for (std::uint32_t k = start_[i]; k < end_[i]; ++k) carried_from_[k] = old.index_of(i, j_[k]);
  });
}

// After a permutation (or with nothing saved): histories saved by the id pair, turned when the
// owner changed sides; every other pair cleared.
void NeighborList::carry_by_id(const Particles& p) {
  const std::size_t w = width_;
  parallel_for(p.size(), [&](std::size_t i) {
    for (std::uint32_t k = start_[i]; k < end_[i]; ++k) {
      std::uint64_t a = p.id[i], b = p.id[j_[k]];
      bool flip = a > b;
      SavedContact key{flip ? b : a, flip ? a : b, 0};
      auto it = std::lower_bound(saved_.begin(), saved_.end(), key, [](const SavedContact& u, const SavedContact& v) {
        return u.lo != v.lo ? u.lo < v.lo : u.hi < v.hi;
      });
      const bool found = it != saved_.end() && it->lo == key.lo && it->hi == key.hi;
      for (std::size_t c = 0; c < w; ++c) {
        const Vec3 h = found ? saved_hist_[it->at + c] : Vec3{};
        hist_[w * k + c] = found && flip ? -h : h;
      }
      touch_[k] = found;
    }
  });
}

// After permutations: pair (i, j) was pair (a, b) of the old lists, a and b the indices i and j
// had, under the lower of them; its history turns when the owner changed sides. Every pair is
// written (the same values carry_by_id finds).
void NeighborList::carry_through_permutation(const OldLists& old) {
  const std::size_t w = width_;
  const std::size_t known = index_before_.size();
  parallel_for(start_.size() - 1, [&](std::size_t i) {
    const std::uint32_t a = i < known ? index_before_[i] : kNotCarried;
    for (std::uint32_t k = start_[i]; k < end_[i]; ++k) {
      const std::uint32_t j = j_[k];
      const std::uint32_t b = j < known ? index_before_[j] : kNotCarried;
      const bool both = a != kNotCarried && b != kNotCarried;
      const std::uint32_t o = both ? old.index_of(std::min(a, b), std::max(a, b)) : kNotCarried;
      const bool touching = o != kNotCarried && old.touch[o];
      const bool flip = a > b;
      for (std::size_t c = 0; c < w; ++c) {
        const Vec3 h = touching ? old.hist[w * o + c] : Vec3{};
        hist_[w * k + c] = touching && flip ? -h : h;
      }
      touch_[k] = touching;
    }
  });
}

// For each particle, the pairs in which it is the partner, in pair order. On a team each thread
// counts a run of the pairs by partner; a particle's slots are then the first part's, the
// second's, ..., so the index is the same on any number of threads.
void NeighborList::build_reverse_index(std::size_t n) {
  rstart_.assign(n + 1, 0);
  parts_.resize(static_cast<std::size_t>(std::max(omp_get_max_threads(), 1)));
  if (!worth_a_team(n)) {
    for (std::uint32_t j : j_)
      if (j != kFree) ++rstart_[j + 1];
    for (std::size_t i = 0; i < n; ++i) rstart_[i + 1] += rstart_[i];
    rpair_.resize(rstart_[n]);
    std::vector<std::uint32_t>& fill = parts_[0].slot;
    fill.assign(rstart_.begin(), rstart_.end() - 1);
    for (std::uint32_t k = 0; k < j_.size(); ++k)
      if (j_[k] != kFree) rpair_[fill[j_[k]]++] = k;
    return;
  }
  const std::size_t pairs = j_.size();
  std::size_t teams = 1;
  parallel_team(n, [&](std::size_t me, std::size_t team) {
    if (me == 0) teams = team;
    std::vector<std::uint32_t>& count = parts_[me].slot;
    count.assign(n, 0);
    for (std::size_t k = pairs * me / team, e = pairs * (me + 1) / team; k < e; ++k)
      if (j_[k] != kFree) ++count[j_[k]];
  });
  parallel_for(n, [&](std::size_t j) {
    std::uint32_t before = 0;
    for (std::size_t t = 0; t < teams; ++t) {
      const std::uint32_t c = parts_[t].slot[j];
      parts_[t].slot[j] = before;  // now part t's first slot for j, after rstart_[j]
      before += c;
    }
    rstart_[j + 1] = before;
  });
  for (std::size_t i = 0; i < n; ++i) rstart_[i + 1] += rstart_[i];
  rpair_.resize(rstart_[n]);
  parallel_for(teams, n, [&](std::size_t t) {
    std::vector<std::uint32_t>& slot = parts_[t].slot;
    for (std::size_t k = pairs * t / teams, e = pairs * (t + 1) / teams; k < e; ++k)
      if (j_[k] != kFree) rpair_[rstart_[j_[k]] + slot[j_[k]]++] = static_cast<std::uint32_t>(k);
  });
}

void NeighborList::save(BinaryWriter& out) const {
  if (saved_valid_ || permuted_) throw std::logic_error("NeighborList::save between a permutation and a rebuild");
  out.pod(skin_);
  out.vec(start_);
  out.vec(i_);
  out.vec(j_);
  out.vec(rstart_);
  out.vec(rpair_);
  out.vec(hist_);
  out.vec(touch_);
  out.vec(x_at_build_);
  out.pod<std::uint64_t>(builds_);
}

void NeighborList::load(BinaryReader& in) {
  in.pod(skin_);
  in.vec(start_);
  in.vec(i_);
  in.vec(j_);
  in.vec(rstart_);
  in.vec(rpair_);
  in.vec(hist_);
  in.vec(touch_);
  in.vec(x_at_build_);
  builds_ = in.pod<std::uint64_t>();
  ++generation_;
  last_partial_ = false;
  cell_key_.clear();
  saved_valid_ = false;
  permuted_ = false;
  index_before_.clear();
  const std::size_t n = x_at_build_.size();
  if (start_.size() != n + 1 || rstart_.size() != n + 1 || i_.size() != j_.size() || hist_.size() != j_.size() * width_ ||
      touch_.size() != j_.size() || rpair_.size() > j_.size() || (n && start_[n] != j_.size()))
    in.fail("inconsistent neighbour list");
  for (std::size_t i = 0; i < n; ++i)
    if (start_[i] > start_[i + 1]) in.fail("inconsistent neighbour list");
  for (std::size_t k = 0; k < j_.size(); ++k)
    if ((j_[k] >= n || i_[k] >= n) && !(j_[k] == kFree && i_[k] == kFree)) in.fail("neighbour index out of range");
  for (std::uint32_t k : rpair_)
    if (k >= j_.size() || j_[k] == kFree) in.fail("neighbour index out of range");
  // Each row ends where the next begins, or at its block's free slots.
  end_.resize(n);
  parallel_for(n, [&](std::size_t i) {
    std::uint32_t e = start_[i];
    while (e < start_[i + 1] && i_[e] == i) ++e;
    end_[i] = e;
  });
  carried_ = false;
  whole_ = true;
  room_ = false;
}

std::vector<std::uint32_t> NeighborList::cell_order(const Particles& p, SortOrder sort) const {
  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  CellGrid grid;
  grid.fill(p.x, 2.0 * rmax + skin_);
  // Interleaved bits of the cell coordinates (21 each): cells near in space are near on the
  // curve in all three directions, not only along x as in the grid's own row order.
  auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  // Slabs: the axes from the grid's longest side to its shortest, the key their cell coordinates
  // in that order (21 bits each).
  const int n[3] = {grid.nx(), grid.ny(), grid.nz()};
  int axis[3] = {0, 1, 2};
  std::stable_sort(axis, axis + 3, [&](int a, int b) { return n[a] > n[b]; });
  std::vector<std::uint64_t> key(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    int c[3];
    grid.coords(p.x[i], c);
    auto at = [&](int a) { return static_cast<std::uint64_t>(c[a]) & 0x1fffff; };
    key[i] = sort == SortOrder::slabs
                 ? at(axis[0]) << 42 | at(axis[1]) << 21 | at(axis[2])
                 : spread(static_cast<std::uint64_t>(c[0])) | spread(static_cast<std::uint64_t>(c[1])) << 1 |
                       spread(static_cast<std::uint64_t>(c[2])) << 2;
  }
  std::vector<std::uint32_t> order(p.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace hscell::dem
