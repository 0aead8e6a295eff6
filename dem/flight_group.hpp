#pragma once
// A batch released from the box falls in one piece, its grains keeping their places relative to
// one another, and LAMMPS's rebuild test (some grain moved more than half the skin since the
// last build) would rebuild the whole neighbour list every few steps of that fall. The flight
// group makes the test relative for such a group: at a build, the moving grains above a
// horizontal gap wider than a contact and the skin form the group; until the next build a
// member's displacement is measured from the group's (its first member's), and the group as a
// whole may move as far as the gap and its clearance from the walls allow before a grain could
// touch one that the build did not list. The list stays complete: every pair and wall contact
// that touches is in it (test FlightGroup.ListsEveryContactOfABatchFallingOntoAPile).
#include <cstdint>
#include <vector>

#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/wall.hpp"

namespace hscell::dem {

class FlightGroup {
 public:
  // At a build, from the positions the list was built with (none formed when no gap is wide
  // enough, e.g. with grain walls up the whole height).
  void form(const Particles& p, const std::vector<Vec3>& x_built, const std::vector<Wall>& walls, double skin);
  // The list must be rebuilt when a grain moved more than half the skin (a member: from the
  // group) or the group moved too far: the members, whom LAMMPS's test (NeighborList's
  // RebuildWatch) leaves out (null without a group), and the group's own test (after LAMMPS's,
  // on a list that is not stale).
  const std::uint8_t* exempt() const { return members_.empty() ? nullptr : member_.data(); }
  bool group_needs_rebuild(const Particles& p, const NeighborList& nl) const;
  std::size_t size() const { return members_.size(); }

 private:
  std::vector<std::uint32_t> members_;  // in index order
  std::vector<std::uint8_t> member_;    // per particle
  double reach_ = 0.0;                  // how far the group may move before it could touch a grain across the gap
  struct WallClearance {
    Vec3 normal;
    double clearance;  // the least (gap - radius) of the members that are not the wall's candidates
  };
  std::vector<WallClearance> walls_;
  bool along_x_limited_ = false;  // a member is out of a bounded plane's x range: the group may not move in x
};

}  // namespace hscell::dem
