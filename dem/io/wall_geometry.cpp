#include "dem/io/wall_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace hscell::dem {

std::vector<Vec3> clip_plane_to_box(Vec3 point, Vec3 normal, const Box& box) {
  const Vec3 c[8] = {{box.lo.x, box.lo.y, box.lo.z}, {box.hi.x, box.lo.y, box.lo.z}, {box.lo.x, box.hi.y, box.lo.z},
                     {box.hi.x, box.hi.y, box.lo.z}, {box.lo.x, box.lo.y, box.hi.z}, {box.hi.x, box.lo.y, box.hi.z},
                     {box.lo.x, box.hi.y, box.hi.z}, {box.hi.x, box.hi.y, box.hi.z}};
  // The 12 edges, as pairs of corners that differ in one coordinate.
  const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  const double size = norm(box.hi - box.lo), eps = 1e-12 * size;
  std::vector<Vec3> pts;
  auto add = [&](Vec3 q) {
    for (const Vec3& o : pts)
      if (norm(o - q) <= 1e-9 * size) return;
    pts.push_back(q);
  };
  for (const auto& e : edges) {
    const Vec3 a = c[e[0]], b = c[e[1]];
    const double da = dot(a - point, normal), db = dot(b - point, normal);
    if (std::abs(da) <= eps) add(a);
    if (std::abs(db) <= eps) add(b);
    if ((da < -eps && db > eps) || (da > eps && db < -eps)) add(a + (b - a) * (da / (da - db)));
  }
  if (pts.size() < 3) return {};
  // In order of angle about the centroid, in a basis of the plane.
  Vec3 mid{};
  for (const Vec3& q : pts) mid += q;
  mid = mid * (1.0 / static_cast<double>(pts.size()));
  const Vec3 helper = std::abs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  Vec3 u = cross(normal, helper);
  u = u * (1.0 / norm(u));
  const Vec3 v = cross(normal, u);
  std::sort(pts.begin(), pts.end(), [&](Vec3 p, Vec3 q) {
    return std::atan2(dot(p - mid, v), dot(p - mid, u)) < std::atan2(dot(q - mid, v), dot(q - mid, u));
  });
  return pts;
}

VtkPolyData walls_polydata(const std::vector<Wall>& walls, const Box& box) {
  std::vector<double> xyz;
  std::vector<std::vector<std::int64_t>> polys;
  std::vector<std::int64_t> index;
  std::vector<double> normals;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall& w = walls[k];
    Box b = box;
    b.hi.x = std::min(b.hi.x, w.x_max);
    std::vector<std::int64_t> cell;
    for (const Vec3& q : clip_plane_to_box(w.point, w.normal, b)) {
      cell.push_back(static_cast<std::int64_t>(xyz.size() / 3));
      xyz.insert(xyz.end(), {q.x, q.y, q.z});
    }
    if (cell.empty()) continue;
    polys.push_back(std::move(cell));
    index.push_back(static_cast<std::int64_t>(k) + 1);
    normals.insert(normals.end(), {w.normal.x, w.normal.y, w.normal.z});
  }
  VtkPolyData d(std::move(xyz));
  d.polys(std::move(polys));
  d.cell_array("wall", 1, std::move(index));
  d.cell_array("normal", 3, std::move(normals));
  return d;
}

}  // namespace hscell::dem
