#pragma once
// Checkpoints of a run: the whole state needed to continue exactly. Every protocol's file has
// the same envelope (magic, version, length, checksum, the scene's hash, the World) and then
// what the protocol itself needs: for a pour its position and random state and the rows of
// batches.csv done; for a free run the watchdog's limits and the lengths of its streamed
// outputs. One file, written atomically (temporary name, fsync, rename); a damaged, truncated
// or foreign file, or one for another scene or protocol, is refused with a message, never loaded.
#include <filesystem>
#include <optional>

#include "dem/protocol/free_protocol.hpp"
#include "dem/protocol/pour_protocol.hpp"
#include "dem/scene.hpp"
#include "dem/watchdog.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";

struct CheckpointProgress {
  std::size_t batch_rows = 0;
  std::optional<BatchRecord> last;
  // batch_rows_digest (dem/io/batch_digest.hpp) of those rows; none in checkpoints before version 4.
  std::optional<std::uint64_t> rows_digest;
};

void write_checkpoint(const std::filesystem::path& path, const Scene& s, const World& w, const PourProtocol& pour,
                      const CheckpointProgress& progress);

// Loads into a world and protocol made from the same scene. Throws InputError naming the file
// and the reason when it cannot be used.
CheckpointProgress read_checkpoint(const std::filesystem::path& path, const Scene& s, World& w, PourProtocol& pour);

// Where a free run's streamed outputs are (the protocol saves its own position: its limits,
// which are those of the state it started from).
struct FreeRunProgress {
  std::uint64_t trajectory_bytes = 0;
  std::uint64_t walls_bytes = 0;
  double loop_seconds = 0.0;  // wall time of the stepping so far, for the speed in the summary
};

void write_checkpoint(const std::filesystem::path& path, const Scene& s, const World& w, const FreeProtocol& free,
                      const FreeRunProgress& progress);
FreeRunProgress read_checkpoint(const std::filesystem::path& path, const Scene& s, World& w, FreeProtocol& free);

}  // namespace hscell::dem
