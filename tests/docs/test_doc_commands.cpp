// The doc test: every command README.md and the part READMEs (fitting, continuum, figures,
// campaigns; bench/README.md shows none with its output) show with its output is run, in
// the order of the file, in a scratch folder that sees the repository's files, and its output
// compared with the text (tests/docs/doc_blocks.hpp says how), so the text cannot drift from
// what the program prints. The comparison itself is tested first, on the stale table that
// README.md once had.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "doc_blocks.hpp"

namespace fs = std::filesystem;
using namespace hscell::doctest;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A folder in which the repository's top-level entries are links, so commands read the
// examples by their relative paths and write their outputs here, not into the sources.
fs::path scratch_with_sources(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("hscell_doc_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(HSCELL_SOURCE_DIR)) {
    const std::string n = e.path().filename().string();
    if (n == "build" || n == "runs" || n.rfind(".", 0) == 0) continue;
    fs::create_directory_symlink(e.path(), dir / n);
  }
  return dir;
}

struct Printed {
  std::vector<std::string> out, err;
};

Printed run_in(const fs::path& dir, const std::string& command) {
  const std::string bin = fs::path(HSCELL_BINARY).parent_path().string();
  const std::string cmd = "cd '" + dir.string() + "' && PATH='" + bin + "':\"$PATH\" bash -c '" + command +
                          "' > .doc_out 2> .doc_err";
  (void)std::system(cmd.c_str());  // a command may show its failure (exit 1) in the text
  return {lines_of(slurp(dir / ".doc_out")), lines_of(slurp(dir / ".doc_err"))};
}

std::vector<std::string> joined(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

void check_file(const std::string& relative) {
  const fs::path file = fs::path(HSCELL_SOURCE_DIR) / relative;
  const std::vector<ShownCommand> commands = shown_commands(slurp(file));
  ASSERT_FALSE(commands.empty()) << relative << " shows no command with its output";
  std::string name = relative;
  for (char& c : name)
    if (c == '/' || c == '.') c = '_';
  const fs::path dir = scratch_with_sources(name);
  for (const ShownCommand& c : commands) {
    ASSERT_EQ(c.command.find('\''), std::string::npos) << relative << ":" << c.line << ": quote in a shown command";
    const Printed p = run_in(dir, c.command);
    if (c.output.empty()) continue;  // shown for its effect (a file a later command reads)
    // Standard output and error are two streams: their order is not the text's business.
    const std::string d = output_difference(c.output, joined(p.out, p.err));
    if (d.empty() || output_difference(c.output, joined(p.err, p.out)).empty()) continue;
    ADD_FAILURE() << relative << ":" << c.line << ": `" << c.command << "`: " << d;
  }
  fs::remove_all(dir);
}

}  // namespace

TEST(DocBlocks, ExtractsCommandsAndTheirOutput) {
  const auto c = shown_commands("text\n```\n$ hscell a\nx 1\n\n$ hscell b\n```\n    $ not in a block\n```\n$ c\ny\n```\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].command, "hscell a");
  EXPECT_EQ(c[0].output, (std::vector<std::string>{"x 1"}));
  EXPECT_TRUE(c[1].output.empty());
  EXPECT_EQ(c[2].line, 10u);
}

TEST(DocBlocks, ComparesNumbersAtTheirShownPrecision) {
  // README.md's table before issue 17 against what the program printed.
  EXPECT_NE(line_difference("kappa                       0.53542", "kappa                       0.59083"), "");
  EXPECT_EQ(line_difference("kappa 0.59", "kappa 0.59083"), "");
  EXPECT_EQ(line_difference("theta_deg 25.178 +- 0.43", "theta_deg 25.178 +- 0.43"), "");
  EXPECT_NE(line_difference("theta_deg 25.18 +- 0.43", "theta_deg 25.20 +- 0.43"), "");
  EXPECT_EQ(line_difference("residual -1.152e-04", "residual -1.1524e-04"), "");
  EXPECT_NE(line_difference("residual -1.152e-04", "residual -1.154e-04"), "");
  EXPECT_NE(line_difference("0,1.5,2", "0,1.5"), "");
  EXPECT_NE(line_difference("N 2000", "M 2000"), "");
  EXPECT_EQ(output_difference({"a 1", "...", "z 3"}, {"a 1", "b", "c", "z 3"}), "");
  EXPECT_NE(output_difference({"a 1", "z 3"}, {"a 1", "b", "z 3"}), "");
  EXPECT_NE(output_difference({"a 1"}, {"a 1", "more"}), "");
  EXPECT_EQ(output_difference({"wall_time_s 31"}, {"wall_time_s 57.2"}), "");
}

TEST(DocCommands, FittingReadme) { check_file("fitting/README.md"); }
TEST(DocCommands, ContinuumReadme) { check_file("continuum/README.md"); }
TEST(DocCommands, TopReadme) { check_file("README.md"); }
TEST(DocCommands, FiguresReadme) { check_file("figures/README.md"); }
TEST(DocCommands, CampaignsReadme) { check_file("campaigns/README.md"); }

// A clone stands alone (issue 17): no text in the repository points to ../shared (the study's
// notes beside the working copy, which a clone does not have), and every relative link of the
// documentation leads to a file that is there.
TEST(Docs, NothingPointsOutsideTheRepository) {
  const fs::path root = HSCELL_SOURCE_DIR;
  std::vector<std::string> offenders;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == "build" || name == "runs" || name.rfind("build-", 0) == 0 || name.rfind(".", 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || it->file_size() > 1000000 || name == "test_doc_commands.cpp") continue;
    const std::string ext = it->path().extension().string();
    if (ext != ".md" && ext != ".cpp" && ext != ".hpp" && ext != ".toml" && ext != ".gp" && ext != ".txt" && ext != ".sh")
      continue;
    if (slurp(it->path()).find("../shared") != std::string::npos) offenders.push_back(fs::relative(it->path(), root).string());
  }
  EXPECT_TRUE(offenders.empty()) << "points to ../shared: " << ::testing::PrintToString(offenders);

  const std::regex link(R"(\]\(([^)#:\s]+)(#[^)]*)?\))");
  for (const fs::path& doc : {root / "README.md", root / "docs" / "README.md", root / "docs" / "physics.md",
                              root / "docs" / "measurements.md", root / "docs" / "outputs.md", root / "docs" / "study.md"}) {
    ASSERT_TRUE(fs::exists(doc)) << doc;
    const std::string text = slurp(doc);
    for (auto m = std::sregex_iterator(text.begin(), text.end(), link); m != std::sregex_iterator(); ++m)
      EXPECT_TRUE(fs::exists(doc.parent_path() / (*m)[1].str())) << doc << " links to missing " << (*m)[1].str();
  }
}
