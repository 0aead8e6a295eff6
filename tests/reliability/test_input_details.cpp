// The smaller mismatches of issue 19: code and README agree on the overlap limit, an empty scene
// says so, particles.from is found beside its scene, an echoed bad value is cut to a readable
// length, and a campaign's dry run writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "private_folder.hpp"
#include "run_command.hpp"

using namespace hscell::testing;
namespace fs = std::filesystem;

namespace {

class InputDetails : public PrivateFolderTest {};

std::string two_grains(double distance) {
  return "protocol = \"free\"\n[run]\nduration = 0.01\n[[particle]]\nx = [0.0, 0.0, 5.0]\n[[particle]]\nx = [" +
         std::to_string(distance) + ", 0.0, 5.0]\n";
}

}  // namespace

// README: explicit particles overlapping by more than 8% of a diameter are an error; the code
// took up to 10% (a grain at 9.9% was launched with kinetic energy 0.17). A settled 40 000-grain
// pile holds contacts at 5.5% (its own final.data must load).
TEST_F(InputDetails, ParticlesOverlappingMoreThanEightPercentAreRefused) {
  const fs::path out = dir_ / "out";
  auto r = run_hscell("run " + q(write("s.toml", two_grains(0.901))) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("overlaps particle[1] by 0.099 of a diameter (at most 0.08 allowed)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run_hscell("run " + q(write("s.toml", two_grains(0.94))) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(InputDetails, AnEmptySceneFileSaysItRunsTheDefault) {
  const auto r = run_hscell("run " + q(write("empty.toml", "# nothing yet\n\n")) + " --out " + q(dir_ / "out") +
                            " --set pour.grains=30 --set pour.batch=30 --set cell.length=20 --set cell.height=15 "
                            "--set pour.min_settle_time=0.5 --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("empty.toml sets no key: running the built-in default scene"), std::string::npos) << r.output;
}

// Resolved against the working directory, a relative particles.from found nothing (or another
// file) when the run started elsewhere.
TEST_F(InputDetails, ParticlesFromIsFoundBesideTheSceneFile) {
  write("scenes/grains.data",
        "LAMMPS data file\n\n2 atoms\n2 atom types\n\n-50 50 xlo xhi\n-50 50 ylo yhi\n-50 50 zlo zhi\n\n"
        "Atoms # sphere\n\n1 1 1 1.9098593171027443 0 0 0.5\n2 1 1 1.9098593171027443 1.5 0 0.5\n");
  const fs::path scene = write("scenes/s.toml", "protocol = \"free\"\nparticles.from = \"grains.data\"\n[run]\nduration = 0.01\n"
                                                "[[plane]]\nname = \"floor\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n");
  const fs::path out = dir_ / "out";
  const auto r = run_hscell("run " + q(scene) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_text(out / "scene.toml").find((dir_ / "scenes" / "grains.data").string()), std::string::npos);
}

// A 5 MB bad value was echoed whole to stderr.
TEST_F(InputDetails, AnEchoedBadValueIsCutToAReadableLength) {
  const std::string huge(5'000'000, 'x');
  const fs::path out = dir_ / "out";
  const auto r = run_hscell("run " + q(write("s.toml", "[contact]\nmodel = \"" + huge + "\"\n")) + " --out " + q(out) + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 2000u);
  EXPECT_NE(r.output.find("characters cut"), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("contact.model"), std::string::npos) << r.output.substr(0, 2000);
}

TEST_F(InputDetails, ACampaignDryRunWritesNothing) {
  write("base.toml", "[pour]\ngrains = 60\nbatch = 30\n[cell]\nlength = 20.0\nheight = 15.0\n");
  const fs::path camp = write("camp.toml", "name = \"c\"\nbase = \"base.toml\"\n[[sweep]]\n\"wall.mu\" = [0.1, 0.5]\n");
  const fs::path out = dir_ / "out";
  const auto r = run_hscell("campaign " + q(camp) + " --out " + q(out) + " --dry-run --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("missing"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a dry run wrote " << out;
}
