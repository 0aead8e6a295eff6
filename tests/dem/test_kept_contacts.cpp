// A thread's kept contacts (dem/kept_contacts.hpp) against a brute-force model: after any
// sequence of edits the list holds exactly the contacts asked for, in pair order, each with the
// state it had (or zero history if it began), and the outputs of every pair whose contact ended
// are cleared.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "dem/random_stream.hpp"
#include "dem/kept_contacts.hpp"

using namespace hscell::dem;

namespace {

// A synthetic neighbour list: pair k owned by k / 6, its partner another grain.
struct Pairs {
  static constexpr std::uint32_t kPairs = 6000, kGrains = kPairs / 6 + 1;
  std::vector<std::uint32_t> owner, partner;
  std::vector<double> rad, mass;
  std::vector<std::uint8_t> fixed;
  std::vector<Vec3> force, torque;
  explicit Pairs(RandomStream& rng) {
    for (std::uint32_t k = 0; k < kPairs; ++k) {
      owner.push_back(k / 6);
      partner.push_back(static_cast<std::uint32_t>(rng.uniform(0.0, 1.0) * (kGrains - 1)));
    }
    for (std::uint32_t i = 0; i < kGrains; ++i) {
      rad.push_back(0.5 + 0.001 * i);
      mass.push_back(1.0 + 0.01 * i);
      fixed.push_back(i % 17 == 0);
    }
    force.assign(kPairs, Vec3{});
    torque.assign(kPairs, Vec3{});
  }
  ContactSource source() const { return {owner.data(), partner.data(), rad.data(), mass.data(), fixed.data()}; }
  PairOutputs outputs() { return {force.data(), torque.data()}; }
};

// The list's contacts in slot order, block after block.
std::vector<KeptContact> listed(const KeptContacts& kc) {
  std::vector<KeptContact> out;
  for (std::size_t b = 0; b < kc.blocks(); ++b)
    for (std::size_t s = b * KeptContacts::kBlock; s < b * KeptContacts::kBlock + kc.used[b]; ++s) out.push_back(kc.at(s));
  return out;
}

}  // namespace

TEST(KeptContacts, EditsHoldWhatABruteForceModelHolds) {
  RandomStream rng(11);
  Pairs pairs(rng);
  const ContactSource src = pairs.source();
  std::map<std::uint32_t, Vec3> model;  // the contacts and their histories
  auto contacts_now = [&] {
    std::vector<std::uint32_t> now;
    for (const auto& [k, u] : model) now.push_back(k);
    return now;
  };
  // Laid out from a third of the pairs, with histories.
  for (std::uint32_t k = 0; k < Pairs::kPairs; k += 3) model[k] = {0.001 * k, -0.002 * k, 1.0};
  std::vector<KeptContact> first;
  for (const auto& [k, u] : model) first.push_back(src.contact(k, u));
  KeptContacts kc;
  kc.lay_out(first, 0, Pairs::kPairs);
  std::size_t relaid = 0, rewritten_steps = 0;
  for (int step = 0; step < 400; ++step) {
    // A few contacts begin and end; every 50th step instead a burst of them begins in one run of
    // pairs, more than any block has room for. (A contact that ended and began again between two
    // edits is one that went on: no step makes both changes to one pair.)
    const bool burst = step % 50 == 25;
    const int changes = step % 4 == 0 || burst ? 0 : 1 + static_cast<int>(rng.uniform(0.0, 6.0));
    std::set<std::uint32_t> changed;
    for (int c = 0; c < changes; ++c) {
      const auto k = static_cast<std::uint32_t>(rng.uniform(0.0, 1.0) * (Pairs::kPairs - 1));
      if (!changed.insert(k).second) continue;
      if (model.count(k)) model.erase(k);
      else model[k] = {};
    }
    if (burst) {
      const auto from = static_cast<std::uint32_t>(rng.uniform(0.0, 1.0) * (Pairs::kPairs - 400));
      for (std::uint32_t k = from; k < from + 400; ++k) model.emplace(k, Vec3{});
    }
    const std::size_t blocks_before = kc.blocks();
    const std::vector<std::uint32_t> now = contacts_now();
    kc.edit(now.data(), now.size(), src, pairs.outputs());
    relaid += kc.blocks() != blocks_before;
    rewritten_steps += now.size() != 0 && changes > 0;

    const std::vector<KeptContact> held = listed(kc);
    ASSERT_EQ(held.size(), model.size()) << "step " << step;
    auto m = model.begin();
    for (std::size_t q = 0; q < held.size(); ++q, ++m) {
      const KeptContact& c = held[q];
      ASSERT_EQ(c.pair, m->first) << "step " << step << ", contact " << q;
      const KeptContact fresh = src.contact(c.pair, m->second);
      ASSERT_EQ(c.owner, fresh.owner);
      ASSERT_EQ(c.partner, fresh.partner);
      ASSERT_EQ(c.ri, fresh.ri);
      ASSERT_EQ(c.rj, fresh.rj);
      ASSERT_EQ(c.meff, fresh.meff);
      ASSERT_EQ(c.u.x, m->second.x) << "step " << step << ", pair " << c.pair;
      ASSERT_EQ(c.u.y, m->second.y);
      ASSERT_EQ(c.u.z, m->second.z);
    }
    // Outputs by pair: those of a pair without contact are clear.
    for (std::uint32_t k = 0; k < Pairs::kPairs; ++k)
      if (!model.count(k)) {
        ASSERT_EQ(norm2(pairs.force[k]) + norm2(pairs.torque[k]), 0.0) << "step " << step << ", pair " << k;
      }
    // The step advances every history where it lies and writes every contact's outputs by
    // pair, as the law does.
    for (std::size_t b = 0; b < kc.blocks(); ++b)
      for (std::size_t s = b * KeptContacts::kBlock; s < b * KeptContacts::kBlock + kc.used[b]; ++s) {
        kc.ux[s] += 1.0, kc.uz[s] -= 0.5;
        model[kc.pair[s]] = {kc.ux[s], kc.uy[s], kc.uz[s]};
        pairs.force[kc.pair[s]] = {1.0, 2.0, 3.0};
        pairs.torque[kc.pair[s]] = {-1.0, 0.0, 0.5};
      }
  }
  EXPECT_GE(relaid, 4u);  // the bursts overflowed a block
  EXPECT_GT(rewritten_steps, 200u);
}

// The pair arrays written back: each contact's history at its pair, touch flags set.
TEST(KeptContacts, ScatterWritesEachContactAtItsPair) {
  RandomStream rng(5);
  Pairs pairs(rng);
  const ContactSource src = pairs.source();
  std::vector<KeptContact> laid;
  for (std::uint32_t k = 7; k < Pairs::kPairs; k += 5) laid.push_back(src.contact(k, {1.0 * k, 2.0, -3.0 * k}));
  KeptContacts kc;
  kc.lay_out(laid, 0, Pairs::kPairs);
  std::vector<Vec3> hist(Pairs::kPairs);
  std::vector<std::uint8_t> touch(Pairs::kPairs, 0);
  kc.scatter(hist.data(), touch.data());
  std::size_t touching = 0;
  for (std::uint32_t k = 0; k < Pairs::kPairs; ++k) {
    const bool contact = k >= 7 && (k - 7) % 5 == 0;
    ASSERT_EQ(touch[k] != 0, contact) << k;
    if (!contact) {
      ASSERT_EQ(norm2(hist[k]), 0.0) << k;
      continue;
    }
    ++touching;
    EXPECT_EQ(hist[k].x, 1.0 * k);
    EXPECT_EQ(hist[k].y, 2.0);
    EXPECT_EQ(hist[k].z, -3.0 * k);
  }
  EXPECT_EQ(touching, laid.size());
}
