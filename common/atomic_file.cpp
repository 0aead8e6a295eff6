#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

namespace hscell {
namespace {

std::filesystem::path temp_name(const std::filesystem::path& path) {
  return path.string() + ".tmp." + std::to_string(::getpid());
}

}  // namespace

void fsync_path(const std::filesystem::path& p) {
  int fd = ::open(p.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  AtomicOfstream f(path);
  f.stream() << content;
  f.commit();
}

AtomicOfstream::AtomicOfstream(std::filesystem::path path)
    : path_(std::move(path)), tmp_(temp_name(path_)), out_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
}

AtomicOfstream::~AtomicOfstream() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicOfstream::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed: " + tmp_.string());
  out_.close();
  fsync_path(tmp_);
  std::filesystem::rename(tmp_, path_);
  committed_ = true;
}

}  // namespace hscell
