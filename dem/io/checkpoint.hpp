#pragma once
// Checkpoints of a pour: the whole state needed to continue exactly (particles, neighbour list
// and histories, wall histories, integrator, protocol position and random state, how many rows
// of batches.csv are done and the last of them). One file, written atomically (temporary
// name, fsync, rename), versioned, with a checksum; a damaged, truncated or foreign file is
// refused with a message, never loaded.
#include <filesystem>
#include <optional>

#include "dem/pour/pour_protocol.hpp"
#include "dem/scene.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";

struct CheckpointProgress {
  std::size_t batch_rows = 0;
  std::optional<BatchRecord> last;
};

void write_checkpoint(const std::filesystem::path& path, const Scene& s, const World& w, const PourProtocol& pour,
                      const CheckpointProgress& progress);

// Loads into a world and protocol made from the same scene. Throws InputError naming the file
// and the reason when it cannot be used.
CheckpointProgress read_checkpoint(const std::filesystem::path& path, const Scene& s, World& w, PourProtocol& pour);

}  // namespace hscell::dem
