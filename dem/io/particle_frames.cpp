#include "dem/io/particle_frames.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "common/csv_table.hpp"
#include "dem/io/lammps_files.hpp"

namespace hscell::dem {

std::vector<std::size_t> id_order(const Particles& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

std::vector<int> contact_counts(const World& w) {
  const Particles& p = w.particles();
  const NeighborList& nl = w.neighbors();
  std::vector<int> n(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = nl.begin(i); k < nl.end(i); ++k)
      if (nl.touching()[k]) ++n[i], ++n[nl.partner()[k]];
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const Wall& wall : w.walls())
      if (!p.fixed[i] && wall.reaches(p.x[i], p.radius[i])) ++n[i];
  return n;
}

Box particle_box(const World& w) {
  const Particles& p = w.particles();
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = {std::min(lo.x, p.x[i].x), std::min(lo.y, p.x[i].y), std::min(lo.z, p.x[i].z)};
    hi = {std::max(hi.x, p.x[i].x), std::max(hi.y, p.x[i].y), std::max(hi.z, p.x[i].z)};
  }
  return {lo - Vec3{1, 1, 1}, hi + Vec3{1, 1, 1}};
}

std::string dump_frame(const World& w, const Box& box) {
  const Particles& p = w.particles();
  const std::vector<int> nc = contact_counts(w);
  auto g = [](double v) { return format_double(v); };
  std::ostringstream out;
  out << "ITEM: TIMESTEP\n" << w.steps() << "\nITEM: NUMBER OF ATOMS\n" << p.size() << "\nITEM: BOX BOUNDS ff ff ff\n";
  out << g(box.lo.x) << " " << g(box.hi.x) << "\n" << g(box.lo.y) << " " << g(box.hi.y) << "\n" << g(box.lo.z) << " "
      << g(box.hi.z) << "\n";
  out << "ITEM: ATOMS " << kDumpColumns << "\n";
  for (std::size_t i : id_order(p)) {
    out << p.id[i] + 1 << ' ' << (p.fixed[i] ? kFixedAtomType : kMovingAtomType) << ' ' << g(p.radius[i]);
    for (Vec3 v : {p.x[i], p.v[i], p.omega[i], p.f[i]}) out << ' ' << g(v.x) << ' ' << g(v.y) << ' ' << g(v.z);
    out << ' ' << nc[i] << ' ' << int(p.fixed[i] != 0) << '\n';
  }
  return out.str();
}

VtkPolyData particles_polydata(const World& w) {
  const Particles& p = w.particles();
  const std::vector<int> nc = contact_counts(w);
  const std::vector<std::size_t> order = id_order(p);
  std::vector<double> xyz, radius, v, omega, f;
  std::vector<std::int64_t> id, type, fixed, contacts;
  for (std::size_t i : order) {
    for (auto [to, a] : {std::pair{&xyz, p.x[i]}, std::pair{&v, p.v[i]}, std::pair{&omega, p.omega[i]}, std::pair{&f, p.f[i]}})
      to->insert(to->end(), {a.x, a.y, a.z});
    radius.push_back(p.radius[i]);
    id.push_back(static_cast<std::int64_t>(p.id[i]) + 1);
    type.push_back(p.fixed[i] ? kFixedAtomType : kMovingAtomType);
    fixed.push_back(p.fixed[i] != 0);
    contacts.push_back(nc[i]);
  }
  VtkPolyData d(std::move(xyz));
  d.vertices();
  d.point_array("id", 1, std::move(id));
  d.point_array("type", 1, std::move(type));
  d.point_array("radius", 1, std::move(radius));
  d.point_array("fixed", 1, std::move(fixed));
  d.point_array("contacts", 1, std::move(contacts));
  d.point_array("velocity", 3, std::move(v));
  d.point_array("omega", 3, std::move(omega));
  d.point_array("force", 3, std::move(f));
  d.time_value(w.time());
  return d;
}

}  // namespace hscell::dem
