// Scenes: defaults from the study's Table 1, overrides, the resolved scene's round trip, and
// every rejection with a message that names the key and the reason.
#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.hpp"
#include "dem/io/scene_keys.hpp"
#include "dem/io/scene_toml.hpp"
#include "dem/scene_check.hpp"

using namespace hscell::dem;
using hscell::InputError;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string load_error(const std::string& text) {
  return error_of([&] { validate_scene(load_scene_text(text, "s.toml")); });
}

const char* kTwoGrains = R"(protocol = "free"
[[particle]]
x = [0.0, 0.0, 1.0]
[[particle]]
x = [2.0, 0.0, 1.0]
)";

}  // namespace

TEST(Scene, DefaultsAreTheStudysTable1) {
  Scene s = load_scene_text("", "empty");
  EXPECT_EQ(s.contact.kn, 2000.0);
  EXPECT_DOUBLE_EQ(s.contact.kt, 2000.0 * 2 / 7);
  EXPECT_EQ(s.contact.gamma_n, 50.0);
  EXPECT_EQ(s.contact.gamma_t, 50.0);
  EXPECT_EQ(s.contact.mu, 0.5);
  EXPECT_EQ(s.wall.mu, 0.5);
  EXPECT_DOUBLE_EQ(s.wall.kt, 2000.0 * 2 / 7);
  EXPECT_EQ(s.run.dt, 0.002);
  EXPECT_EQ(s.cell.w, 6.0);
  EXPECT_EQ(s.gravity.z, -1.0);
  EXPECT_TRUE(validate_scene(s).empty());
}

TEST(Scene, OverridesTakeTomlValuesAndKtFollowsKn) {
  Scene s = load_scene_text("", "empty");
  apply_override(s, "wall.mu=0.3");
  apply_override(s, "run.integrator=gear3");
  apply_override(s, "gravity=[0, 0, -2]");
  apply_override(s, "contact.kn=3500");
  apply_override(s, "pour.grains=40000");
  EXPECT_EQ(s.wall.mu, 0.3);
  EXPECT_EQ(s.run.integrator, IntegratorKind::gear3);
  EXPECT_EQ(s.gravity.z, -2.0);
  EXPECT_DOUBLE_EQ(s.contact.kt, 1000.0);
  EXPECT_EQ(s.pour.grains, 40000);
  // An explicit kt stays where it was put.
  apply_override(s, "contact.kt=100");
  apply_override(s, "contact.kn=4000");
  EXPECT_EQ(s.contact.kt, 100.0);
}

TEST(Scene, ResolvedSceneRoundTripsExactly) {
  Scene s = load_scene_text(kTwoGrains, "s.toml");
  apply_override(s, "cell.w=7.123456789012345");
  apply_override(s, "output.trajectory_ids=[1, 5]");
  s.planes.push_back({"floor", {0, 0, 0}, {0, 0, 1}});
  std::string text = scene_to_toml(s);
  Scene t = load_scene_text(text, "resolved");
  EXPECT_EQ(scene_to_toml(t), text);
  EXPECT_EQ(t.cell.w, 7.123456789012345);
  ASSERT_EQ(t.particles.size(), 2u);
  EXPECT_EQ(t.particles[1].x.x, 2.0);
  ASSERT_EQ(t.output.trajectory_ids.size(), 2u);
  EXPECT_EQ(t.planes[0].name, "floor");
  // Every registered key appears in the resolved scene.
  for (const auto& k : scene_keys()) {
    std::string leaf(k.name.substr(k.name.find('.') == std::string_view::npos ? 0 : k.name.find('.') + 1));
    EXPECT_NE(text.find(leaf + " = "), std::string::npos) << k.name;
  }
}

// Every byte a TOML string can hold survives the resolved scene: control characters in a text
// key (here a path) and in a plane's name are written escaped and read back unchanged
// (fuzz_scene found a NUL in particles.from written raw).
TEST(Scene, TextWithControlCharactersAndQuotesReadsBackUnchanged) {
  Scene s;
  s.particles_from = std::string("a\0b\x01\x1f\x7f\"q\"\\end", 14);
  s.planes.push_back({std::string("p\tl\n\0", 5), {0, 0, 0}, {0, 0, 1}});
  const std::string text = scene_to_toml(s);
  for (char c : text) EXPECT_TRUE(c == '\n' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f)) << int(c);
  Scene t = load_scene_text(text, "resolved");
  EXPECT_EQ(t.particles_from, s.particles_from);
  ASSERT_EQ(t.planes.size(), 1u);
  EXPECT_EQ(t.planes[0].name, s.planes[0].name);
  EXPECT_EQ(scene_to_toml(t), text);
}

TEST(Scene, UnknownKeysAreNamedWithFileLineAndSuggestion) {
  std::string e = load_error("[contact]\nkn = 2000\nmuu = 0.3\n");
  EXPECT_NE(e.find("s.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("contact.muu"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'contact.mu'"), std::string::npos) << e;
  e = error_of([] {
    Scene s;
    apply_override(s, "wal.mu=0.2");
  });
  EXPECT_NE(e.find("did you mean 'wall.mu'"), std::string::npos) << e;
  e = load_error("[bogus]\nx = 1\n");
  EXPECT_NE(e.find("unknown key 'bogus'"), std::string::npos) << e;
  e = load_error("protocol = \"free\"\n[[particle]]\nx = [0.0, 0.0, 1.0]\nspeed = 3\n");
  EXPECT_NE(e.find("unknown key 'speed' in particle[0]"), std::string::npos) << e;
}

TEST(Scene, WrongTypesAndSyntaxAreRejected) {
  EXPECT_NE(load_error("[cell]\nw = \"six\"\n").find("'cell.w' must be a number"), std::string::npos);
  EXPECT_NE(load_error("[pour]\ngrains = 2.5\n").find("'pour.grains' must be an integer"), std::string::npos);
  EXPECT_NE(load_error("gravity = [0, 1]\n").find("three numbers"), std::string::npos);
  EXPECT_NE(load_error("[run]\nintegrator = \"rk4\"\n").find("must be one of verlet|gear3"), std::string::npos);
  EXPECT_NE(load_error("[cell\nw = 3\n").find("s.toml:1"), std::string::npos);
  EXPECT_NE(error_of([] { load_scene_file("/nonexistent/scene.toml"); }).find("cannot open"), std::string::npos);
}

TEST(Scene, PhysicallyImpossibleValuesAreRejected) {
  auto bad = [](const std::string& set) {
    return error_of([&] {
      Scene s = load_scene_text("", "s");
      apply_override(s, set);
      validate_scene(s);
    });
  };
  EXPECT_NE(bad("contact.kn=0").find("contact.kn: must be positive"), std::string::npos);
  EXPECT_NE(bad("wall.kn=-5").find("wall.kn: must be positive"), std::string::npos);
  EXPECT_NE(bad("run.dt=0").find("run.dt: must be positive"), std::string::npos);
  EXPECT_NE(bad("contact.mu=-0.1").find("contact.mu: must be zero or positive"), std::string::npos);
  EXPECT_NE(bad("wall.mu=-1").find("wall.mu"), std::string::npos);
  EXPECT_NE(bad("cell.w=0.9").find("cell.w: 0.9 is not wider than a grain"), std::string::npos);
  EXPECT_NE(bad("pour.grains=0").find("pour.grains"), std::string::npos);
  EXPECT_NE(bad("output.profile_x1=0").find("output.profile_x1: must be larger than output.profile_x0 = 0"), std::string::npos);
  EXPECT_NE(bad("output.profile_x0=-1").find("output.profile_x0: must be zero or positive"), std::string::npos);
  EXPECT_NE(bad("output.profile_width=0").find("output.profile_width: must be positive"), std::string::npos);
  EXPECT_NE(bad("sleep.wake_force=0.04").find("sleep.wake_force: must be larger than sleep.force = 0.05"), std::string::npos);
  EXPECT_NE(bad("sleep.time=0").find("sleep.time: must be positive"), std::string::npos);
  EXPECT_NE(bad("sleep.relax_time=2").find("sleep.relax_time: wakes a sleeping pour's grains"), std::string::npos);
  // Sleeping grains are skipped by the Verlet integrator only; with Gear-3 they would drift.
  Scene gear = load_scene_text("", "s");
  apply_override(gear, "sleep.enabled=true");
  apply_override(gear, "run.integrator=gear3");
  apply_override(gear, "run.dt=0.001");
  EXPECT_NE(error_of([&] { validate_scene(gear); }).find("sleep.enabled: sleeping grains need run.integrator = verlet"),
            std::string::npos);
  // Undamped, Verlet is unstable above 2/omega_0 = 0.0316 for the grain-grain contact of
  // Table 1; its dashpot (zeta = 50 / (2 * 63.25)) lowers that to 0.0316 * 0.680 = 0.0215.
  std::string e = bad("run.dt=0.022");
  EXPECT_NE(e.find("run.dt: 0.022 is above the stability limit 0.0215"), std::string::npos) << e;
  Scene s;
  resolve_defaults(s);
  const double omega0 = std::sqrt(2000.0 / 0.5), zeta = 50.0 / (2.0 * omega0);
  EXPECT_NEAR(stability_limit_dt(s), 2.0 / omega0 * (std::sqrt(1.0 + zeta * zeta) - zeta), 1e-15);
  Scene undamped = s;
  apply_override(undamped, "contact.gamma_n=0");
  apply_override(undamped, "wall.gamma_n=0");
  EXPECT_NEAR(stability_limit_dt(undamped), 2.0 / omega0, 1e-15);
  // A pour is a dense pile: above the packing bound (0.00245 for Table 1) it is refused.
  e = bad("run.dt=0.003");
  EXPECT_NE(e.find("run.dt: 0.003 is above 0.00245"), std::string::npos) << e;
  // In a free run it is legal but under-resolved: warnings, not errors (fewer than 10 steps
  // per contact; above the bound for the stiffest corner of a packing).
  s.protocol = Protocol::free;
  s.particles.push_back({{0, 0, 0}, {}, {}, 1.0, 1.0});
  apply_override(s, "run.dt=0.01");
  auto warnings = validate_scene(s);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("fewer than 10 steps"), std::string::npos);
  EXPECT_NE(warnings[1].find("12 neighbours and 3 walls"), std::string::npos);
  // The study's dt is below both.
  apply_override(s, "run.dt=0.002");
  EXPECT_TRUE(validate_scene(s).empty());
  // Gear-3 lets a pour chatter above its dashpot bound (5.2e-4 for Table 1): a warning at the
  // study's dt and at half of it, none below the bound.
  Scene g;
  resolve_defaults(g);
  apply_override(g, "run.integrator=gear3");
  for (const char* dt : {"run.dt=0.002", "run.dt=0.001"}) {
    apply_override(g, dt);
    warnings = validate_scene(g);
    ASSERT_EQ(warnings.size(), 1u) << dt;
    EXPECT_NE(warnings[0].find("is above 0.00052, where Gear-3's predictor-corrector becomes unstable"), std::string::npos)
        << warnings[0];
  }
  apply_override(g, "run.dt=0.0005");
  EXPECT_TRUE(validate_scene(g).empty());
}

TEST(Scene, ExplicitParticlesAreChecked) {
  const std::string floor = "[[plane]]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\nname = \"floor\"\n";
  EXPECT_EQ(load_error(std::string(kTwoGrains) + floor), "(no error)");
  // Resting contacts overlap a little: allowed.
  EXPECT_EQ(load_error("protocol = \"free\"\n[[particle]]\nx = [0.0, 0.0, 1.0]\n[[particle]]\nx = [0.999, 0.0, 1.0]\n"),
            "(no error)");
  std::string e = load_error("protocol = \"free\"\n[[particle]]\nx = [0.0, 0.0, 1.0]\n[[particle]]\nx = [0.5, 0.0, 1.0]\n");
  EXPECT_NE(e.find("particle[0]: overlaps particle[1] by 0.5 of a diameter"), std::string::npos) << e;
  e = load_error("protocol = \"free\"\n[[particle]]\nx = [0.0, 0.0, -1.0]\n" + floor);
  EXPECT_NE(e.find("particle[0].x: lies outside the cell"), std::string::npos) << e;
  e = load_error("protocol = \"free\"\n[[particle]]\nx = [0.0, 0.0, 1.0]\nmass = 0.0\n");
  EXPECT_NE(e.find("particle[0].mass: must be positive"), std::string::npos) << e;
  e = load_error("protocol = \"free\"\n[[particle]]\nv = [0.0, 0.0, 1.0]\n");
  EXPECT_NE(e.find("needs a position"), std::string::npos) << e;
  e = load_error("[[particle]]\nx = [3.0, 3.0, 3.0]\n");
  EXPECT_NE(e.find("explicit particles need protocol = \"free\""), std::string::npos) << e;
}
