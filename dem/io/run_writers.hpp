#pragma once
// The run's streamed outputs (DESIGN.md contracts): trajectory.csv and walls.csv. Each is
// written under a temporary name and appears under its own name on finish().
#include <filesystem>
#include <memory>
#include <set>

#include "common/atomic_file.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

class TrajectoryWriter {
 public:
  // `ids` empty: every particle.
  TrajectoryWriter(const std::filesystem::path& path, const std::vector<std::int64_t>& ids);
  void write(const World& w);
  void finish() { file_.commit(); }

 private:
  AtomicOfstream file_;
  std::set<std::uint64_t> ids_;
};

class WallsWriter {
 public:
  explicit WallsWriter(const std::filesystem::path& path);
  void write(const World& w);
  void finish() { file_.commit(); }

 private:
  AtomicOfstream file_;
};

}  // namespace hscell::dem
