#include "dem/io/snapshots.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "dem/io/lammps_files.hpp"

namespace hscell::dem {
namespace {

std::vector<std::size_t> id_order(const Particles& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

std::string g(double v) { return format_double(v); }

}  // namespace

std::vector<ParticleSpec> world_particles(const World& w) {
  const Particles& p = w.particles();
  std::vector<ParticleSpec> out;
  for (std::size_t i : id_order(p)) out.push_back({p.x[i], p.v[i], p.omega[i], 2 * p.radius[i], p.mass[i], p.fixed[i] != 0});
  return out;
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
      if (!p.fixed[i] && dot(p.x[i] - wall.point, wall.normal) < p.radius[i] && p.x[i].x <= wall.x_max) ++n[i];
  return n;
}

void write_dump_snapshot(const std::filesystem::path& path, const World& w) {
  const Particles& p = w.particles();
  std::vector<int> nc = contact_counts(w);
  std::ostringstream out;
  out << "ITEM: TIMESTEP\n" << w.steps() << "\nITEM: NUMBER OF ATOMS\n" << p.size() << "\nITEM: BOX BOUNDS ff ff ff\n";
  Vec3 lo{0, 0, 0}, hi{1, 1, 1};
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = {std::min(lo.x, p.x[i].x), std::min(lo.y, p.x[i].y), std::min(lo.z, p.x[i].z)};
    hi = {std::max(hi.x, p.x[i].x), std::max(hi.y, p.x[i].y), std::max(hi.z, p.x[i].z)};
  }
  out << g(lo.x - 1) << " " << g(hi.x + 1) << "\n" << g(lo.y - 1) << " " << g(hi.y + 1) << "\n" << g(lo.z - 1) << " " << g(hi.z + 1) << "\n";
  out << "ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz fx fy fz contacts\n";
  for (std::size_t i : id_order(p)) {
    out << p.id[i] + 1 << ' ' << (p.fixed[i] ? kFixedAtomType : kMovingAtomType) << ' ' << g(p.radius[i]);
    for (Vec3 v : {p.x[i], p.v[i], p.omega[i], p.f[i]}) out << ' ' << g(v.x) << ' ' << g(v.y) << ' ' << g(v.z);
    out << ' ' << nc[i] << '\n';
  }
  write_file_atomic(path, out.str());
}

void write_vtk_snapshot(const std::filesystem::path& path, const World& w) {
  const Particles& p = w.particles();
  std::vector<int> nc = contact_counts(w);
  std::vector<std::size_t> order = id_order(p);
  std::ostringstream out;
  out << "# vtk DataFile Version 3.0\nhscell particles at step " << w.steps() << "\nASCII\nDATASET POLYDATA\nPOINTS "
      << p.size() << " double\n";
  for (std::size_t i : order) out << g(p.x[i].x) << ' ' << g(p.x[i].y) << ' ' << g(p.x[i].z) << '\n';
  out << "POINT_DATA " << p.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i : order) out << g(p.radius[i]) << '\n';
  out << "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i : order) out << p.id[i] << '\n';
  out << "SCALARS contacts int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i : order) out << nc[i] << '\n';
  out << "SCALARS fixed int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i : order) out << int(p.fixed[i]) << '\n';
  for (auto [name, arr] : {std::pair{"velocity", &p.v}, std::pair{"force", &p.f}, std::pair{"omega", &p.omega}}) {
    out << "VECTORS " << name << " double\n";
    for (std::size_t i : order) out << g((*arr)[i].x) << ' ' << g((*arr)[i].y) << ' ' << g((*arr)[i].z) << '\n';
  }
  write_file_atomic(path, out.str());
}

void write_data_snapshot(const std::filesystem::path& path, const World& w) {
  write_file_atomic(path, lammps_data(world_particles(w)));
}

}  // namespace hscell::dem
