#include "dem/io/profile_output.hpp"

#include "common/csv_table.hpp"
#include "dem/scene_rough_walls.hpp"

namespace hscell::dem {

DepthProfileSpec profile_spec(const Scene& s) {
  DepthProfileSpec spec;
  spec.x0 = s.output.profile_x0;
  spec.x1 = s.output.profile_x1;
  spec.thickness = s.cell.w;
  spec.width = s.output.profile_width;
  // The rough layer's grains sit on the plate: depths and heights are measured from its top.
  spec.floor = floor_height(s);
  return spec;
}

void write_depth_profile(const std::filesystem::path& path, const DepthProfile& prof) {
  CsvTable t({"z", "sigma_zz", "height", "sigma_zz_kinetic"});
  // From the surface down, as the continuum models write their profiles.
  for (std::size_t g = prof.height.size(); g-- > 0;)
    t.add_row({prof.depth[g], prof.sigma_zz[g], prof.height[g], prof.sigma_zz_kinetic[g]});
  t.write_atomic(path);
}

}  // namespace hscell::dem
