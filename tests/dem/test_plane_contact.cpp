// A [[plane]] with its own grain-wall law (scene_world.hpp, plane_contact): the bounce on it is
// the analytic one of its own law, not of [wall]'s; the time-step bound, the checks, the scene
// file and the LAMMPS export all take the plane's law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "common/input_error.hpp"
#include "dem/io/lammps_files.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_world.hpp"

using namespace hscell::dem;

namespace {

// One grain moving down at speed 1 onto the plane z = 0 (its own law: soft, lightly damped) and
// a second plane far to the side with [wall]'s law, which the grain never reaches.
const char* kScene = R"(protocol = "free"
gravity = [0, 0, 0]
[run]
duration = 1.0
dt = 0.0005
[[plane]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]
kn = 500.0
gamma_n = 10.0
mu = 0.0
[[plane]]
name = "far"
point = [50, 0, 0]
normal = [-1, 0, 0]
[[particle]]
x = [0, 0, 0.6]
v = [0, 0, -1]
)";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PlaneContact, TheGrainBouncesOffAPlaneByThePlanesOwnLaw) {
  Scene s = load_scene_text(kScene, "s");
  validate_scene(s);
  World w = make_world(s);
  ASSERT_EQ(w.walls().size(), 2u);
  EXPECT_EQ(w.walls()[0].params.kn, 500.0);
  EXPECT_EQ(w.walls()[0].params.kt, 500.0 * 2.0 / 7.0);  // kt follows the plane's own kn
  EXPECT_EQ(w.walls()[1].params.kn, s.wall.kn);         // the other plane keeps [wall]'s
  w.setup();
  double touched = -1, left = -1;
  while (w.time() < 1.0 && left < 0) {
    w.step();
    const bool in = w.particles().x[0].z < 0.5;
    if (in && touched < 0) touched = w.time();
    if (!in && touched >= 0) left = w.time();
  }
  ASSERT_GT(left, 0.0);
  // omega = sqrt(kn/m - gamma_n^2/4), t_c = pi/omega, e = exp(-gamma_n t_c/2), m_eff = m = 1.
  const double omega = std::sqrt(500.0 - 25.0), tc = std::numbers::pi / omega;
  EXPECT_NEAR(left - touched, tc, 2 * s.run.dt);
  EXPECT_NEAR(w.particles().v[0].z, std::exp(-10.0 * tc / 2.0), 0.01);
  // By [wall]'s law (kn 2000, gamma_n 50) the grain would come back at 0.12, in 0.085.
  EXPECT_GT(w.particles().v[0].z, 0.3);
}

TEST(PlaneContact, BoundsChecksFileAndExportTakeThePlanesLaw) {
  const Scene plain = [] {
    Scene s = load_scene_text(kScene, "s");
    resolve_defaults(s);
    return s;
  }();
  // A stiffer plane lowers the time-step bound below [wall]'s.
  Scene stiff = plain;
  stiff.planes[0].own.kn = 2.0e5;
  EXPECT_LT(stability_limit_dt(stiff), 0.5 * stability_limit_dt(plain));
  EXPECT_LT(shortest_contact_time(stiff), 0.5 * shortest_contact_time(plain));
  // A time step the (free) scene takes with the soft plane, and refuses with the stiff one.
  const double dt = 0.5 * (stability_limit_dt(stiff) + stability_limit_dt(plain));
  Scene soft = plain;
  soft.run.dt = stiff.run.dt = dt;
  EXPECT_EQ(error_of([&] { validate_scene(soft); }), "");
  EXPECT_NE(error_of([&] { validate_scene(stiff); }).find("run.dt"), std::string::npos);
  // Its values are checked and named.
  Scene bad = plain;
  bad.planes[0].own.mu = -0.5;
  EXPECT_NE(error_of([&] { validate_scene(bad); }).find("plane[0].mu: must be zero or positive"), std::string::npos);
  EXPECT_NE(error_of([] { load_scene_text(std::string(kScene) + "[[plane]]\npoint = [0,0,0]\nnormal = [0,1,0]\nkm = 3\n", "s"); })
                .find("did you mean 'kn'"),
            std::string::npos);
  // The scene file keeps it, key by key.
  const Scene back = load_scene_text(scene_to_toml(plain), "back");
  ASSERT_EQ(back.planes.size(), 2u);
  EXPECT_EQ(back.planes[0].own.kn, 500.0);
  EXPECT_EQ(back.planes[0].own.gamma_n, 10.0);
  EXPECT_EQ(back.planes[0].own.mu, 0.0);
  EXPECT_FALSE(back.planes[0].own.kt);
  EXPECT_FALSE(back.planes[1].own.any());
  // LAMMPS gets the plane's law in its wall fix, the other plane [wall]'s.
  const World w = make_world(plain);
  const std::string floor = lammps_wall_fix(plain, w.walls()[0], "w0", "all", "");
  const std::string far = lammps_wall_fix(plain, w.walls()[1], "w1", "all", "");
  EXPECT_NE(floor.find(" 500 142.857142857142"), std::string::npos) << floor;
  EXPECT_NE(far.find(" 2000 571.428571428571"), std::string::npos) << far;
}
