#pragma once
// The run's streamed outputs (docs/outputs.md): trajectory.csv and walls.csv. Each grows
// under "<name>.partial" and appears under its own name on finish(); a run resumed from a
// checkpoint continues them from the length the checkpoint recorded (`resume_bytes`).
#include <filesystem>
#include <memory>
#include <set>

#include <optional>

#include "common/resumable_file.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

class TrajectoryWriter {
 public:
  // `ids` (1-based, as the file writes them) empty: every particle.
  TrajectoryWriter(const std::filesystem::path& path, const std::vector<std::int64_t>& ids,
                   std::optional<std::uint64_t> resume_bytes = std::nullopt);
  void write(const World& w);
  std::uint64_t sync() { return file_.sync(); }
  void finish() { file_.commit(); }

 private:
  ResumableOfstream file_;
  std::set<std::uint64_t> ids_;
};

class WallsWriter {
 public:
  explicit WallsWriter(const std::filesystem::path& path, std::optional<std::uint64_t> resume_bytes = std::nullopt);
  void write(const World& w);
  std::uint64_t sync() { return file_.sync(); }
  void finish() { file_.commit(); }

 private:
  ResumableOfstream file_;
};

}  // namespace hscell::dem
