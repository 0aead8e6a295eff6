#include "dem/flight_group.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hscell::dem {
namespace {

// The height above which the moving grains lie beyond a horizontal gap of at least `width`,
// the highest such gap under the topmost grain; -infinity when there is none.
double gap_floor(const Particles& p, const std::vector<Vec3>& x, double width) {
  const std::size_t n = p.size();
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (std::size_t i = 0; i < n; ++i) {
    // A grain gone wild (the watchdog stops the run at its next look): no group.
    if (!std::isfinite(x[i].z)) return -std::numeric_limits<double>::infinity();
    zmin = std::min(zmin, x[i].z), zmax = std::max(zmax, x[i].z);
  }
  if (!(zmax - zmin > 2.0 * width) || !std::isfinite(zmax - zmin)) return -std::numeric_limits<double>::infinity();
  const std::size_t bins = std::min<std::size_t>(static_cast<std::size_t>((zmax - zmin) / width) + 1, 4 * n + 16);
  const double inv = static_cast<double>(bins) / (zmax - zmin) * (1.0 - 1e-12);
  std::vector<std::uint32_t> count(bins, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[static_cast<std::size_t>((x[i].z - zmin) * inv)];
  // Down from the top: past the top cluster, to the first empty bin; the group is what is above it.
  std::size_t b = bins - 1;
  while (b > 0 && count[b] > 0) --b;
  if (b == 0) return -std::numeric_limits<double>::infinity();
  return zmin + static_cast<double>(b) / inv;
}

}  // namespace

void FlightGroup::form(const Particles& p, const std::vector<Vec3>& x, const std::vector<Wall>& walls, double skin) {
  members_.clear();
  member_.assign(p.size(), 0);
  walls_.clear();
  along_x_limited_ = false;
  reach_ = 0.0;
  if (x.size() != p.size()) return;  // particles added since the build: the next step rebuilds
  double rmax = 0.0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double floor = gap_floor(p, x, 2.0 * rmax + skin);
  if (!std::isfinite(floor)) return;
  double lowest_member = std::numeric_limits<double>::infinity(), highest_other = -lowest_member;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (x[i].z > floor && !p.fixed[i]) {
      members_.push_back(i);
      lowest_member = std::min(lowest_member, x[i].z);
    } else {
      highest_other = std::max(highest_other, x[i].z);
    }
  }
  // The group may move until a member could touch a grain across the gap: each side moves by
  // less than half the skin from its own reference, the group by `reach_` on top.
  reach_ = (lowest_member - highest_other) - 2.0 * rmax - skin;
  if (members_.empty() || !(reach_ > 0.5 * skin)) {
    members_.clear();
    reach_ = 0.0;
    return;
  }
  for (const std::uint32_t i : members_) member_[i] = 1;
  for (const Wall& w : walls) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const std::uint32_t i : members_) {
      if (w.reaches(x[i], p.radius[i], skin)) continue;  // a candidate: its wall contact is computed every step
      if (!w.covers(x[i], skin)) along_x_limited_ = true;
      else clearance = std::min(clearance, w.gap(x[i]) - p.radius[i]);
    }
    walls_.push_back({w.normal, clearance});
  }
}

bool FlightGroup::group_needs_rebuild(const Particles& p, const NeighborList& nl) const {
  if (members_.empty()) return false;
  const std::vector<Vec3>& x = nl.positions_at_build();
  const double half = 0.5 * nl.skin(), limit2 = half * half;
  const Vec3 group = p.x[members_[0]] - x[members_[0]];
  for (const std::uint32_t i : members_)
    if (norm2((p.x[i] - x[i]) - group) > limit2) return true;
  if (norm(group) > reach_) return true;
  // A member that was not a wall's candidate comes nearer the wall by at most half the skin
  // beyond the group's own approach, and must stay off it.
  for (const WallClearance& w : walls_)
    if (half - dot(group, w.normal) >= w.clearance) return true;
  return along_x_limited_ && std::abs(group.x) >= half;
}

}  // namespace hscell::dem
