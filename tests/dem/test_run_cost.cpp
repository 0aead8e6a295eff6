// The cost a run is checked against before it starts (dem/run_cost): what it counts, which
// limits --force lifts and which it does not.
#include "dem/run_cost.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.hpp"

using namespace hscell;
using namespace hscell::dem;

namespace {

std::string refusal(const Scene& s, bool force, RunCostLimits limits = {}) {
  try {
    check_run_cost(s, 0, force, limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RunCost, TheDefaultPourCountsItsGrainsItsBottomAndItsLongestBatches) {
  const RunCost c = estimate_run_cost(Scene{}, 0);
  EXPECT_EQ(c.particles, 2000.0 + 60.0 * 6.0);            // pour.grains and one bottom grain per d^2
  EXPECT_DOUBLE_EQ(c.steps, 10.0 * 200.0 / 0.002);        // 10 batches of pour.max_batch_time / dt
  EXPECT_EQ(c.bytes, c.particles * kBytesPerParticle);
  EXPECT_EQ(refusal(Scene{}, false), "");
}

TEST(RunCost, AFreeRunCountsItsParticlesAndItsDuration) {
  Scene s;
  s.protocol = dem::Protocol::free;
  s.particles.resize(3);
  const RunCost c = estimate_run_cost(s, 7);
  EXPECT_EQ(c.particles, 10.0);
  EXPECT_DOUBLE_EQ(c.steps, 10.0 / 0.002);
}

TEST(RunCost, ForceLiftsTheSoftLimitsOnly) {
  Scene s;
  s.pour.grains = 3000000;
  EXPECT_NE(refusal(s, false).find("pour.grains: 3e+06 particles"), std::string::npos) << refusal(s, false);
  EXPECT_EQ(refusal(s, true, {.memory_bytes = 1e15}), "");
  // More memory than the machine has is refused with --force too.
  EXPECT_NE(refusal(s, true, {.memory_bytes = 1e9}).find("more than this machine's 1 GB"), std::string::npos)
      << refusal(s, true, {.memory_bytes = 1e9});
  Scene fast;
  fast.run.dt = 1e-11;
  EXPECT_NE(refusal(fast, false).find("run.dt: 2e+14 steps"), std::string::npos) << refusal(fast, false);
  EXPECT_EQ(refusal(fast, true), "");
  fast.run.dt = 1e-13;
  EXPECT_NE(refusal(fast, true).find("more than the 1e+15 a run can count"), std::string::npos) << refusal(fast, true);
}
