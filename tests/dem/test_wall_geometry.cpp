// walls.vtp's polygons (dem/io/wall_geometry.hpp): a plane clipped to a box, on a face, tilted,
// beside it, and the bottom plate ending at its x_max.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/io/wall_geometry.hpp"

using namespace hscell::dem;

namespace {

// Area of a planar polygon given in order.
double area(const std::vector<Vec3>& p) {
  Vec3 s{};
  for (std::size_t k = 0; k < p.size(); ++k) s += cross(p[k], p[(k + 1) % p.size()]);
  return 0.5 * norm(s);
}

const Box kCell{{0, 0, 0}, {20, 6, 15}};

}  // namespace

TEST(WallGeometry, APlaneOnAFaceOfTheBoxIsThatFace) {
  const auto bottom = clip_plane_to_box({0, 0, 0}, {0, 0, 1}, kCell);
  ASSERT_EQ(bottom.size(), 4u);
  EXPECT_NEAR(area(bottom), 20.0 * 6.0, 1e-12);
  for (const Vec3& q : bottom) EXPECT_EQ(q.z, 0.0);
  const auto rear = clip_plane_to_box({0, 6, 0}, {0, -1, 0}, kCell);
  ASSERT_EQ(rear.size(), 4u);
  EXPECT_NEAR(area(rear), 20.0 * 15.0, 1e-12);
}

TEST(WallGeometry, ATiltedPlaneGivesItsSectionInOrder) {
  // x + z = 10 cuts the box in a rectangle 6 wide and 10 sqrt(2) long.
  const double r = 1.0 / std::sqrt(2.0);
  const auto cut = clip_plane_to_box({10, 0, 0}, {r, 0, r}, kCell);
  ASSERT_EQ(cut.size(), 4u);
  EXPECT_NEAR(area(cut), 6.0 * 10.0 * std::sqrt(2.0), 1e-9);
  // A plane through a corner region: a triangle, x + y + z = 2.
  const double t = 1.0 / std::sqrt(3.0);
  const auto corner = clip_plane_to_box({2, 0, 0}, {t, t, t}, kCell);
  ASSERT_EQ(corner.size(), 3u);
  EXPECT_NEAR(area(corner), std::sqrt(3.0) / 2.0 * 4.0, 1e-9);  // equilateral, side 2 sqrt(2)
  // In order: every edge of a convex polygon turns the same way.
  const auto n = cross(cut[1] - cut[0], cut[2] - cut[1]);
  for (std::size_t k = 0; k < cut.size(); ++k)
    EXPECT_GT(dot(n, cross(cut[(k + 1) % 4] - cut[k], cut[(k + 2) % 4] - cut[(k + 1) % 4])), 0.0);
}

TEST(WallGeometry, APlaneBesideTheBoxHasNoPolygonAndThePlateEndsAtItsXMax) {
  EXPECT_TRUE(clip_plane_to_box({0, 0, -1}, {0, 0, 1}, kCell).empty());
  Wall plate{"bottom", {0, 0, 0}, {0, 0, 1}, 12.0, {}};
  Wall spacer{"spacer", {0, 0, 0}, {1, 0, 0}, INFINITY, {}};
  Wall outside{"outside", {0, 0, 30}, {0, 0, 1}, INFINITY, {}};
  const hscell::VtkPolyData d = walls_polydata({plate, spacer, outside}, kCell);
  const std::string xml = d.xml();
  EXPECT_NE(xml.find("NumberOfPoints=\"8\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPolys=\"2\""), std::string::npos);
  const auto cut = clip_plane_to_box(plate.point, plate.normal, Box{kCell.lo, {12, 6, 15}});
  EXPECT_NEAR(area(cut), 12.0 * 6.0, 1e-12);
}
