#include "dem/io/run_writers.hpp"

#include <algorithm>

#include "common/csv_table.hpp"

namespace hscell::dem {

namespace {

ResumableOfstream open_stream(const std::filesystem::path& path, std::optional<std::uint64_t> resume_bytes) {
  return resume_bytes ? ResumableOfstream(path, *resume_bytes) : ResumableOfstream(path);
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& path, const std::vector<std::int64_t>& ids,
                                   std::optional<std::uint64_t> resume_bytes)
    : file_(open_stream(path, resume_bytes)) {
  for (auto id : ids) ids_.insert(static_cast<std::uint64_t>(id));
  if (!resume_bytes) file_.stream() << "step,t,id,x,y,z,vx,vy,vz,wx,wy,wz\n";
}

void TrajectoryWriter::write(const World& w) {
  const Particles& p = w.particles();
  // Rows in id order, whatever the arrays' order; ids 1-based, as in the dumps and LAMMPS.
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (ids_.empty() || ids_.count(p.id[i] + 1)) order.push_back({p.id[i] + 1, i});
  std::sort(order.begin(), order.end());
  auto& out = file_.stream();
  const std::string head = std::to_string(w.steps()) + "," + format_double(w.time()) + ",";
  for (auto [id, i] : order) {
    out << head << id;
    for (Vec3 v : {p.x[i], p.v[i], p.omega[i]})
      out << ',' << format_double(v.x) << ',' << format_double(v.y) << ',' << format_double(v.z);
    out << '\n';
  }
}

WallsWriter::WallsWriter(const std::filesystem::path& path, std::optional<std::uint64_t> resume_bytes)
    : file_(open_stream(path, resume_bytes)) {
  if (!resume_bytes) file_.stream() << "step,t,wall,Fx,Fy,Fz\n";
}

void WallsWriter::write(const World& w) {
  auto& out = file_.stream();
  for (std::size_t k = 0; k < w.walls().size(); ++k) {
    Vec3 f = k < w.wall_loads().size() ? w.wall_loads()[k].total() : Vec3{};
    out << w.steps() << ',' << format_double(w.time()) << ',' << w.walls()[k].name << ',' << format_double(f.x) << ','
        << format_double(f.y) << ',' << format_double(f.z) << '\n';
  }
}

}  // namespace hscell::dem
