#include "dem/io/snapshots.hpp"

#include <sstream>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "dem/io/lammps_files.hpp"
#include "dem/io/particle_frames.hpp"

namespace hscell::dem {
namespace {

std::string g(double v) { return format_double(v); }

}  // namespace

std::vector<ParticleSpec> world_particles(const World& w) {
  const Particles& p = w.particles();
  std::vector<ParticleSpec> out;
  for (std::size_t i : id_order(p)) out.push_back({p.x[i], p.v[i], p.omega[i], 2 * p.radius[i], p.mass[i], p.fixed[i] != 0});
  return out;
}

void write_dump_snapshot(const std::filesystem::path& path, const World& w) {
  write_file_atomic(path, dump_frame(w, particle_box(w)));
}

void write_vtk_snapshot(const std::filesystem::path& path, const World& w) {
  const Particles& p = w.particles();
  std::vector<int> nc = contact_counts(w);
  std::vector<std::size_t> order = id_order(p);
  std::ostringstream out;
  out << "# vtk DataFile Version 3.0\nhscell particles at step " << w.steps() << "\nASCII\nDATASET POLYDATA\nPOINTS "
      << p.size() << " double\n";
  for (std::size_t i : order) out << g(p.x[i].x) << ' ' << g(p.x[i].y) << ' ' << g(p.x[i].z) << '\n';
  // A vertex per point: without cells, most ParaView views draw nothing.
  out << "VERTICES " << p.size() << ' ' << 2 * p.size() << '\n';
  for (std::size_t k = 0; k < p.size(); ++k) out << "1 " << k << '\n';
  out << "POINT_DATA " << p.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i : order) out << g(p.radius[i]) << '\n';
  // 1-based, as the dumps' (LAMMPS's) ids.
  out << "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i : order) out << p.id[i] + 1 << '\n';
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
  // The grains' own ids (1-based), as the dumps and frames show them: after grains were removed
  // numbering 1 to n would give a grain another id in final.data than in frames/.
  std::vector<std::uint64_t> ids;
  for (std::size_t i : id_order(w.particles())) ids.push_back(w.particles().id[i] + 1);
  write_file_atomic(path, lammps_data(world_particles(w), nullptr, &ids));
}

}  // namespace hscell::dem
