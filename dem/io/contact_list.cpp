#include "dem/io/contact_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/csv_table.hpp"

namespace hscell::dem {
namespace {

bool at_coulomb_limit(Vec3 fn, Vec3 ft, double mu) { return norm(ft) >= (1.0 - 1e-9) * mu * norm(fn); }

}  // namespace

std::vector<ContactRow> contact_list(const World& w) {
  const Particles& p = w.particles();
  const NeighborList& nl = w.neighbors();
  const PairForceBuffer& buf = w.pair_forces();
  const double mu = w.config().pair.mu;
  std::vector<ContactRow> pairs, walls;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k) {
      if (!nl.touching()[k]) continue;
      std::size_t a = i, b = nl.partner()[k];
      Vec3 f = buf.force[k];  // on i
      if (p.id[b] < p.id[a]) std::swap(a, b), f = -f;
      const Vec3 del = p.x[a] - p.x[b];
      const double d = norm(del);
      const Vec3 n = del * (1.0 / d);
      ContactRow r;
      r.id1 = p.id[a] + 1, r.id2 = p.id[b] + 1;
      r.overlap = p.radius[a] + p.radius[b] - d;
      r.point = p.x[a] - n * (p.radius[a] - 0.5 * r.overlap);
      r.fn_signed = dot(f, n);
      r.fn = n * r.fn_signed;
      r.ft = f - r.fn;
      r.sliding = at_coulomb_limit(r.fn, r.ft, mu);
      r.x1 = p.x[a], r.x2 = p.x[b];
      pairs.push_back(r);
    }
  const WallCandidates& cand = w.wall_candidates();
  if (!cand.recording) throw std::logic_error("contact_list: wall contacts are not recorded (World::record_wall_contacts)");
  for (std::size_t k = 0; k < w.walls().size() && k < cand.record.size(); ++k) {
    const Wall& wall = w.walls()[k];
    for (std::size_t m = 0; m < cand.record[k].size(); ++m) {
      const WallCandidates::Kept& c = cand.record[k][m];
      if (!c.touching) continue;
      const std::size_t i = cand.of_wall[k][m];
      const double h = wall.gap(p.x[i]);
      ContactRow r;
      r.id1 = p.id[i] + 1;
      r.wall = static_cast<int>(k) + 1;
      r.overlap = p.radius[i] - h;
      r.point = wall.foot(p.x[i], h);
      r.fn = c.normal, r.ft = c.tangential;
      r.fn_signed = dot(c.normal, wall.normal);
      r.sliding = at_coulomb_limit(r.fn, r.ft, wall.params.mu);
      r.x1 = p.x[i], r.x2 = r.point;
      walls.push_back(r);
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const ContactRow& a, const ContactRow& b) {
    return a.id1 != b.id1 ? a.id1 < b.id1 : a.id2 < b.id2;
  });
  std::sort(walls.begin(), walls.end(), [](const ContactRow& a, const ContactRow& b) {
    return a.id1 != b.id1 ? a.id1 < b.id1 : a.wall < b.wall;
  });
  pairs.insert(pairs.end(), walls.begin(), walls.end());
  return pairs;
}

namespace {

std::string local_frame(const World& w, const std::vector<ContactRow>& rows, const Box& box, bool at_walls,
                        const char* columns) {
  auto g = [](double v) { return format_double(v); };
  std::size_t count = 0;
  for (const ContactRow& r : rows) count += (r.wall != 0) == at_walls;
  std::ostringstream out;
  out << "ITEM: TIMESTEP\n" << w.steps() << "\nITEM: NUMBER OF ENTRIES\n" << count << "\nITEM: BOX BOUNDS ff ff ff\n";
  out << g(box.lo.x) << " " << g(box.hi.x) << "\n" << g(box.lo.y) << " " << g(box.hi.y) << "\n" << g(box.lo.z) << " "
      << g(box.hi.z) << "\n";
  out << "ITEM: ENTRIES " << columns << "\n";
  for (const ContactRow& r : rows) {
    if ((r.wall != 0) != at_walls) continue;
    out << r.id1 << ' ' << (at_walls ? static_cast<std::uint64_t>(r.wall) : r.id2);
    out << ' ' << g(r.point.x) << ' ' << g(r.point.y) << ' ' << g(r.point.z) << ' ' << g(r.fn_signed) << ' ' << g(norm(r.ft));
    for (Vec3 v : {r.fn, r.ft}) out << ' ' << g(v.x) << ' ' << g(v.y) << ' ' << g(v.z);
    out << ' ' << g(r.overlap) << ' ' << int(r.sliding) << '\n';
  }
  return out.str();
}

}  // namespace

std::string contacts_dump_frame(const World& w, const std::vector<ContactRow>& rows, const Box& box) {
  return local_frame(w, rows, box, false, kContactColumns);
}

std::string wall_contacts_dump_frame(const World& w, const std::vector<ContactRow>& rows, const Box& box) {
  return local_frame(w, rows, box, true, kWallContactColumns);
}

VtkPolyData contacts_polydata(const World& w, const std::vector<ContactRow>& rows) {
  std::vector<double> xyz, fn, ft, fnv, ftv, overlap, point;
  std::vector<std::int64_t> ends, id1, id2, wall, sliding;
  for (const ContactRow& r : rows) {
    const auto at = static_cast<std::int64_t>(xyz.size() / 3);
    xyz.insert(xyz.end(), {r.x1.x, r.x1.y, r.x1.z, r.x2.x, r.x2.y, r.x2.z});
    ends.insert(ends.end(), {at, at + 1});
    id1.push_back(static_cast<std::int64_t>(r.id1));
    id2.push_back(static_cast<std::int64_t>(r.id2));
    wall.push_back(r.wall);
    fn.push_back(r.fn_signed);
    ft.push_back(norm(r.ft));
    fnv.insert(fnv.end(), {r.fn.x, r.fn.y, r.fn.z});
    ftv.insert(ftv.end(), {r.ft.x, r.ft.y, r.ft.z});
    overlap.push_back(r.overlap);
    sliding.push_back(r.sliding);
    point.insert(point.end(), {r.point.x, r.point.y, r.point.z});
  }
  VtkPolyData d(std::move(xyz));
  d.lines(std::move(ends));
  d.cell_array("id1", 1, std::move(id1));
  d.cell_array("id2", 1, std::move(id2));
  d.cell_array("wall", 1, std::move(wall));
  d.cell_array("fn", 1, std::move(fn));
  d.cell_array("ft", 1, std::move(ft));
  d.cell_array("force_n", 3, std::move(fnv));
  d.cell_array("force_t", 3, std::move(ftv));
  d.cell_array("overlap", 1, std::move(overlap));
  d.cell_array("sliding", 1, std::move(sliding));
  d.cell_array("point", 3, std::move(point));
  d.time_value(w.time());
  return d;
}

}  // namespace hscell::dem
