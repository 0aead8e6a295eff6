#pragma once
// A streamed output (a trajectory, a wall-force log) that a run killed at any moment can
// continue. It grows under "<path>.partial"; at each checkpoint sync() puts it on disk and
// returns its length, which the checkpoint keeps; commit() gives it its own name when the run
// ends or is stopped. A resumed run cuts the file back to the checkpoint's length (dropping what
// was written after it, so no row is duplicated) and appends.
#include <cstdint>
#include <filesystem>
#include <fstream>

namespace hscell {

class ResumableOfstream {
 public:
  // A new, empty file.
  explicit ResumableOfstream(std::filesystem::path path);
  // Continues the first `length` bytes of "<path>.partial", or of <path> when the run that wrote
  // it was stopped and committed it. Throws InputError naming the file when neither holds them.
  ResumableOfstream(std::filesystem::path path, std::uint64_t length);
  ResumableOfstream(const ResumableOfstream&) = delete;
  ResumableOfstream& operator=(const ResumableOfstream&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushed and fsynced; the bytes written so far.
  std::uint64_t sync();
  void commit();

  static std::filesystem::path partial_name(const std::filesystem::path& path);
  // The file a resumed run continues: "<path>.partial" (a killed run's), or <path> when only it
  // exists (a stopped run committed it).
  static std::filesystem::path file_to_continue(const std::filesystem::path& path);
  // Throws what the continuing constructor would, touching nothing: to check every output of a
  // run before any is changed.
  static void check_can_continue(const std::filesystem::path& path, std::uint64_t length);

 private:
  std::filesystem::path path_;
  std::filesystem::path partial_;
  std::ofstream out_;
};

}  // namespace hscell
