#include "common/resumable_file.hpp"

#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"

namespace hscell {
namespace fs = std::filesystem;

fs::path ResumableOfstream::partial_name(const fs::path& path) { return path.string() + ".partial"; }

ResumableOfstream::ResumableOfstream(fs::path path)
    : path_(std::move(path)), partial_(partial_name(path_)), out_(partial_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + partial_.string());
}

namespace {

// The file a resumed run continues: a stopped run committed it, a killed one left it partial;
// the partial one is newer when both exist (a resumed run killed again).
fs::path continued_file(const fs::path& path, const fs::path& partial) {
  std::error_code ec;
  return !fs::exists(partial, ec) && fs::exists(path, ec) ? path : partial;
}

}  // namespace

fs::path ResumableOfstream::file_to_continue(const fs::path& path) { return continued_file(path, partial_name(path)); }

void ResumableOfstream::check_can_continue(const fs::path& path, std::uint64_t length) {
  const fs::path file = continued_file(path, partial_name(path));
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) throw_input_error(file.string(), "is missing, and the checkpoint continues it: the run folder was changed");
  if (size < length)
    throw_input_error(file.string(), "holds " + std::to_string(size) + " bytes, the checkpoint needs " +
                                         std::to_string(length) + ": the run folder was changed after it");
}

ResumableOfstream::ResumableOfstream(fs::path path, std::uint64_t length)
    : path_(std::move(path)), partial_(partial_name(path_)) {
  check_can_continue(path_, length);
  const fs::path file = continued_file(path_, partial_);
  if (file != partial_) fs::rename(file, partial_);
  fs::resize_file(partial_, length);
  out_.open(partial_, std::ios::binary | std::ios::in | std::ios::out);
  out_.seekp(0, std::ios::end);
  if (!out_) throw std::runtime_error("cannot write " + partial_.string());
}

std::uint64_t ResumableOfstream::sync() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed: " + partial_.string());
  fsync_path(partial_);
  std::error_code ec;
  const auto size = fs::file_size(partial_, ec);
  if (ec) throw std::runtime_error("cannot read the size of " + partial_.string() + ": " + ec.message());
  return size;
}

void ResumableOfstream::commit() {
  sync();
  out_.close();
  fs::rename(partial_, path_);
}

}  // namespace hscell
