// The include graph of the sources: no cycle among files, and the parts depend on one another
// in one direction only (README "Architecture"):
//   common                      nothing of ours
//   fitting, continuum          common
//   dem (the engine) and dem/contact   common, the engine, dem/contact
//   the scene layer (dem/scene*, dem/run_cost)   common, the engine
//   dem/pour                    common, the engine, the scene layer
//   dem/protocol                common, the engine, the scene layer, dem/pour
//   dem/io                      common, dem, dem/pour, dem/protocol
//   campaign                    common, fitting, continuum, dem, dem/io, dem/protocol
//   cli                         everything
// The checker is tested on small graphs first, so that a clean result on the sources means
// something.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Graph = std::map<std::string, std::set<std::string>>;  // file -> the files it includes

// The part a source file belongs to.
std::string part_of(const std::string& file) {
  const std::string dir = fs::path(file).parent_path().generic_string();
  const std::string stem = fs::path(file).stem().string();
  if (dir == "dem" && (stem.rfind("scene", 0) == 0 || stem == "run_cost")) return "dem/scene";
  if (dir == "dem/contact") return "dem";
  return dir;
}

const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> a = {
      {"common", {}},
      {"fitting", {"common"}},
      {"continuum", {"common"}},
      {"dem", {"common"}},
      {"dem/scene", {"common", "dem"}},
      {"dem/pour", {"common", "dem", "dem/scene"}},
      {"dem/protocol", {"common", "dem", "dem/scene", "dem/pour"}},
      {"dem/io", {"common", "dem", "dem/scene", "dem/pour", "dem/protocol"}},
      {"campaign", {"common", "fitting", "continuum", "dem", "dem/scene", "dem/io", "dem/pour", "dem/protocol"}},
      {"cli", {"common", "fitting", "continuum", "dem", "dem/scene", "dem/io", "dem/pour", "dem/protocol", "campaign"}},
  };
  return a;
}

// "a includes b" lines that break the direction rule.
std::vector<std::string> direction_violations(const Graph& g) {
  std::vector<std::string> out;
  for (const auto& [file, includes] : g) {
    const std::string from = part_of(file);
    const auto rule = allowed().find(from);
    for (const std::string& inc : includes) {
      const std::string to = part_of(inc);
      if (to == from) continue;
      if (rule == allowed().end() || !rule->second.count(to)) out.push_back(file + " includes " + inc);
    }
  }
  return out;
}

// One cycle of includes (as a path a -> b -> ... -> a), or empty.
std::vector<std::string> find_cycle(const Graph& g) {
  std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
  std::vector<std::string> path, cycle;
  std::function<bool(const std::string&)> visit = [&](const std::string& f) {
    state[f] = 1;
    path.push_back(f);
    if (auto it = g.find(f); it != g.end())
      for (const std::string& n : it->second) {
        if (state[n] == 1) {
          auto start = std::find(path.begin(), path.end(), n);
          cycle.assign(start, path.end());
          cycle.push_back(n);
          return true;
        }
        if (state[n] == 0 && visit(n)) return true;
      }
    path.pop_back();
    state[f] = 2;
    return false;
  };
  for (const auto& [f, _] : g)
    if (state[f] == 0 && visit(f)) break;
  return cycle;
}

// Every project include ("part/file.hpp") of every source under the parts' folders.
Graph source_graph(const fs::path& root) {
  Graph g;
  const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\")");
  for (const char* part : {"common", "fitting", "continuum", "dem", "campaign", "cli"})
    for (const auto& e : fs::recursive_directory_iterator(root / part)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp") continue;
      const std::string file = fs::relative(e.path(), root).generic_string();
      auto& includes = g[file];
      std::ifstream in(e.path());
      for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, include) && fs::exists(root / m[1].str())) includes.insert(m[1].str());
      }
    }
  return g;
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

TEST(IncludeGraph, TheCheckerFindsACycleAndAWrongWayInclude) {
  const Graph cyclic = {{"dem/a.hpp", {"dem/b.hpp"}}, {"dem/b.hpp", {"dem/c.hpp"}}, {"dem/c.hpp", {"dem/a.hpp"}}};
  EXPECT_EQ(joined(find_cycle(cyclic), " -> "), "dem/a.hpp -> dem/b.hpp -> dem/c.hpp -> dem/a.hpp");
  const Graph acyclic = {{"dem/a.hpp", {"dem/b.hpp", "dem/c.hpp"}}, {"dem/b.hpp", {"dem/c.hpp"}}, {"dem/c.hpp", {}}};
  EXPECT_TRUE(find_cycle(acyclic).empty());
  const Graph wrong = {{"dem/world.cpp", {"dem/io/checkpoint.hpp", "dem/contact/hooke.hpp"}},
                       {"dem/scene_check.cpp", {"dem/pour/release_box.hpp"}},
                       {"common/csv_table.cpp", {"dem/vec3.hpp"}},
                       {"dem/pour/pile_geometry.cpp", {"dem/protocol/pour_protocol.hpp"}},
                       {"campaign/driver.cpp", {"cli/commands.hpp"}}};
  EXPECT_EQ(joined(direction_violations(wrong), "; "),
            "campaign/driver.cpp includes cli/commands.hpp; common/csv_table.cpp includes dem/vec3.hpp; "
            "dem/pour/pile_geometry.cpp includes dem/protocol/pour_protocol.hpp; dem/scene_check.cpp includes dem/pour/release_box.hpp; dem/world.cpp includes dem/io/checkpoint.hpp");
}

TEST(IncludeGraph, TheSourcesHaveNoCycleAndDependInOneDirection) {
  const Graph g = source_graph(HSCELL_SOURCE_DIR);
  ASSERT_GT(g.size(), 100u);  // the walk found the sources
  EXPECT_EQ(joined(find_cycle(g), " -> "), "");
  EXPECT_EQ(joined(direction_violations(g), "\n"), "");
}

}  // namespace
