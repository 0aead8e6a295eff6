// The protocols' shape (dem/protocol/protocol.hpp): a pour driven stage by stage is the pour its
// run() makes, the scene lays the rough walls and the pour's releases continue the scene's random
// stream after them, and a free run steps exactly its duration and stops when asked.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <vector>

#include "dem/protocol/free_protocol.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene_check.hpp"
#include "dem/scene_rough_walls.hpp"
#include "dem/scene_world.hpp"
#include "pour_runner.hpp"

using namespace hscell::dem;
using hscell::dem::testing::run_pour;
using hscell::dem::testing::small_pour;

namespace {

Scene checked(Scene s) {
  resolve_defaults(s);
  validate_scene(s);
  return s;
}

}  // namespace

// run() adds nothing to the stages but progress and callbacks: driven by hand they make the
// same pour. (That the stages make the pour the monolithic loop before them made was checked
// against that binary: the same batches.csv and final.data, byte for byte.)
TEST(ProtocolStages, APourDrivenStageByStageIsThePourItsRunMakes) {
  const Scene s = checked(small_pour(150, 50, 4));
  const std::vector<BatchRecord> by_run = run_pour(s);
  World w = make_world(s);
  PourProtocol pour(s);
  std::atomic<bool> stop{false};
  pour.prepare(w);
  std::vector<BatchRecord> by_stages;
  int released = 0, looks = 0;
  while (!pour.done()) {
    const PourAdvance a = pour.advance(w, stop);
    ASSERT_FALSE(a.stopped);
    released += a.released;
    ++looks;
    if (a.batch) by_stages.push_back(*a.batch);
  }
  EXPECT_EQ(released, 3);
  EXPECT_GT(looks, 3 * 10);  // each batch is looked at every 0.1 and settles over more than 1
  ASSERT_EQ(by_stages.size(), by_run.size());
  for (std::size_t k = 0; k < by_run.size(); ++k) {
    EXPECT_EQ(by_stages[k].N, by_run[k].N) << k;
    EXPECT_EQ(by_stages[k].t, by_run[k].t) << k;
    EXPECT_EQ(by_stages[k].forces.F_b, by_run[k].forces.F_b) << k;
    EXPECT_EQ(by_stages[k].forces.F_v_front, by_run[k].forces.F_v_front) << k;
    EXPECT_EQ(by_stages[k].stresses.kappa, by_run[k].stresses.kappa) << k;
    EXPECT_EQ(by_stages[k].at_rest, by_run[k].at_rest) << k;
  }
}

// The world of a pour holds its rough walls before the pour begins, drawn from run.seed, and the
// first batch is placed with the numbers that follow them: the first look at the pile is that of
// a world given the same grains by hand and stepped as long. The layer and the stream are
// rebuilt here from the rule itself (a lattice, one number per grain), not from the code.
TEST(ProtocolStages, TheSceneLaysTheRoughWallsAndThePourContinuesItsRandomStream) {
  Scene walled = small_pour(60, 60, 9);
  walled.pour.rough_front = true;
  walled = checked(walled);
  EXPECT_EQ(make_world(walled).particles().size(), static_cast<std::size_t>(40 * 6 + 40 * 24));  // bottom 40 x 6, front 40 x 24 on it

  // Released from the box at the top, far above the layer: no grain of it is in the way.
  Scene s = small_pour(60, 60, 9);
  s.pour.release = ReleaseMode::box;
  s = checked(s);
  World w = make_world(s);
  const std::size_t layer = w.particles().size();
  ASSERT_EQ(layer, 40u * 6u);
  RandomStream rng(static_cast<std::uint64_t>(s.run.seed));
  for (std::size_t i = 0; i < layer; ++i) {
    const Vec3 want{0.5 + static_cast<double>(i / 6), 0.5 + static_cast<double>(i % 6), 0.5 - 0.1 * rng.uniform()};
    ASSERT_TRUE(w.particles().fixed[i]) << i;
    ASSERT_EQ(w.particles().x[i].x, want.x) << i;
    ASSERT_EQ(w.particles().x[i].y, want.y) << i;
    ASSERT_EQ(w.particles().x[i].z, want.z) << i;
  }

  PourProtocol pour(s);
  std::atomic<bool> stop{false};
  pour.prepare(w);
  const PourAdvance first = pour.advance(w, stop);
  ASSERT_TRUE(first.released);
  ASSERT_FALSE(first.batch);

  World by_hand = make_world(s);
  for (const Vec3& c : place_batch(release_box_of(s, 60, 0.0), 60, 1.0, rng, {})) by_hand.add_particle({c, {}, {}, 1.0, 1.0});
  while (by_hand.steps() < w.steps()) by_hand.step();
  ASSERT_EQ(by_hand.particles().size(), w.particles().size());
  for (std::size_t i = layer; i < w.particles().size(); ++i) {
    ASSERT_EQ(by_hand.particles().x[i].x, w.particles().x[i].x) << i;
    ASSERT_EQ(by_hand.particles().x[i].z, w.particles().x[i].z) << i;
  }
  // A pour from a pile (particles.from) has that pile's bottom: the scene lays none, draws nothing.
  Scene from = s;
  from.particles_from = "pile.data";
  EXPECT_FALSE(lays_rough_walls(from));
  EXPECT_EQ(make_world(from, {}).particles().size(), 0u);
  RandomStream fresh(static_cast<std::uint64_t>(s.run.seed));
  EXPECT_EQ(random_stream_after_rough_walls(from).uniform(), fresh.uniform());
}

TEST(ProtocolStages, AFreeRunStepsItsDurationAndStopsWhenAsked) {
  Scene s;
  s.protocol = Protocol::free;
  s.run.duration = 1.0;
  s.particles = {{{0, 0, 0}, {1, 0, 0}, {}, 1.0, 1.0, false}, {{2, 0, 0}, {-1, 0, 0}, {}, 1.0, 1.0, false}};
  s.gravity = {0, 0, 0};
  s = checked(s);
  World w = make_world(s);
  FreeProtocol free(s);
  free.prepare(w);
  const auto steps = static_cast<std::uint64_t>(std::llround(1.0 / s.run.dt));
  EXPECT_EQ(free.steps(), steps);
  std::atomic<bool> stop{false};
  std::uint64_t advanced = 0;
  while (!free.done() && advanced < 2 * steps) advanced += free.advance(w, stop);
  EXPECT_EQ(advanced, steps);
  EXPECT_EQ(w.steps(), steps);
  EXPECT_NEAR(w.time(), 1.0, 1e-9);
  // The two grains met head on at t = 0.5 and left: momentum is conserved through the contact.
  EXPECT_NEAR(w.particles().v[0].x + w.particles().v[1].x, 0.0, 1e-12);
  EXPECT_LT(w.particles().v[0].x, 0.0);
  FreeProtocol again(s);
  World w2 = make_world(s);
  again.prepare(w2);
  stop = true;
  EXPECT_FALSE(again.advance(w2, stop));
  EXPECT_EQ(w2.steps(), 0u);
  // Done, it takes no step past its duration.
  stop = false;
  EXPECT_FALSE(free.advance(w, stop));
  EXPECT_EQ(w.steps(), steps);
}
