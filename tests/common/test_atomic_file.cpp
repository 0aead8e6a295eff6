#include "common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(AtomicFile, NothingAppearsUntilCommit) {
  fs::path dir = fs::temp_directory_path() / ("hscell_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path p = dir / "out.txt";
  {
    hscell::AtomicOfstream f(p);
    f.stream() << "half";
    EXPECT_FALSE(fs::exists(p));
  }  // abandoned
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(fs::is_empty(dir));
  hscell::write_file_atomic(p, "whole");
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "whole");
  fs::remove_all(dir);
}
