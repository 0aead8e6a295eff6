// Campaign files: expansion (products across [[sweep]] groups, zips within, ranges, seeds),
// scales, includes, folder names, the scene each case runs, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "campaign/campaign.hpp"
#include "campaign/results.hpp"
#include "common/input_error.hpp"
#include "dem/io/scene_toml.hpp"

using namespace hscell;
using namespace hscell::campaign;

namespace {

CampaignSpec parse(const std::string& text, const std::string& scale = "") {
  return parse_campaign(text, "/tmp/test_campaign.toml", scale);
}

std::string error_of(const std::string& text, const std::string& scale = "") {
  try {
    parse(text, scale);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<std::string> values_of(const std::vector<CaseSpec>& cases, const std::string& key) {
  std::vector<std::string> out;
  for (const auto& c : cases)
    for (const auto& a : c.params)
      if (a.key == key) out.push_back(a.value);
  return out;
}

}  // namespace

TEST(CampaignSpec, ProductOfGroupsFirstOutermostSeedsInnermost) {
  auto spec = parse(R"(
name = "p"
seeds = 2
[[sweep]]
"wall.mu" = [0.1, 0.5]
[[sweep]]
"contact.mu" = [0.2, 0.4, 0.6]
)");
  auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 2u * 3u * 2u);
  EXPECT_EQ(cases[0].folder, "wall.mu-0.1_contact.mu-0.2_seed-1");
  EXPECT_EQ(cases[1].folder, "wall.mu-0.1_contact.mu-0.2_seed-2");
  EXPECT_EQ(cases[2].folder, "wall.mu-0.1_contact.mu-0.4_seed-1");
  EXPECT_EQ(cases[11].folder, "wall.mu-0.5_contact.mu-0.6_seed-2");
  EXPECT_EQ(cases[6].params[0].value, "0.5");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].index, i);
    EXPECT_EQ(cases[i].point, i / 2);
    EXPECT_EQ(cases[i].seed, static_cast<std::int64_t>(i % 2 + 1));
  }
}

TEST(CampaignSpec, KeysInOneGroupAreZipped) {
  auto spec = parse(R"(
[[sweep]]
"wall.mu" = [0.1, 0.3, 0.5]
"contact.mu" = [0.9, 0.7, 0.5]
)");
  auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(values_of(cases, "wall.mu"), (std::vector<std::string>{"0.1", "0.3", "0.5"}));
  EXPECT_EQ(values_of(cases, "contact.mu"), (std::vector<std::string>{"0.9", "0.7", "0.5"}));
  EXPECT_NE(error_of(R"(
[[sweep]]
"wall.mu" = [0.1, 0.3, 0.5]
"contact.mu" = [0.9, 0.7]
)").find("zipped"), std::string::npos);
}

TEST(CampaignSpec, DottedKeysRangesAndCounts) {
  auto spec = parse(R"(
[[sweep]]
contact.mu = {from = 0.1, to = 0.9, step = 0.2}
[[sweep]]
cell.w = {from = 4, to = 10, step = 3}
[[sweep]]
wall.mu = {from = 0.0, to = 1.0, count = 3}
)");
  auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 5u * 3u * 3u);
  std::vector<std::string> mu_p;
  for (std::size_t i = 0; i < cases.size(); i += 9) mu_p.push_back(cases[i].params[0].value);
  EXPECT_EQ(mu_p, (std::vector<std::string>{"0.1", "0.3", "0.5", "0.7", "0.9"}));  // no 0.30000000000000004
  EXPECT_EQ(cases[0].params[1].value, "4");  // integer range stays integer
  EXPECT_EQ(cases[3].params[1].value, "7");
  EXPECT_EQ(cases[6].params[1].value, "10");
  EXPECT_EQ(cases[0].params[2].value, "0.0");
  EXPECT_EQ(cases[1].params[2].value, "0.5");
  EXPECT_EQ(cases[2].params[2].value, "1.0");
  EXPECT_NE(error_of("[[sweep]]\n\"wall.mu\" = {from = 0.1, to = 0.9}\n").find("exactly one of 'step' and 'count'"),
            std::string::npos);
  EXPECT_NE(error_of("[[sweep]]\n\"wall.mu\" = {from = 0.9, to = 0.1, step = 0.2}\n").find("step"), std::string::npos);
}

TEST(CampaignSpec, SeedsAsCountOrList) {
  auto a = parse("seeds = 3\n");
  EXPECT_EQ(a.seeds, (std::vector<std::int64_t>{1, 2, 3}));
  auto b = parse("seeds = [7, 11]\n");
  auto cases = expand(b);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].folder, "seed-7");
  EXPECT_EQ(cases[1].seed, 11);
  EXPECT_NE(error_of("seeds = 0\n").find("seeds"), std::string::npos);
  EXPECT_NE(error_of("seeds = [1, 1]\n").find("twice"), std::string::npos);
}

TEST(CampaignSpec, ScalesMergeSetAndReplaceSweep) {
  const std::string text = R"(
seeds = 3
[set]
"pour.grains" = 5000
"pour.batch" = 500
[[sweep]]
"wall.mu" = [0.1, 0.3, 0.5, 0.7, 0.9]
[scale.quick]
seeds = 1
set = {"pour.grains" = 60}
[[scale.quick.sweep]]
"wall.mu" = [0.1, 0.9]
[scale.full]
)";
  auto full = parse(text, "full");
  EXPECT_EQ(expand(full).size(), 15u);
  auto quick = parse(text, "quick");
  auto cases = expand(quick);
  ASSERT_EQ(cases.size(), 2u);
  ASSERT_EQ(quick.set.size(), 2u);  // the scale's value replaces the top-level one, the rest stays
  std::map<std::string, std::string> set;
  for (const auto& a : quick.set) set[a.key] = a.value;
  EXPECT_EQ(set["pour.grains"], "60");
  EXPECT_EQ(set["pour.batch"], "500");
  EXPECT_EQ(quick.scales, (std::vector<std::string>{"full", "quick"}));
  std::string e = error_of(text, "quik");
  EXPECT_NE(e.find("no scale 'quik'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'quick'"), std::string::npos) << e;
}

TEST(CampaignSpec, BadKeysAreNamed) {
  std::string e = error_of("[[sweep]]\n\"wall.muu\" = [0.1]\n");
  EXPECT_NE(e.find("unknown scene key 'wall.muu'"), std::string::npos) << e;
  EXPECT_NE(e.find("wall.mu"), std::string::npos) << e;
  EXPECT_NE(error_of("[set]\n\"run.seed\" = 3\n").find("seeds"), std::string::npos);
  EXPECT_NE(error_of("sweeps = []\n").find("did you mean 'sweep'"), std::string::npos);
  EXPECT_NE(error_of("[[sweep]]\n\"wall.mu\" = [0.1]\n[[sweep]]\n\"wall.mu\" = [0.2]\n").find("swept twice"),
            std::string::npos);
  // A value the scene check rejects is caught when the campaign is read, naming the case.
  e = error_of("[[sweep]]\n\"run.dt\" = [0.002, 0.5]\n");
  EXPECT_NE(e.find("run.dt-0.5"), std::string::npos) << e;
  EXPECT_NE(error_of("[[sweep]]\n\"wall.mu\" = [0.1, 0.1]\n").find("share the folder"), std::string::npos);
}

TEST(CampaignSpec, TooManyCasesAreRefusedBeforeTheyAreBuilt) {
  const std::string sweep = "[[sweep]]\n\"wall.mu\" = {from = 0.0, to = 1.0, count = 400}\n";
  // 400 points x 300 seeds = 120 000 cases: over the limit, refused by counting, not building.
  EXPECT_NE(error_of("seeds = 300\n" + sweep).find("more than 100000 cases"), std::string::npos);
  EXPECT_EQ(expand(parse(sweep)).size(), 400u);
  try {
    parse_campaign(sweep, "/tmp/test_campaign.toml", "", 399);
    FAIL() << "a limit of 399 took 400 cases";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 399 cases"), std::string::npos) << e.what();
  }
  EXPECT_EQ(expand(parse_campaign(sweep, "/tmp/test_campaign.toml", "", 400)).size(), 400u);
}

TEST(CampaignSpec, FolderNamesAreSafe) {
  EXPECT_EQ(folder_name({{"contact.model", "\"hertz\""}, {"gravity", "[0.0, 0.0, -1.0]"}}, 2),
            "contact.model-hertz_gravity-0.0_0.0_-1.0_seed-2");
  EXPECT_EQ(folder_name({}, 1), "seed-1");
}

TEST(CampaignSpec, CaseSceneIsResolvedAndReadsBackUnchanged) {
  auto spec = parse(R"(
[set]
"pour.grains" = 60
[[sweep]]
"wall.mu" = [0.3]
"contact.model" = ["hertz"]
)");
  auto cases = expand(spec);
  ASSERT_EQ(cases.size(), 1u);
  std::string text = case_scene_text(spec, cases[0]);
  dem::Scene s = dem::load_scene_text(text, "case");
  EXPECT_DOUBLE_EQ(s.wall.mu, 0.3);
  EXPECT_EQ(s.contact.model, dem::ContactModel::hertz);
  EXPECT_EQ(s.pour.grains, 60);
  EXPECT_EQ(s.run.seed, 1);
  // What `hscell run input.toml` writes as scene.toml must equal it, or resume never matches.
  EXPECT_EQ(dem::scene_to_toml(s), text);
}

TEST(CampaignSpec, IncludeMakesParts) {
  // The campaigns shipped with the source: study.toml includes the four figure groups.
  auto spec = load_campaign(std::string(HSCELL_SOURCE_DIR) + "/campaigns/study.toml", "quick");
  ASSERT_EQ(spec.parts.size(), 4u);
  EXPECT_EQ(spec.parts[0].name, "base");
  EXPECT_EQ(spec.parts[3].name, "w");
  std::size_t n = 0;
  for (const auto& p : spec.parts) n += expand(p).size();
  EXPECT_GT(n, 10u);
  EXPECT_LT(n, 40u);  // quick means few cases
  for (const char* scale : {"medium", "full"}) {
    auto s = load_campaign(std::string(HSCELL_SOURCE_DIR) + "/campaigns/study.toml", scale);
    EXPECT_EQ(s.parts.size(), 4u);
  }
}

TEST(CampaignResults, MeanAndStandardErrorByHand) {
  // 0.5, 0.6, 0.7: mean 0.6, sample sd 0.1, standard error 0.1 / sqrt(3).
  MeanErr m = mean_err({0.5, 0.6, 0.7});
  EXPECT_NEAR(m.mean, 0.6, 1e-15);
  EXPECT_NEAR(m.err, 0.1 / std::sqrt(3.0), 1e-15);
  MeanErr one = mean_err({2.5});
  EXPECT_EQ(one.mean, 2.5);
  EXPECT_EQ(one.err, 0.0);
  EXPECT_TRUE(std::isnan(mean_err({}).mean));
}
